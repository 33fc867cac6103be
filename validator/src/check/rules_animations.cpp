// Animation rules A1-A5 (check.h): every animation with interpolators has a
// target after inheritance; looping animations have a length; times and
// counts are not negative and fit the format (hsfanim/check/limits.h);
// AccelTime and DecelTime fit; TicksPerSecond is positive and CurrentTick
// within the Timeline.
//
// Decisions:
// - A1: SegSwitch and InstanceCreate interpolators do not use the
//   animation's Target (reference §6.12: they switch and create the segments
//   their keys name), so an animation with only those needs none.
// - Values are judged after inheritance (resolve.h), once per animation. A
//   diagnostic points at the attribute when the animation writes it itself;
//   one that inherits the value is reported at its own start tag, with a note
//   at the attribute it inherits, so that the parent's line is not repeated
//   for every child.
// - An instance is judged with its source's Timeline and interpolators and
//   its own (inherited) parameters. Its CurrentTick has no effect
//   (rules_instancing), so A5 skips it.
// - A negative Loop is TIME_NEGATIVE only; it does not also count as looping.
// - A3 judges the Delay of the Animdef, of Sensors and of Actions too: they
//   are times like an animation's.
// - A time beyond kMaxTime is TICK_RANGE wherever it is written; A4 and A5
//   still measure the value an animation inherits against its Timeline.
#include <cstdint>
#include <string>
#include <vector>

#include "hsfanim/check/limits.h"
#include "rules.h"

