// Lowering resolves each item's modifiers against its interpolator's (or
// Timeline's) Modifiers attribute, property by property (compiler/src/lower/
// keys.h), and stores only the result. Writing every item's result on the
// item alone would lower to the same bytes; factoring what all items share
// into the attribute gives the document a person would have written
// (Modifiers="b" rather than b on every key) and lowers to the same bytes too,
// provided that what is shared can be overridden where an item differs:
//   - the curve (with its TCB parameters): an item can name another curve but
//     not "no curve", so a curve is shared only when every item has one; the
//     most frequent is chosen;
//   - ea and r are or-ed over item and attribute: shared only when every item
//     has them;
//   - [es N]: the item's count wins; shared (the most frequent count) only
//     when every item has one;
//   - * counts on the item only, so it is never shared.
// A property is shared only when at least two items have it the same way: on
// one item it reads better where it applies.
#include "modifiers.h"

#include <array>
#include <bit>
#include <map>
#include <tuple>
#include <utility>

#include "numbers.h"

namespace hsfanim::raise {
namespace {

using model::ModKind;

struct CurveWord {
    fb::Curve curve;
    ModKind kind;
    const char* word;
};

// The item grammar's words for the curves (hsfanim/model/item_parser.h).
constexpr std::array<CurveWord, 6> kCurves = {{
    {fb::Curve::Linear, ModKind::linear, "l"},
    {fb::Curve::Tcb, ModKind::tcb, "t"},
    {fb::Curve::Hermite, ModKind::hermite, "b"},
    {fb::Curve::Discrete, ModKind::discrete, "d"},
    {fb::Curve::Follow, ModKind::follow, "f"},
    {fb::Curve::FollowLinear, ModKind::follow_linear, "fl"},
}};

const CurveWord* curve_word(fb::Curve c) {
    for (const CurveWord& w : kCurves) {
        if (w.curve == c) return &w;
    }
    return nullptr;
}

bool has(fb::KeyFlags flags, fb::KeyFlags bit) {
    return (flags & bit) != fb::KeyFlags::NONE;
}

bool positive_zero(float f) {
    return std::bit_cast<std::uint32_t>(f) == 0;
}
bool zero_tcb(const fb::Tcb& t) {
    return positive_zero(t.tension()) && positive_zero(t.continuity()) && positive_zero(t.bias());
}
void word(std::string& out, std::string_view w) {
    if (!out.empty()) out += ' ';
    out += w;
}

void curve_words(std::string& out, const ItemModifiers& m) {
    const CurveWord* c = curve_word(m.curve);
    if (c == nullptr) return;
    if (m.curve != fb::Curve::Tcb || zero_tcb(m.tcb)) {
        word(out, c->word);
        return;
    }
    std::string t = "[t ";
    append_float(t, m.tcb.tension());
    t += ' ';
    append_float(t, m.tcb.continuity());
    t += ' ';
    append_float(t, m.tcb.bias());
    t += ']';
    word(out, t);
}

void spins_word(std::string& out, std::int32_t n) {
    word(out, "[es " + integer_text(n) + "]");
}

// The index of the first item of the most frequent value of `key` (the
// earliest of equally frequent ones); -1 when no two items agree.
template <class Key>
std::ptrdiff_t most_frequent(const std::vector<ItemModifiers>& items, Key key) {
    std::map<decltype(key(items[0])), std::pair<std::size_t, std::size_t>> seen;  // count, first index
    for (std::size_t i = 0; i < items.size(); ++i) {
        auto& [count, first] = seen.try_emplace(key(items[i]), 0, i).first->second;
        ++count;
    }
    std::ptrdiff_t best = -1;
    std::size_t best_count = 1, best_first = items.size();
    for (const auto& [k, v] : seen) {
        if (v.first > best_count || (v.first == best_count && best >= 0 && v.second < best_first)) {
            best = static_cast<std::ptrdiff_t>(v.second);
            best_count = v.first;
            best_first = v.second;
        }
    }
    return best;
}

std::tuple<int, std::uint32_t, std::uint32_t, std::uint32_t> curve_key(const ItemModifiers& m) {
    if (m.curve != fb::Curve::Tcb) return {static_cast<int>(m.curve), 0, 0, 0};
    return {static_cast<int>(m.curve), std::bit_cast<std::uint32_t>(m.tcb.tension()),
            std::bit_cast<std::uint32_t>(m.tcb.continuity()), std::bit_cast<std::uint32_t>(m.tcb.bias())};
}

bool same_curve(const ItemModifiers& a, const ItemModifiers& b) {
    return curve_key(a) == curve_key(b);
}

}  // namespace

bool read_modifiers(const flatbuffers::Vector<const fb::Modifier*>* modifiers,
                    const flatbuffers::Vector<const fb::Tcb*>* tcb,
                    const flatbuffers::Vector<std::int32_t>* spins, std::size_t n, check::ModSet accepted,
                    const std::string& what, std::vector<ItemModifiers>& out, Why& why) {
    out.assign(n, ItemModifiers{});
    const auto refuse = [&](std::size_t i, const std::string& reason) {
        return why.fail(what + ", item " + std::to_string(i) + ": " + reason);
    };
    const auto accepts = [&](ModKind k) { return (accepted & check::mod_bit(k)) != 0; };
    const auto known = fb::KeyFlags::Ease | fb::KeyFlags::Hold | fb::KeyFlags::Relative | fb::KeyFlags::Spins;
    bool any_modifier = false, any_tcb = false, any_spins = false;
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<flatbuffers::uoffset_t>(i);
        ItemModifiers& m = out[i];
        if (modifiers != nullptr) {
            const fb::Modifier* x = modifiers->Get(k);
            m.curve = x->curve();
            const fb::KeyFlags f = x->flags();
            if ((f & ~known) != fb::KeyFlags::NONE)
                return refuse(i, "it has a modifier flag this format does not know");
            m.ease = has(f, fb::KeyFlags::Ease);
            m.hold = has(f, fb::KeyFlags::Hold);
            m.relative = has(f, fb::KeyFlags::Relative);
            m.spins = has(f, fb::KeyFlags::Spins);
            any_modifier = any_modifier || m.curve != fb::Curve::Default || f != fb::KeyFlags::NONE;
        }
        if (tcb != nullptr) m.tcb = *tcb->Get(k);
        if (spins != nullptr) m.spin_count = spins->Get(k);
        any_tcb = any_tcb || m.tcb.tension() != 0 || m.tcb.continuity() != 0 || m.tcb.bias() != 0;
        any_spins = any_spins || m.spins;

        const CurveWord* c = curve_word(m.curve);
        if (m.curve != fb::Curve::Default && (c == nullptr || !accepts(c->kind))) {
            return refuse(i, "its curve is not one this kind of item accepts");
        }
        if ((m.ease && !accepts(ModKind::ease)) || (m.hold && !accepts(ModKind::hold)) ||
            (m.relative && !accepts(ModKind::relative)) || (m.spins && !accepts(ModKind::spins))) {
            return refuse(i, "it has a modifier this kind of item does not accept");
        }
        if (m.curve != fb::Curve::Tcb && !zero_tcb(m.tcb)) {
            return refuse(i, "it has TCB parameters but its curve is not TCB");
        }
        if (!m.spins && m.spin_count != 0) return refuse(i, "it has a spin count but no [es N]");
    }
    if (modifiers != nullptr && !any_modifier) {
        return why.fail(what + " stores modifiers that are all the default, which the compiler leaves out");
    }
    if (tcb != nullptr && !any_tcb) {
        return why.fail(what + " stores TCB parameters that are all 0, which the compiler leaves out");
    }
    if ((spins != nullptr) != any_spins) {
        return why.fail(what + (any_spins ? " has [es N] keys without their spin counts"
                                          : " stores spin counts but no key has [es N]"));
    }
    return true;
}

