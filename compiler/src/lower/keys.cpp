#include "keys.h"

#include "hsfanim/check/labels.h"
#include "hsfanim/check/limits.h"
#include "hsfanim/check/interpolator_traits.h"

#include <algorithm>
#include <array>
#include <limits>
#include <utility>

#include "vectors.h"

namespace hsfanim::lower {
namespace {

using diag::Code;
using model::InterpKind;
using model::ModKind;

// ---- what each interpolator is (hsfanim/check/interpolator_traits.h) -------------------------

using check::ModSet;

using check::mod_bit;

fb::InterpolatorKind fb_kind(InterpKind kind) {
    switch (kind) {
        case InterpKind::pos: return fb::InterpolatorKind::Pos;
        case InterpKind::trail: return fb::InterpolatorKind::Trail;
        case InterpKind::quat_rot: return fb::InterpolatorKind::QuatRot;
        case InterpKind::axis_rot: return fb::InterpolatorKind::AxisRot;
        case InterpKind::scale: return fb::InterpolatorKind::Scale;
        case InterpKind::color: return fb::InterpolatorKind::Color;
        case InterpKind::matrix: return fb::InterpolatorKind::Matrix;
        case InterpKind::seg_switch: return fb::InterpolatorKind::SegSwitch;
        case InterpKind::att_switch: return fb::InterpolatorKind::AttSwitch;
        case InterpKind::seg_move: return fb::InterpolatorKind::SegMove;
        case InterpKind::instance_create: return fb::InterpolatorKind::InstanceCreate;
        case InterpKind::vertex_morph: return fb::InterpolatorKind::VertexMorph;
        case InterpKind::color_morph: return fb::InterpolatorKind::ColorMorph;
    }
    return fb::InterpolatorKind::Pos;
}

// ---- modifiers ------------------------------------------------------------------------------

struct Curve {
    fb::Curve curve;
    ModSet bit;
};

Curve curve_of(model::Curve c) {
    switch (c) {
        case model::Curve::linear:
            return {fb::Curve::Linear, mod_bit(ModKind::linear)};
        case model::Curve::tcb:
            return {fb::Curve::Tcb, mod_bit(ModKind::tcb)};
        case model::Curve::hermite:
            return {fb::Curve::Hermite, mod_bit(ModKind::hermite)};
        case model::Curve::discrete:
            return {fb::Curve::Discrete, mod_bit(ModKind::discrete)};
        case model::Curve::follow:
            return {fb::Curve::Follow, mod_bit(ModKind::follow)};
        case model::Curve::follow_linear:
            return {fb::Curve::FollowLinear, mod_bit(ModKind::follow_linear)};
        case model::Curve::unset:
            break;
    }
    return {fb::Curve::Default, 0};
}

struct ItemModifiers {
    fb::Modifier modifier;
    fb::Tcb tcb{0, 0, 0};
    std::int32_t spins = 0;
};

// One item's modifiers after precedence (keys.h): `own` understood as `own_ok`
// says, the default `dflt` as `dflt_ok` says.
ItemModifiers resolve(const model::Modifiers& own, ModSet own_ok, const model::Modifiers& dflt,
                      ModSet dflt_ok) {
    ItemModifiers out;
    const model::Modifiers* curve_from = nullptr;
    fb::Curve curve = fb::Curve::Default;
    for (const auto& [m, ok] : {std::pair{&own, own_ok}, std::pair{&dflt, dflt_ok}}) {
        const Curve c = curve_of(m->curve);
        if (c.bit != 0 && (ok & c.bit) != 0) {
            curve = c.curve;
            curve_from = m;
            break;
        }
    }
    if (curve == fb::Curve::Tcb && curve_from != nullptr) {
        out.tcb = fb::Tcb(static_cast<float>(curve_from->tension), static_cast<float>(curve_from->continuity),
                          static_cast<float>(curve_from->bias));
    }
    fb::KeyFlags flags = fb::KeyFlags::NONE;
    if ((own.ease && (own_ok & mod_bit(ModKind::ease)) != 0) || (dflt.ease && (dflt_ok & mod_bit(ModKind::ease)) != 0)) flags |= fb::KeyFlags::Ease;
    if (own.hold && (own_ok & mod_bit(ModKind::hold)) != 0) flags |= fb::KeyFlags::Hold;
    if ((own.relative && (own_ok & mod_bit(ModKind::relative)) != 0) || (dflt.relative && (dflt_ok & mod_bit(ModKind::relative)) != 0)) {
        flags |= fb::KeyFlags::Relative;
    }
    if (own.spins && (own_ok & mod_bit(ModKind::spins)) != 0) {
        flags |= fb::KeyFlags::Spins;
        out.spins = *own.spins;
    } else if (dflt.spins && (dflt_ok & mod_bit(ModKind::spins)) != 0) {
        flags |= fb::KeyFlags::Spins;
        out.spins = *dflt.spins;
    }
    out.modifier = fb::Modifier(curve, flags);
    return out;
}

// Keeps each per-item vector only when some item needs it.
PlanModifiers collect(const std::vector<ItemModifiers>& items) {
    PlanModifiers out;
    bool any_modifier = false, any_tcb = false, any_spins = false;
    for (const ItemModifiers& m : items) {
        any_modifier = any_modifier || m.modifier.curve() != fb::Curve::Default ||
                       m.modifier.flags() != fb::KeyFlags::NONE;
        any_tcb = any_tcb || m.tcb.tension() != 0 || m.tcb.continuity() != 0 || m.tcb.bias() != 0;
        any_spins = any_spins || (m.modifier.flags() & fb::KeyFlags::Spins) != fb::KeyFlags::NONE;
    }
    if (any_modifier) out.modifiers.reserve(items.size());
    if (any_tcb) out.tcb.reserve(items.size());
    if (any_spins) out.spins.reserve(items.size());
    for (const ItemModifiers& m : items) {
        if (any_modifier) out.modifiers.push_back(m.modifier);
        if (any_tcb) out.tcb.push_back(m.tcb);
        if (any_spins) out.spins.push_back(m.spins);
    }
    return out;
}

// The [t T C B] parameters of `m` against check::kMaxTcb (the checker's
// rule, rules_keys.cpp): false after refusing the first one outside it, at
// path + suffix (built only when refusing).
bool tcb_fits(const model::Modifiers& m, const std::string& path, Refusal& refusal, std::string_view suffix = {}) {
    for (std::uint8_t i = 0; i < m.token_count; ++i) {
        if (m.tokens[i].kind != ModKind::tcb) continue;
        for (const double p : {m.tension, m.continuity, m.bias}) {
            if (check::tcb_in_range(p)) continue;
            refusal.refuse(Code::NUMBER_INVALID, m.tokens[i].at, {check::number_text(p), check::kTcbRange},
                           path + std::string(suffix));
            return false;
        }
        return true;
    }
    return true;
}

// ---- messages ---------------------------------------------------------------------------------

fb::ColorComponent color_component(std::string_view text) {
    if (text == "specular") return fb::ColorComponent::Specular;
    if (text == "transmission") return fb::ColorComponent::Transmission;
    if (text == "all") return fb::ColorComponent::All;
    return fb::ColorComponent::Diffuse;  // the default, and what the XSD would have refused
}

fb::TrailType trail_type(std::string_view text) {
    if (text == "backward") return fb::TrailType::Backward;
    if (text == "full") return fb::TrailType::Full;
    return fb::TrailType::Forward;
}

// GeomType: names separated by commas and/or blanks (reference §3.6).
std::vector<std::string> geom_types(const model::Attr<std::string>& attr) {
    std::vector<std::string> out;
    std::string cur;
    for (const char c : attr.text + ",") {
        if (c == ',' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            if (!cur.empty()) out.push_back(std::move(cur));
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (out.empty()) out.emplace_back("everything");
    return out;
}

// The three '$$'-separated fields of an InstanceCreate key, or nullopt (the
// checker's rule: exactly two separators, non-empty segment fields).
std::optional<std::array<std::string_view, 3>> instance_fields(std::string_view text) {
    const std::size_t a = text.find("$$");
    if (a == std::string_view::npos || a == 0) return std::nullopt;
    const std::size_t b = text.find("$$", a + 2);
    if (b == std::string_view::npos || b == a + 2 || text.find("$$", b + 2) != std::string_view::npos) {
        return std::nullopt;
    }
    return std::array<std::string_view, 3>{text.substr(0, a), text.substr(a + 2, b - a - 2),
                                           text.substr(b + 2)};
}

}  // namespace

std::uint32_t StringTable::add(std::string_view s) {
    if (const auto it = index_.find(s); it != index_.end()) return it->second;
    const auto i = static_cast<std::uint32_t>(strings_.size());
    index_.emplace(std::string(s), i);
    strings_.emplace_back(s);
    return i;
}

std::optional<PlanTimeline> lower_timeline(const model::Timeline& t, Refusal& refusal) {
    if (t.malformed) {
        refusal.refuse(Code::ITEM_SYNTAX, t.content_at, {"the Timeline's content could not be read"}, t.path);
        return std::nullopt;
    }
    if (t.entries.empty()) {
        refusal.refuse(Code::TIMELINE_EMPTY, t.at, {}, t.path);
        return std::nullopt;
    }
    PlanTimeline out;
    std::vector<ItemModifiers> mods;
    if (!tcb_fits(t.modifiers, t.path, refusal, "/@Modifiers")) return std::nullopt;
    out.ticks.reserve(t.entries.size());
    mods.reserve(t.entries.size());
    const model::TimelineEntry* prev = nullptr;
    for (const model::TimelineEntry& e : t.entries) {
        if (!tcb_fits(t.modifiers_of(e), t.path, refusal)) return std::nullopt;
        if (e.tick < 0) {
            refusal.refuse(Code::TICK_NEGATIVE, e.at, {std::to_string(e.tick)}, t.path);
            return std::nullopt;
        }
        if (e.tick > check::kMaxTime) {
            refusal.refuse(Code::TICK_RANGE, e.at, {std::to_string(e.tick), std::to_string(check::kMaxTime)},
                           t.path);
            return std::nullopt;
        }
        if (prev != nullptr && e.tick <= prev->tick) {
            refusal.refuse(Code::TICK_NOT_INCREASING, e.at,
                           {std::to_string(e.tick), std::to_string(prev->tick)}, t.path);
            return std::nullopt;
        }
        prev = &e;
        out.ticks.push_back(static_cast<std::uint32_t>(e.tick));
        mods.push_back(resolve(t.modifiers_of(e), check::kTimelineModifiers, t.modifiers, check::kTimelineModifiers));
    }
    out.mods = collect(mods);
    return out;
}

std::optional<PlanInterpolator> lower_interpolator(const model::Interpolator& ip, std::size_t ticks,
                                                   StringTable& strings, Refusal& refusal) {
    const check::InterpolatorTraits& k = check::traits(ip.kind);
    const std::size_t m = ip.keys.size();
    if (ip.malformed) {
        refusal.refuse(Code::ITEM_SYNTAX, ip.content_at,
                       {"the content of " + check::interpolator_label(ip) + " could not be read"}, ip.path);
        return std::nullopt;
    }
    if (m == 0) {
        refusal.refuse(Code::INTERPOLATOR_EMPTY, ip.at, {check::interpolator_label(ip)}, ip.path);
        return std::nullopt;
    }
    if (ticks == 0 || (m > ticks && m % ticks != 0) || m > std::numeric_limits<std::uint32_t>::max()) {
        refusal.refuse(Code::KEYS_NOT_MULTIPLE, ip.at, {check::interpolator_label(ip), std::to_string(m), std::to_string(ticks)},
                       ip.path);
        return std::nullopt;
    }
    PlanInterpolator out;
    out.kind = fb_kind(ip.kind);
    // A name is data only where HOOPS looks it up (MorphData<name>); on other
    // kinds it is a label for diagnostics, which the binary does not need.
    if (out.kind == fb::InterpolatorKind::VertexMorph || out.kind == fb::InterpolatorKind::ColorMorph) {
        out.name = ip.name.text;
    }
    out.key_count = static_cast<std::uint32_t>(m);
    out.keys_per_tick = m > ticks ? static_cast<std::uint32_t>(m / ticks) : 1;

    std::vector<ItemModifiers> mods;
    mods.reserve(m);
    if (!tcb_fits(ip.modifiers, ip.path, refusal, "/@Modifiers")) return std::nullopt;
    if (k.strings == 0) out.values.reserve(m * k.numbers);
    for (const model::Key& key : ip.keys) {
        if (key.refused) {  // the item parser has said what is wrong with it
            refusal.refuse_reported();
            return std::nullopt;
        }
        if (!tcb_fits(ip.modifiers_of(key), ip.path, refusal)) return std::nullopt;
        mods.push_back(resolve(ip.modifiers_of(key), k.key_modifiers, ip.modifiers, k.default_modifiers));
        if (k.strings != 0) {
            if (!key.has_text || key.count != 0) {
                refusal.refuse(Code::KEY_STRING_EXPECTED, key.at,
                               {check::interpolator_label(ip), check::item_text(refusal.document(), key)}, ip.path);
                return std::nullopt;
            }
            if (ip.kind != InterpKind::instance_create) {
                out.strings.push_back(strings.add(ip.text_of(key)));
                continue;
            }
            const auto fields = instance_fields(ip.text_of(key));
            if (!fields) {
                refusal.refuse(Code::KEY_INSTANCE_FIELDS, key.at, {std::string(ip.text_of(key))}, ip.path);
                return std::nullopt;
            }
            for (const std::string_view f : *fields) out.strings.push_back(strings.add(f));
            continue;
        }
        const bool empty_hold = k.hold_may_be_empty && ip.modifiers_of(key).hold && key.count == 0 && !key.has_text;
        const bool complete =
            key.count == k.numbers && !key.has_text && std::size_t{key.first} + key.count <= ip.numbers.size();
        if (!empty_hold && !complete) {
            std::string noun = key.count == 1 ? "number" : "numbers";
            if (key.has_text) noun += " and a string";
            refusal.refuse(Code::KEY_ARITY, key.at, {check::interpolator_label(ip), std::to_string(key.count), noun, k.expected},
                           ip.path);
            return std::nullopt;
        }
        if (empty_hold) {
            // '*' without numbers: the value is unused; 0 0 0, or the identity
            // so that every stored quaternion stays a unit one.
            for (std::uint32_t i = 0; i < k.numbers; ++i) out.values.push_back(0.0F);
            if (ip.kind == InterpKind::quat_rot) out.values.back() = 1.0F;
            continue;
        }
        const double* v = ip.numbers.data() + key.first;
        if (ip.kind == InterpKind::quat_rot) {
            if (check::zero_length(v, 4)) {
                refusal.refuse(Code::KEY_QUAT_ZERO, key.at, {}, ip.path);
                return std::nullopt;
            }
            const std::array<float, 4> q = unit<4>(v);
            out.values.insert(out.values.end(), q.begin(), q.end());
            continue;
        }
        for (std::uint32_t i = 0; i < k.numbers; ++i) {
            // check::kMaxKeyValue is a float exactly: a value within it stays within it as a float.
            if (!check::key_value_in_range(v[i])) {
                refusal.refuse(Code::NUMBER_INVALID, key.at, {check::number_text(v[i]), check::kKeyValueRange},
                               ip.path);
                return std::nullopt;
            }
            out.values.push_back(static_cast<float>(v[i]));
        }
    }
    out.mods = collect(mods);

    switch (ip.kind) {
        case InterpKind::axis_rot: {
            const model::Vec3 axis = ip.modifiers.axis.value_or(model::Vec3{0, 0, 1});
            if (check::zero_length(axis.data(), 3)) {
                refusal.refuse(Code::AXIS_ZERO, ip.modifiers_attr.value_at, {}, ip.path + "/@Modifiers");
                return std::nullopt;
            }
            const fb::Vec3 unit_axis = unit_vec3(axis);
            // Absent means the default z axis (schema), so it is written only when it differs.
            if (unit_axis.x() != 0 || unit_axis.y() != 0 || unit_axis.z() != 1) out.axis = unit_axis;
            break;
        }
        case InterpKind::pos: {
            out.follow_path = ip.follow_path.value_or(0) != 0;
            const model::Vec3 direction = ip.direction.value.value_or(model::Vec3{0, 1, 0});
            if (check::zero_length(direction.data(), 3)) {
                refusal.refuse(Code::DIRECTION_ZERO, ip.direction.value_at, {}, ip.path + "/@Direction");
                return std::nullopt;
            }
            const fb::Vec3 unit_direction = unit_vec3(direction);
            // Absent means the default local y axis (schema).
            if (unit_direction.x() != 0 || unit_direction.y() != 1 || unit_direction.z() != 0) {
                out.direction = unit_direction;
            }
            break;
        }
        case InterpKind::color:
            out.color_component = color_component(ip.type.text);
            out.geom_types = geom_types(ip.geom_type);
            break;
        case InterpKind::trail: {
            out.trail_type = trail_type(ip.type.text);
            out.trail_color = ip.color.present ? ip.color.text : "lines = white";
            out.trail_style = ip.style.present ? ip.style.text : "----";
            const std::int64_t weight = ip.weight.value_or(1);
            if (weight < check::kMinWeight || weight > check::kMaxWeight) {
                refusal.refuse(Code::NUMBER_INVALID, ip.weight.value_at,
                               {ip.weight.text, "; Weight must fit in 32 bits"}, ip.path + "/@Weight");
                return std::nullopt;
            }
            out.trail_weight = static_cast<std::int32_t>(weight);
            break;
        }
        case InterpKind::color_morph:
            out.use_findex = ip.use_findex.value_or(0) != 0;
            break;
        default:
            break;
    }
    return out;
}

}  // namespace hsfanim::lower