namespace hsfanim::check {
namespace {

using diag::Code;
using model::InterpKind;

// The animation whose Timeline and interpolators `a` plays: itself, or the
// source of an instance; null when an instance's source does not resolve.
const model::Animation* body(const Context& ctx, const ResolvedAnimation& a) {
    if (!a.is_instance()) return a.node;
    if (a.instance_of < 0) return nullptr;
    return ctx.resolved.animations[static_cast<std::size_t>(a.instance_of)].node;
}

// The first Timeline, when it has ticks (T1 and T2 judge the others).
const model::Timeline* timeline(const model::Animation* b) {
    if (b == nullptr || b->timelines.empty() || b->timelines[0].entry_count() == 0) return nullptr;
    return &b->timelines[0];
}

bool loops(const ResolvedAnimation& a) { return a.loop.value > 0 || a.rloop.value != 0; }

bool uses_target(InterpKind kind) {
    return kind != InterpKind::seg_switch && kind != InterpKind::instance_create;
}

template <class T>
bool written_here(const Inherited<T>& v, const ResolvedAnimation& a, const Context& ctx) {
    return v.from >= 0 && &ctx.resolved.animations[static_cast<std::size_t>(v.from)] == &a;
}

// A1
void check_target(const Context& ctx, const ResolvedAnimation& a) {
    const model::Animation* b = body(ctx, a);
    if (b == nullptr || !a.target.value.empty()) return;
    for (const model::Interpolator& ip : b->interpolators) {
        if (uses_target(ip.kind)) {
            ctx.report(Code::ANIMATION_NO_TARGET, a.node->at, {animation_ref(ctx, a)},
                       a.node->path);
            return;
        }
    }
}

// A2
void check_loop(const Context& ctx, const ResolvedAnimation& a, const model::Timeline& t) {
    if (t.tick_at(t.entry_count() - 1) != 0 || !loops(a)) return;
    const bool by_loop = a.loop.value > 0;
    const Inherited<std::int64_t>& why = by_loop ? a.loop : a.rloop;
    auto r =
        ctx.report(Code::LOOP_ZERO_LENGTH, a.node->at, {animation_ref(ctx, a)}, a.node->path);
    if (!written_here(why, a, ctx)) {
        r.note(ctx.at(why.at), std::string(by_loop ? "Loop" : "RLoop") + " is inherited from here");
    }
    if (a.is_instance()) r.note(ctx.at(t.at), "the Timeline it plays is here");
}

// A3 (and A5 for the upper bound of TicksPerSecond): a time in ticks,
// 0..kMaxTime, a Loop, 0..kMaxLoop, or a count, 0..kMaxCount (limits.h).
enum class Range : std::uint8_t { time, loop, count };

void check_range(const Context& ctx, const model::Attr<std::int64_t>& attr, const char* name,
                 const std::string& element_path, Range range = Range::time) {
    if (!attr.present || !attr.value) return;
    const std::int64_t v = *attr.value;
    const std::string path = element_path + "/@" + name;
    const std::int64_t max = range == Range::loop ? kMaxLoop : kMaxCount;
    if (v < 0) {
        ctx.report(Code::TIME_NEGATIVE, attr.value_at, {name, std::to_string(v)}, path);
    } else if (range == Range::time && v > kMaxTime) {
        ctx.report(Code::TICK_RANGE, attr.value_at, {std::to_string(v), std::to_string(kMaxTime)}, path);
    } else if (range != Range::time && v > max) {
        ctx.report(Code::NUMBER_INVALID, attr.value_at,
                   {std::to_string(v), std::string("; ") + name + " must be below " + below_bound(max)}, path);
    }
}

void check_times(const Context& ctx, const model::Animation& n) {
    check_range(ctx, n.delay, "Delay", n.path);
    check_range(ctx, n.accel_time, "AccelTime", n.path);
    check_range(ctx, n.decel_time, "DecelTime", n.path);
    check_range(ctx, n.current_tick, "CurrentTick", n.path);
    check_range(ctx, n.loop, "Loop", n.path, Range::loop);
}

// A4
void check_accel_decel(const Context& ctx, const ResolvedAnimation& a, const model::Timeline& t) {
    const std::int64_t accel = a.accel_time.value;
    const std::int64_t decel = a.decel_time.value;
    if (accel < 0 || decel < 0 || (accel == 0 && decel == 0)) return;  // TIME_NEGATIVE
    const std::int64_t first = t.tick_at(0);
    const std::int64_t last = t.tick_at(t.entry_count() - 1);
    // Negative or unordered ticks have their own diagnostics (T2) and no meaningful length;
    // skipping them also keeps the subtraction below from overflowing.
    if (first < 0 || last < first) return;
    const std::int64_t length = last - first;
    if (decel <= length && accel <= length - decel) return;  // accel + decel <= length, no overflow

    // At the later of the two attributes this animation writes: the one that made them overlap.
    model::Offset at = a.node->at;
    std::string path = a.node->path;
    const bool accel_here = written_here(a.accel_time, a, ctx);
    const bool decel_here = written_here(a.decel_time, a, ctx);
    if (accel_here && (!decel_here || a.accel_time.at > a.decel_time.at)) {
        at = a.accel_time.at;
        path += "/@AccelTime";
    } else if (decel_here) {
        at = a.decel_time.at;
        path += "/@DecelTime";
    }
    auto r =
        ctx.report(Code::ACCEL_DECEL_TOO_LONG, at,
                   {std::to_string(accel), std::to_string(decel), std::to_string(length)}, path);
    if (!accel_here && a.accel_time.from >= 0) {
        r.note(ctx.at(a.accel_time.at), "AccelTime is inherited from here");
    }
    if (!decel_here && a.decel_time.from >= 0) {
        r.note(ctx.at(a.decel_time.at), "DecelTime is inherited from here");
    }
}

// A5, CurrentTick
void check_current_tick(const Context& ctx, const ResolvedAnimation& a, const model::Timeline& t) {
    if (a.is_instance() || a.current_tick.from < 0) return;
    if (loops(a)) return;  // a looping animation wraps CurrentTick into its Timeline
    const std::int64_t last = t.tick_at(t.entry_count() - 1);
    if (a.current_tick.value <= last) return;
    const bool here = written_here(a.current_tick, a, ctx);
    auto r = ctx.report(Code::CURRENT_TICK_RANGE, here ? a.current_tick.at : a.node->at,
                        {std::to_string(a.current_tick.value), std::to_string(last)},
                        here ? a.node->path + "/@CurrentTick" : a.node->path);
    if (!here) r.note(ctx.at(a.current_tick.at), "CurrentTick is inherited from here");
}

}  // namespace

void check_animations(const Context& ctx) {
    const model::Animdef& root = ctx.doc.animdef;
    if (root.ticks_per_second.value && *root.ticks_per_second.value <= 0) {
        ctx.report(Code::TICKS_PER_SECOND, root.ticks_per_second.value_at,
                   {std::to_string(*root.ticks_per_second.value)}, root.path + "/@TicksPerSecond");
    } else {
        check_range(ctx, root.ticks_per_second, "TicksPerSecond", root.path, Range::count);
    }
    check_range(ctx, root.delay, "Delay", root.path);
    for (const model::Sensor& s : root.sensors) {
        check_range(ctx, s.delay, "Delay", s.path);
        for (const model::Action& act : s.actions) check_range(ctx, act.delay, "Delay", act.path);
    }

    for (const ResolvedAnimation& a : ctx.resolved.animations) {
        check_times(ctx, *a.node);
        check_target(ctx, a);
        const model::Timeline* t = timeline(body(ctx, a));
        if (t == nullptr) continue;
        check_loop(ctx, a, *t);
        check_accel_decel(ctx, a, *t);
        check_current_tick(ctx, a, *t);
    }
}

}  // namespace hsfanim::check
