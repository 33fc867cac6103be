// Instancing rules I1-I2 (check.h):
//   I1 InstanceOf resolves (INSTANCE_UNRESOLVED), its source is not itself
//      an instance (INSTANCE_CHAIN), and instances do not form cycles
//      (INSTANCE_CYCLE);
//   I2 what instancing ignores is noted (INSTANCE_NO_EFFECT).
//
// Decisions. The specification: an instance "reuses" another animation's
// timeline and interpolators on its own target; the Target of the
// "instanced" animation (the source) "will be ignored and replaced by the
// Target of the instanciating animation", and "CurrentTick and Active do not
// apply for instanced animations". DECISIONS §5.6 turns that into: the
// source's Target is replaced, CurrentTick/Active set on it are noted as
// without effect. Read precisely, all three are statements about what the
// instance takes from its source, not about the source's own playback (the
// source still plays itself on its own Target, as the valid corpus's
// instancing/instance_of.xml shows). So:
// - An instance's own Timelines and interpolators are unused: a note at
//   each, naming the source whose ones are used.
// - CurrentTick and Active written on a source (not inherited by it from an
//   enclosing animation, where the user did not write them for the source)
//   do not carry over to its instances, which have their own (written or
//   default): one note per attribute per source, naming its instances.
// - The source's Target is not noted: replacing it is the point of
//   instancing, and the source itself still uses it.
// - Everything else an instance writes (Target, Loop, RLoop, Delay, Active,
//   CurrentTick, AccelTime, DecelTime) is its own and takes effect.
// - InstanceOf is resolved relative to the instance's scope first (its
//   siblings, then its parent's siblings, ..., then the top level), with or
//   without an "ANIM:" prefix; suggestions are offered in the same relative
//   spelling.
// - An animation that instances itself or one of its own ancestors forms a
//   cycle; a cycle is reported once, at its first member in document order.
//   An instance whose source is an instance is a chain, also when the chain
//   runs into a cycle further on (that cycle is reported on its own).
#include <algorithm>
#include <string>
#include <vector>

#include "rules.h"
#include "suggest.h"