ModifierWords modifier_words(const std::vector<ItemModifiers>& items) {
    const auto all = [&](auto pred) {
        for (const ItemModifiers& m : items) {
            if (!pred(m)) return false;
        }
        return items.size() >= 2;
    };
    ItemModifiers shared;
    if (all([](const ItemModifiers& m) { return m.curve != fb::Curve::Default; })) {
        const std::ptrdiff_t c = most_frequent(items, curve_key);
        if (c >= 0) {
            shared.curve = items[static_cast<std::size_t>(c)].curve;
            shared.tcb = items[static_cast<std::size_t>(c)].tcb;
        }
    }
    shared.ease = all([](const ItemModifiers& m) { return m.ease; });
    shared.relative = all([](const ItemModifiers& m) { return m.relative; });
    if (all([](const ItemModifiers& m) { return m.spins; })) {
        const std::ptrdiff_t s = most_frequent(items, [](const ItemModifiers& m) { return m.spin_count; });
        if (s >= 0) {
            shared.spins = true;
            shared.spin_count = items[static_cast<std::size_t>(s)].spin_count;
        }
    }

    ModifierWords out;
    curve_words(out.shared, shared);
    if (shared.ease) word(out.shared, "ea");
    if (shared.relative) word(out.shared, "r");
    if (shared.spins) spins_word(out.shared, shared.spin_count);
    out.own.resize(items.size());
    for (std::size_t i = 0; i < items.size(); ++i) {
        const ItemModifiers& m = items[i];
        std::string& w = out.own[i];
        if (!same_curve(m, shared)) curve_words(w, m);
        if (m.ease && !shared.ease) word(w, "ea");
        if (m.relative && !shared.relative) word(w, "r");
        if (m.spins && (!shared.spins || m.spin_count != shared.spin_count)) spins_word(w, m.spin_count);
        if (m.hold) word(w, "*");
    }
    return out;
}

}  // namespace hsfanim::raise