namespace hsfanim::check {
namespace {

using diag::Code;

const ResolvedAnimation& anim(const Context& ctx, int i) {
    return ctx.resolved.animations[static_cast<std::size_t>(i)];
}

bool is_ancestor(const Context& ctx, int ancestor, int of) {
    for (int p = anim(ctx, of).parent; p >= 0; p = anim(ctx, p).parent) {
        if (p == ancestor) return true;
    }
    return false;
}

// Every animation name, plus the names relative to each scope the instance's
// InstanceOf is looked up in, so that a misspelt sibling is suggested as
// written ("front_whel" -> "front_wheel", not "car/front_wheel").
std::vector<std::string> candidates(const Context& ctx, int scope) {
    std::vector<std::string> out = ctx.resolved.animation_names();
    const std::size_t all = out.size();
    for (int s = scope; s >= 0; s = anim(ctx, s).parent) {
        const std::string& prefix = anim(ctx, s).name;
        if (prefix.empty()) continue;
        for (std::size_t i = 0; i < all; ++i) {
            const std::string& n = out[i];
            if (n.size() > prefix.size() + 1 && n.compare(0, prefix.size(), prefix) == 0 &&
                n[prefix.size()] == '/') {
                out.push_back(n.substr(prefix.size() + 1));
            }
        }
    }
    return out;
}

std::string strip_anim(const std::string& name) {
    return name.compare(0, 5, "ANIM:") == 0 ? name.substr(5) : name;
}

std::string quoted_list(const std::vector<std::string>& names) {
    std::string out;
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (i > 0) out += i + 1 == names.size() ? " and " : ", ";
        out += "'" + names[i] + "'";
    }
    return out;
}

void check_source(const Context& ctx, int self) {
    const ResolvedAnimation& a = anim(ctx, self);
    const model::Attr<std::string>& io = a.node->instance_of;
    const std::string path = a.node->path + "/@InstanceOf";
    const std::string label = animation_label(ctx, a);
    const int src = a.instance_of;
    if (src < 0) {
        const std::string name = strip_anim(io.text);
        ctx.report(Code::INSTANCE_UNRESOLVED, io.value_at,
                   {io.text, did_you_mean(name, candidates(ctx, a.parent))}, path);
        return;
    }
    if (src == self) {
        ctx.report(Code::INSTANCE_CYCLE, io.value_at, {label + " -> " + label}, path);
        return;
    }
    if (is_ancestor(ctx, src, self)) {
        const std::string outer = animation_label(ctx, anim(ctx, src));
        ctx.report(Code::INSTANCE_CYCLE, io.value_at,
                   {label + " -> " + outer + ", which encloses " + label}, path);
        return;
    }
    if (!anim(ctx, src).is_instance()) return;

    // Follow InstanceOf until a non-instance, an unresolved name or a repeat.
    std::vector<int> chain{self};
    int cur = src;
    while (cur >= 0 && anim(ctx, cur).is_instance() &&
           std::find(chain.begin(), chain.end(), cur) == chain.end()) {
        chain.push_back(cur);
        cur = anim(ctx, cur).instance_of;
    }
    std::string text;
    for (const int i : chain) text += animation_label(ctx, anim(ctx, i)) + " -> ";
    if (cur >= 0) {
        text += animation_label(ctx, anim(ctx, cur));
    } else {
        text += anim(ctx, chain.back()).node->instance_of.text;  // unresolved: as written
    }
    if (cur == self) {
        // A cycle through this animation: once, at its first member.
        if (*std::min_element(chain.begin(), chain.end()) == self) {
            ctx.report(Code::INSTANCE_CYCLE, io.value_at, {text}, path);
        }
        return;
    }
    const ResolvedAnimation& s = anim(ctx, src);
    ctx.report(Code::INSTANCE_CHAIN, io.value_at, {label, text}, path)
        .note(ctx.at(s.node->instance_of.value_at),
              "'" + animation_label(ctx, s) + "' is an instance here");
}

// I2 on the instance: its own Timeline and interpolators are not used.
void check_unused_parts(const Context& ctx, const ResolvedAnimation& a) {
    const std::string label = animation_label(ctx, a);
    const std::string src = a.instance_of >= 0 ? animation_label(ctx, anim(ctx, a.instance_of))
                                               : a.node->instance_of.text;
    for (const model::Timeline& t : a.node->timelines) {
        ctx.report(Code::INSTANCE_NO_EFFECT, t.at,
                   {"Timeline", label, "an instance uses the Timeline of '" + src + "'"}, t.path);
    }
    for (const model::Interpolator& ip : a.node->interpolators) {
        ctx.report(
            Code::INSTANCE_NO_EFFECT, ip.at,
            {interpolator_label(ip), label, "an instance uses the interpolators of '" + src + "'"},
            ip.path);
    }
}

// I2 on a source: CurrentTick and Active written on it stay with it.
void check_source_attributes(const Context& ctx, int src, const std::vector<int>& instances) {
    const ResolvedAnimation& s = anim(ctx, src);
    std::vector<std::string> names;
    for (const int i : instances) names.push_back(animation_label(ctx, anim(ctx, i)));
    const std::string why = (names.size() == 1 ? "instance " : "instances ") + quoted_list(names) +
                            (names.size() == 1 ? " has its own" : " have their own");
    const std::string label = animation_label(ctx, s);
    if (s.node->current_tick.present) {
        ctx.report(Code::INSTANCE_NO_EFFECT, s.node->current_tick.value_at,
                   {"CurrentTick", label, why}, s.node->path + "/@CurrentTick");
    }
    if (s.node->active.present) {
        ctx.report(Code::INSTANCE_NO_EFFECT, s.node->active.value_at, {"Active", label, why},
                   s.node->path + "/@Active");
    }
}

}  // namespace

void check_instancing(const Context& ctx) {
    const int n = static_cast<int>(ctx.resolved.animations.size());
    std::vector<std::vector<int>> instances_of(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const ResolvedAnimation& a = anim(ctx, i);
        if (!a.is_instance()) continue;
        check_source(ctx, i);
        check_unused_parts(ctx, a);
        const int src = a.instance_of;
        if (src >= 0 && src != i && !anim(ctx, src).is_instance() && !is_ancestor(ctx, src, i)) {
            instances_of[static_cast<std::size_t>(src)].push_back(i);
        }
    }
    for (int i = 0; i < n; ++i) {
        if (!instances_of[static_cast<std::size_t>(i)].empty()) {
            check_source_attributes(ctx, i, instances_of[static_cast<std::size_t>(i)]);
        }
    }
}

}  // namespace hsfanim::check
