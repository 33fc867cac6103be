// Player: scheduling, the clock, controls and read-back.
//
// Semantics decisions taken here (DECISIONS §5, reference §6.2-§6.4):
//   - Every animation has its own clock: a top-level one waits the
//     Document's Delay plus its own Delay from tick 0; a nested one's clock
//     runs only once its parent's has started (parent scheduled, its delay
//     over), and then waits the part of its own Delay that exceeds its
//     parent's (its Delay counts from the same origin as its parent's: an
//     inherited Delay adds nothing, a smaller one none; the compiled Delay is
//     resolved, so an inherited one cannot be told from an equal one). Then
//     its relative tick starts at CurrentTick. Initial scheduling, RESET,
//     RESTART and ACTIVATE all use this one rule (child_wait).
//   - The length of an animation is the tick of its last key over all its
//     interpolators (keys past the last tick extend its last interval), at
//     least the last tick; a cycle runs from its first tick to it (clock.h).
//   - An animation is running from its first tick (r >= t_0) until it
//     finishes or is stopped: before it nothing is applied (reference §6.1).
//   - advance moves the clock in sub-steps that end exactly at every event:
//     a delay running out, an animation reaching its end, a sensor arming, a
//     delayed action falling due; channels are evaluated once, at the end.
//     The events wait in queues ordered by tick (event_queue.h), and an
//     animation's delay and position are brought up to date only when it is
//     read or changed (sync): a sub-step costs O(log n) per event it holds,
//     never a pass over every animation or sensor, so that a call of many
//     events costs what they do, not their number times the file's size.
//   - Controls act on the whole subtree. activate continues from the current
//     position (a finished animation starts over), deactivate stops where it
//     is, reset stops and applies position 0, restart starts over at 0.
//   - An animation is applied while its clock runs, and once more on the
//     step it finishes or is reset; targets keep what was applied last.
//   - Several animations on one target apply in animation order, channels in
//     document order, each replacing its component (§6.8).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "hsfanim/rt/clock.h"
#include "state.h"

namespace hsfanim::rt {
namespace {

using flatbuffers::uoffset_t;

constexpr double inf = std::numeric_limits<double>::infinity();
// A call's bound on events (begin): 4 per animation, sensor and condition, and this many more.
constexpr std::uint64_t max_more_events = 400000;

double first_tick(const Anim& a) { return a.first; }

// The relative tick at which the last cycle ends (clock.h phase).
double total_length(const Anim& a) { return a.total; }

double compute_total_length(const Anim& a) {
    const std::uint32_t loop = a.loop;
    const double start = first_tick(a);
    const double length = a.length - start;
    if (loop == 1 && length > 0) return inf;
    const double cycle = a.rloop ? 2 * length : length;
    return start + (loop == 0 ? 1.0 : static_cast<double>(loop)) * std::max(0.0, cycle);
}

template <class F>
void subtree(Player::State& s, std::uint32_t i, F f) {
    const std::uint32_t end = i + 1 + s.anims[i].a->descendant_count();
    for (std::uint32_t j = i; j < end; ++j) f(s.anims[j], j);
}

// Brings a's delay and position up to s.now: what one sub-step does to them
// (the delay runs out first, then the position moves), over every sub-step
// since `at`. No event of a's falls between (reschedule queues it, and step
// ends a sub-step there), so its state was the same over all of them.
void sync(const Player::State& s, Anim& a) {
    double d = s.now - a.at;
    a.at = s.now;
    if (!a.ticking || d <= 0) return;
    if (a.wait > 0) {
        const double w = std::min(a.wait, d);
        a.wait -= w;
        d -= w;
        if (a.wait > 0) return;
    }
    if (!a.finished) a.r += d;
}

// Queues animation i's next event from its state (synced): its delay
// running out, its first tick, or its end; none while its clock stands or
// once it finished. Judges again the level sensors watching it when whether
// it runs changed.
void reschedule(Player::State& s, std::uint32_t i) {
    Anim& a = s.anims[i];
    const bool running = anim_running(s, i);
    if (running != a.running_seen) {
        a.running_seen = running;
        judge_again(s, s.index.level_by_animation.row(i));
    }
    double at = inf;
    a.due = Due::idle;
    if (!a.ticking || a.finished) {
        // its clock stands, or it is over: no event
    } else if (a.wait > 0) {
        a.due = Due::wait, at = s.now + a.wait;
    } else if (a.r < first_tick(a)) {
        a.due = Due::start, at = s.now + (first_tick(a) - a.r);
    } else if (total_length(a) < inf) {
        a.due = Due::finish, at = s.now + std::max(0.0, total_length(a) - a.r);
    }
    if (a.due == Due::idle) {
        s.clock.erase(i);
    } else {
        s.clock.set(i, at);
    }
}

// After the subtree of `root` changed (synced before): whose clocks run, in
// pre-order (a parent before its children): a clock runs when its animation
// is scheduled and every ancestor is scheduled with its delay over.
void refresh(Player::State& s, std::uint32_t root) {
    subtree(s, root, [&](Anim& a, std::uint32_t j) {
        sync(s, a);
        bool runs = a.scheduled;
        if (runs && a.parent >= 0) {
            const Anim& p = s.anims[static_cast<std::size_t>(a.parent)];
            runs = p.ticking && p.wait <= 0;
        }
        a.ticking = runs;
        reschedule(s, j);
    });
}

// Brings the subtree of `anim` up to s.now, before a control changes it,
// and spends its size of the call's bound: the control walks it twice more
// (and its delays' ends, each once per subtree below, no more than the
// nesting depth times). A delay's end by itself spends nothing more: the
// control or the seek that set it up has.
void sync_subtree(Player::State& s, std::uint32_t anim) {
    spend(s, std::uint64_t{1} + s.anims[anim].a->descendant_count());
    subtree(s, anim, [&](Anim& a, std::uint32_t) { sync(s, a); });
}

// The ticks an animation waits once its parent has started (top level: from
// tick 0); Anim::child_wait keeps it (Player::create).
double child_wait(const fb::Document& d, const fb::Animation& a) {
    if (a.parent() < 0) return static_cast<double>(d.delay()) + a.delay();
    const fb::Animation* p = d.animations()->Get(static_cast<uoffset_t>(a.parent()));
    return a.delay() > p->delay() ? static_cast<double>(a.delay() - p->delay()) : 0.0;
}

// The timeline interval of animation `a` that locate starts its search at.
void set_hint(Anim& a, std::uint32_t k) {
    a.hint = k;
    const bool span = std::size_t{k} + 1 < a.ticks.size();
    a.span_lo = span ? a.ticks[k] : 0;
    a.span_hi = span ? a.ticks[k + 1] : 0;  // an empty span holds no position
}

// Back to locate's search from interval 0 (without reading the ticks: a seek
// does this for every animation).
void forget_hint(Anim& a) {
    a.hint = 0;
    a.span_lo = a.span_hi = 0;
}

void reset_channels(Player::State& s, std::uint32_t anim) {
    Anim& a = s.anims[anim];
    forget_hint(a);
    for (std::uint32_t c = a.first_channel; c < a.first_channel + a.channel_count; ++c) s.channels[c].captured = false;
}

// Pass 1 of an evaluation for animation a: where it is, before its channels
// are evaluated (nothing a channel writes changes where any animation is).
void locate_animation(const Player::State& s, Anim& a) {
    sync(s, a);
    a.runs = a.ticking && a.wait <= 0 && !a.finished;
    a.ph = phase(a.runs || a.evaluate_once ? a.r : -1, a.ticks, a.length, a.loop, a.rloop, a.accel, a.decel);
    a.located = false;
    if (!a.ph.started || !a.has_timeline) return;
    // The channels share the timeline and the position: one locate for all.
    // Inside the last interval (forward playback, most frames) that is
    // locate's answer, computed as locate computes it.
    const double r = a.ph.position;
    if (r > a.span_lo && r <= a.span_hi) {
        a.tp = TimelinePos{false, a.hint, (r - a.span_lo) / (a.span_hi - a.span_lo)};
    } else {
        a.tp = locate(a.ticks, r, a.hint);
        if (a.tp.before) return;
        set_hint(a, a.tp.k);
    }
    a.located = true;
}

constexpr std::size_t prefetch_ahead = 8;  // animations

bool same(const Vec3& a, const Vec3& b) { return a.x == b.x && a.y == b.y && a.z == b.z; }
bool same(const Quat& a, const Quat& b) { return a.x == b.x && a.y == b.y && a.z == b.z && a.w == b.w; }
bool same(const MorphState& a, const MorphState& b) { return a.from == b.from && a.to == b.to && a.weight == b.weight; }

// Whether an animation's reported state differs (AnimationState::changed).
bool differs(const AnimationState& a, const AnimationState& b) {
    return a.seg_switch != b.seg_switch || std::memcmp(a.instance, b.instance, sizeof a.instance) != 0 ||
           a.running != b.running || a.finished != b.finished || a.scheduled != b.scheduled;
}

// Pass 2 for animation i: its reported state and its channels.
void evaluate_animation(Player::State& s, std::uint32_t i) {
    Anim& a = s.anims[i];
    AnimationState& o = s.out[i];
    const Phase& ph = a.ph;
    o.scheduled = a.scheduled && !a.finished;
    o.finished = a.finished;
    o.tick = a.r;
    if (!ph.started) {
        o.running = false;
        return;
    }
    o.position = ph.position;
    o.running = a.runs && a.r >= first_tick(a);
    a.evaluate_once = false;
    if (a.located) evaluate_channels(s, a, ph.finished && !a.rloop);
}

// Every call evaluates once, at its end: out's `changed` is set here, against
// out before the call (a seek reset it, so its state before is previous_out).
void evaluate(Player::State& s) {
    // One pass over the animations: each is located (pass 1) a few ahead of
    // the one evaluated (pass 2), and the cache is asked then for what its
    // channels will read on entering a new key segment: in a large program
    // those loads are random and were most of a seek's time; asked for
    // early, they overlap instead of each waiting for the one before. (Two
    // passes read every Anim twice: in a large program, twice from memory.)
    const auto locate_ahead = [&](std::size_t i) {
        if (i >= s.anims.size()) return;
        Anim& a = s.anims[i];
        locate_animation(s, a);
        if (a.located) prefetch_keys(s, a);
    };
    for (std::size_t i = 0; i < prefetch_ahead; ++i) locate_ahead(i);
    for (std::uint32_t i = 0; i < s.anims.size(); ++i) {
        locate_ahead(i + prefetch_ahead);
        const AnimationState before = s.rewound ? s.previous_out[i] : s.out[i];
        evaluate_animation(s, i);
        s.out[i].changed = differs(s.out[i], before);
    }
    // Only a written target's matrix can change. For one whose pose alone
    // was kept, changed_matrix is found here, against the matrix before.
    for (std::size_t k = 0; k < s.written_count; ++k) {
        const std::uint32_t t = s.written[k];
        TargetState& ts = s.targets[t];
        if (ts.matrix_key) continue;
        const Mat4 m = compose(ts.translation, ts.rotation, ts.scale, s.pivots[t]);
        if (s.written_in[t].all != s.call) {
            ts.changed = std::memcmp(m.m, ts.matrix.m, sizeof m.m) != 0 ? changed_matrix : 0U;
        }
        ts.matrix = m;
    }
}

// The start of every call: the targets the last call wrote are unchanged
// until written again (finish reports only what this call wrote).
void begin(Player::State& s) {
    // A bound on the events of a call keeps chains of events that feed each
    // other (an animation of length 0 restarted by its own finish) finite
    // and a call's cost bounded by the file's size: past it, the rest of the
    // call's time is dropped, and the events still due wait for the next
    // call. Every sub-step but the last takes an event, so it bounds them too.
    s.events_left = max_more_events + 4 * (std::uint64_t{s.anims.size()} + s.sensors.size() + s.conditions);
    for (std::size_t k = 0; k < s.written_count; ++k) s.targets[s.written[k]].changed = 0;
    s.written_count = 0;
    if (++s.call == 0) {  // after 2^32 calls: no target is marked written by the new call 1
        std::fill(s.written_in.begin(), s.written_in.end(), Player::State::Written{});
        s.call = 1;
    }
    std::copy(s.trails.begin(), s.trails.end(), s.previous_trails.begin());
    s.previous_camera = s.camera;
    std::copy(s.colors.begin(), s.colors.end(), s.previous_colors.begin());
}

void finish(Player::State& s) {
    for (std::size_t i = 0; i < s.colors.size(); ++i) {
        s.colors[i].changed = !same(s.colors[i].rgb, s.previous_colors[i].rgb) || s.colors[i].set != s.previous_colors[i].set;
    }
    for (std::size_t i = 0; i < s.trails.size(); ++i) {
        s.trails[i].changed = s.trails[i].first != s.previous_trails[i].first || s.trails[i].last != s.previous_trails[i].last;
    }
    const CameraState& pc = s.previous_camera;
    s.camera.changed = !same(s.camera.position, pc.position) || !same(s.camera.target, pc.target) ||
                       !same(s.camera.up, pc.up) || s.camera.field[0] != pc.field[0] || s.camera.field[1] != pc.field[1];
    const auto pose_changes = [](const TargetState& t, const Vec3& translation, const Quat& rotation, const Vec3& scale) {
        return (same(t.translation, translation) ? 0U : changed_translation) |
               (same(t.rotation, rotation) ? 0U : changed_rotation) | (same(t.scale, scale) ? 0U : changed_scale);
    };
    for (std::size_t k = 0; k < s.written_count; ++k) {
        TargetState& t = s.targets[s.written[k]];
        if (s.written_in[s.written[k]].all != s.call) {  // the pose alone, and the matrix (evaluate)
            const Pose& p = s.previous_pose[s.written[k]];
            t.changed = pose_changes(t, p.translation, p.rotation, p.scale) | (t.changed & changed_matrix);
            continue;
        }
        const TargetState& p = s.previous[s.written[k]];
        std::uint32_t c = pose_changes(t, p.translation, p.rotation, p.scale);
        if (std::memcmp(t.matrix.m, p.matrix.m, sizeof t.matrix.m) != 0) c |= changed_matrix;
        if (t.visible != p.visible) c |= changed_visible;
        if (t.attribute != p.attribute) c |= changed_attribute;
        if (t.segment != p.segment) c |= changed_segment;
        if (!same(t.vertex_morph, p.vertex_morph)) c |= changed_vertex_morph;
        if (!same(t.color_morph, p.color_morph)) c |= changed_color_morph;
        for (std::uint32_t i = t.first_color; i < t.first_color + t.color_count; ++i) {
            if (s.colors[i].changed) c |= changed_color;
        }
        for (std::uint32_t i = t.first_trail; i < t.first_trail + t.trail_count; ++i) {
            if (s.trails[i].changed) c |= changed_trail;
        }
        t.changed = c;
    }
    s.rewound = false;
}

// The tick of the next event; inf when none.
double next_event(const Player::State& s) {
    const double next = s.clock.empty() ? inf : s.clock.top_time();
    return std::min(next, next_sensor_event(s));
}

// Whether an animation event is due: take_due has work (its callers ask
// first, since most sub-steps have one event and call it three times).
bool clock_due(const Player::State& s) { return s.events_left > 0 && !s.clock.empty() && s.clock.top_time() <= s.now; }

// Takes the animation events due by s.now off the clock: a delay that ran out
// (its subtree's clocks may start), a first tick reached, and, into
// s.finishing, the ends; an end of an animation before `cursor` waits for
// the next sub-step (finish_due has gone past it, as a pass in animation
// order would have). A due event happens at its tick: what it waited for is
// over, whatever rounding left of it.
void take_due(Player::State& s, std::uint32_t cursor) {
    while (clock_due(s)) {
        --s.events_left;
        const std::uint32_t i = s.clock.pop();
        Anim& a = s.anims[i];
        sync(s, a);
        switch (a.due) {
            case Due::wait:
                a.wait = 0;
                refresh(s, i);
                break;
            case Due::start:
                a.r = std::max(a.r, first_tick(a));
                reschedule(s, i);
                break;
            case Due::finish:
                a.r = std::max(a.r, total_length(a));
                a.due = Due::idle;
                (i >= cursor ? s.finishing : s.held).set(i, i);
                break;
            case Due::idle: break;
        }
    }
}

// Finishes, in animation order, the animations at their end: the final
// state is applied on this sub-step, then ONANIMFINISHED (whose actions may
// start, stop or end others: those after it are judged in this pass).
void finish_due(Player::State& s) {
    if (clock_due(s)) take_due(s, 0);
    while (!s.finishing.empty()) {
        const std::uint32_t i = s.finishing.pop();
        Anim& a = s.anims[i];
        sync(s, a);
        if (a.ticking && a.wait <= 0 && !a.finished && a.r >= total_length(a)) {
            a.finished = true;  // stays scheduled: its children keep their clock
            a.evaluate_once = true;
            reschedule(s, i);
            // Without a sensor on this end or an action pending, the event has nothing to do.
            if (s.pending_count > 0 || !s.index.finished.row(i).empty()) {
                fire_event(s, fb::Event::OnAnimFinished, fb::RefKind::Animation, static_cast<std::int32_t>(i), nullptr);
            }
        }
        if (clock_due(s)) take_due(s, i + 1);
    }
    while (!s.held.empty()) reschedule(s, s.held.pop());  // due again at s.now: the next sub-step
}

void step(Player::State& s, double ticks) {
    double remaining = ticks;
    // Each sub-step ends at an event or the end; the call's bound (begin)
    // keeps chains of events that feed each other finite.
    while (s.events_left > 0) {
        const double next = next_event(s);
        if (next - s.now < remaining) {
            remaining -= std::max(0.0, next - s.now);
            s.now = std::max(s.now, next);
        } else {
            s.now += remaining;
            remaining = 0;
        }
        // Each part is called only when it has work (most sub-steps of a
        // large call end one animation and have nothing else to do): without
        // a level sensor to judge, check_level_sensors would only run the due
        // actions, which run_due_actions has just run.
        if (clock_due(s)) take_due(s, 0);
        if (!s.arming.empty()) arm_due_sensors(s);
        finish_due(s);
        if (s.pending_count > 0) run_due_actions(s);
        if (!s.level_dirty.empty()) check_level_sensors(s);
        if (remaining <= 0) break;
    }
    evaluate(s);
}

}  // namespace

// Whether its clock runs and it has reached its first tick (a start event
// sets r there, so that r, kept at `at`, tells it between syncs).
bool anim_running(const Player::State& s, std::uint32_t anim) {
    const Anim& a = s.anims[anim];
    return a.ticking && a.wait <= 0 && !a.finished && a.r >= first_tick(a);
}

void schedule_initial(Player::State& s) {
    s.clock.clear();
    s.finishing.clear();
    for (std::uint32_t i = 0; i < s.anims.size(); ++i) {
        Anim& a = s.anims[i];
        a.scheduled = a.active;
        a.wait = a.child_wait;
        a.r = a.current_tick;
        a.at = s.now;
        a.ticking = false;
        a.finished = false;
        a.evaluate_once = false;
    }
    // In pre-order, a parent's clock is known before its children's.
    for (std::uint32_t i = 0; i < s.anims.size(); i += 1 + s.anims[i].a->descendant_count()) refresh(s, i);
}

void control_activate(Player::State& s, std::uint32_t anim, double delay) {
    if (anim >= s.anims.size()) return;
    if (s.anims[anim].finished) {
        control_restart(s, anim, delay);
        return;
    }
    // Continue: the animation waits `delay`, its descendants keep what is left of their own waits.
    sync_subtree(s, anim);
    subtree(s, anim, [&](Anim& a, std::uint32_t) { a.scheduled = true; });
    s.anims[anim].wait = delay;
    refresh(s, anim);
}

void control_deactivate(Player::State& s, std::uint32_t anim) {
    if (anim >= s.anims.size()) return;
    sync_subtree(s, anim);
    subtree(s, anim, [&](Anim& a, std::uint32_t) { a.scheduled = false; });
    refresh(s, anim);
}

// Rewinds the subtree: position 0, each descendant waiting child_wait again.
void rewind(Player::State& s, std::uint32_t anim) {
    subtree(s, anim, [&](Anim& a, std::uint32_t j) {
        a.finished = false;
        a.r = 0;
        a.wait = j == anim ? 0 : a.child_wait;
        reset_channels(s, j);
    });
}

void control_reset(Player::State& s, std::uint32_t anim) {
    if (anim >= s.anims.size()) return;
    sync_subtree(s, anim);
    rewind(s, anim);
    subtree(s, anim, [&](Anim& a, std::uint32_t) {
        a.scheduled = false;
        a.evaluate_once = true;
    });
    refresh(s, anim);
}

void control_restart(Player::State& s, std::uint32_t anim, double delay) {
    if (anim >= s.anims.size()) return;
    sync_subtree(s, anim);
    rewind(s, anim);
    subtree(s, anim, [&](Anim& a, std::uint32_t) { a.scheduled = true; });
    s.anims[anim].wait = delay;
    refresh(s, anim);
}

// ---- Player ----------------------------------------------------------------------------------

Player::Player(std::unique_ptr<State> state) : s_(std::move(state)) {}
Player::Player(Player&&) noexcept = default;
Player& Player::operator=(Player&&) noexcept = default;
Player::~Player() = default;

std::optional<Player> Player::create(const Program& program) {
    auto s = std::unique_ptr<State>(new (std::nothrow) State());
    if (!s) return std::nullopt;
    const fb::Document& d = program.document();
    s->program = &program;
    s->doc = &d;
    const std::uint32_t nt = program.target_count();
    const std::uint32_t na = program.animation_count();
    s->targets.resize(nt);
    s->pivots.resize(nt);
    for (std::uint32_t t = 0; t < nt; ++t) {
        const fb::Target* ft = d.targets()->Get(t);
        TargetState& ts = s->targets[t];
        if (const fb::Vec3* p = ft->pivot()) s->pivots[t] = {p->x(), p->y(), p->z()};
        if (const fb::Quat* q = ft->rotation()) ts.rotation = {q->x(), q->y(), q->z(), q->w()};
        if (const fb::Vec3* v = ft->scale()) ts.scale = {v->x(), v->y(), v->z()};
    }
    // Channels, colour and trail slots (grouped by target).
    std::uint32_t nc = 0;
    for (std::uint32_t i = 0; i < na; ++i) nc += d.animations()->Get(i)->interpolator_count();
    s->channels.resize(nc);
    s->hot.resize(nc);
    std::uint32_t turns = 0;
    s->anims.resize(na);
    s->out.resize(na);
    s->clock.reset(na);
    s->finishing.reset(na);
    s->held.reset(na);
    std::uint32_t c = 0;
    for (std::uint32_t i = 0; i < na; ++i) {
        const fb::Animation* fa = d.animations()->Get(i);
        Anim& a = s->anims[i];
        a.a = fa;
        a.first_channel = c;
        a.channel_count = fa->interpolator_count();
        if (fa->timeline() >= 0) {
            a.ticks = Ticks(*d.timelines()->Get(static_cast<uoffset_t>(fa->timeline())));
            const fb::Timeline* tl = d.timelines()->Get(static_cast<uoffset_t>(fa->timeline()));
            if (tl->modifiers() != nullptr) a.tl_mods = tl->modifiers()->Get(0);
            if (tl->tcb() != nullptr) a.tl_tcb = tl->tcb()->Get(0);
            a.length = a.ticks.back();
            a.first = a.ticks[0];
        }
        a.parent = fa->parent();
        a.active = fa->active();
        a.child_wait = child_wait(d, *fa);
        a.current_tick = fa->current_tick();
        a.loop = fa->loop();
        a.rloop = fa->rloop();
        a.has_timeline = fa->timeline() >= 0;
        a.accel = fa->accel_time();
        a.decel = fa->decel_time();
        for (std::uint32_t k = 0; k < fa->interpolator_count(); ++k, ++c) {
            Channel& ch = s->channels[c];
            ch.animation = i;
            ch.ip = d.interpolators()->Get(fa->first_interpolator() + k);
            if (ch.ip->modifiers() != nullptr) ch.mods = ch.ip->modifiers()->Get(0);
            if (ch.mods != nullptr && (ch.mods[0].flags() & fb::KeyFlags::Hold) != fb::KeyFlags::NONE) {
                s->capturing.push_back(c);
            }
            ch.keys = KeyReader(*ch.ip);
            ch.key_count = ch.ip->key_count();
            ch.keys_per_tick = ch.ip->keys_per_tick();
            ch.target = fa->target() < 0 ? none : static_cast<std::uint32_t>(fa->target());
            if (ch.target != none) ch.camera = d.targets()->Get(ch.target)->camera();
            const double last = time_of(a.ticks, static_cast<double>(ch.ip->key_count() - 1) / ch.ip->keys_per_tick());
            a.length = std::max(a.length, last);
        }
        a.total = compute_total_length(a);
        for (std::uint32_t k = a.first_channel; k < c; ++k) {
            const Channel& ch = s->channels[k];
            HotChannel& h = s->hot[k];
            h.path = channel_path(a, ch);
            h.camera = ch.camera != fb::CameraRole::None;
            h.target = ch.target;
            h.key_count = ch.key_count;
            h.keys_per_tick = ch.keys_per_tick;
            h.keys = ch.keys.records();
            if (h.path == Path::slerp) h.turn = turns++;
        }
    }
    s->turns.resize(turns);
    // The channels of each target, in channel order.
    std::vector<std::uint32_t> by_target(nc);
    for (std::uint32_t k = 0; k < nc; ++k) by_target[k] = k;
    std::stable_sort(by_target.begin(), by_target.end(),
                     [&](std::uint32_t a, std::uint32_t b) { return s->channels[a].target < s->channels[b].target; });
    std::size_t next = 0;
    for (std::uint32_t t = 0; t < nt; ++t) {
        TargetState& ts = s->targets[t];
        ts.first_color = static_cast<std::uint32_t>(s->colors.size());
        ts.first_trail = static_cast<std::uint32_t>(s->trails.size());
        for (; next < nc && s->channels[by_target[next]].target == t; ++next) {
            const std::uint32_t k = by_target[next];
            Channel& ch = s->channels[k];
            if (ch.ip->kind() == fb::InterpolatorKind::Color) {
                ch.slot = static_cast<std::uint32_t>(s->colors.size());
                ColorState cs;
                cs.interpolator = s->anims[ch.animation].a->first_interpolator() + (k - s->anims[ch.animation].first_channel);
                cs.component = static_cast<std::uint8_t>(ch.ip->color_component());
                s->colors.push_back(cs);
            } else if (ch.ip->kind() == fb::InterpolatorKind::Trail) {
                ch.slot = static_cast<std::uint32_t>(s->trails.size());
                TrailState tr;
                tr.channel = k;
                s->trails.push_back(tr);
            }
        }
        ts.first_sub_target = static_cast<std::uint32_t>(s->sub_targets.size());
        if (const auto* subs = d.targets()->Get(t)->sub_targets()) {
            for (uoffset_t k = 0; k < subs->size(); ++k) {
                const fb::SubTarget* st = subs->Get(k);
                SubTargetState out;
                out.name = st->name() == nullptr ? "" : st->name()->c_str();
                out.type = static_cast<std::uint8_t>(st->type());
                if (st->indices() != nullptr) out.indices = {st->indices()->data(), st->indices()->size()};
                s->sub_targets.push_back(out);
            }
        }
        ts.sub_target_count = static_cast<std::uint32_t>(s->sub_targets.size()) - ts.first_sub_target;
        ts.color_count = static_cast<std::uint32_t>(s->colors.size()) - ts.first_color;
        ts.trail_count = static_cast<std::uint32_t>(s->trails.size()) - ts.first_trail;
    }
    // Strings that name a target's segment (SegSwitch visibility): the first target with that SPATH.
    const std::uint32_t ns = d.strings() == nullptr ? 0 : d.strings()->size();
    s->string_target.assign(ns, none);
    std::vector<std::pair<std::string_view, std::uint32_t>> paths;
    for (std::uint32_t t = 0; t < nt; ++t) {
        const fb::Target* ft = d.targets()->Get(t);
        if (ft->kind() == fb::TargetKind::Spath && ft->descriptor() != nullptr) paths.emplace_back(ft->descriptor()->string_view(), t);
    }
    std::sort(paths.begin(), paths.end());
    for (std::uint32_t str = 0; str < ns; ++str) {
        std::string_view v = program.string(str);
        if (v.starts_with("SPATH:")) v.remove_prefix(6);
        const auto it = std::lower_bound(paths.begin(), paths.end(), std::pair{v, std::uint32_t{0}});
        if (it != paths.end() && it->first == v) s->string_target[str] = it->second;
    }
    std::uint32_t actions = 0;
    for (std::uint32_t i = 0; i < program.sensor_count(); ++i) {
        const auto* acts = d.sensors()->Get(i)->actions();
        actions += acts == nullptr ? 0 : acts->size();
    }
    sensors_create(*s);
    s->pending.resize(std::max<std::size_t>(64, std::size_t{actions} * 4));
    s->queue.resize(std::max<std::size_t>(64, std::size_t{actions} * 4));
    s->previous = s->targets;
    s->initial = s->targets;
    s->written.resize(nt);
    s->written_in.resize(nt);
    s->previous_pose.resize(nt);
    s->previous_colors = s->colors;
    s->previous_trails = s->trails;
    s->previous_out = s->out;
    Player p(std::move(s));
    p.seek(0);
    return p;
}

void Player::advance(double seconds) {
    if (!std::isfinite(seconds) || seconds < 0) return;
    advance_ticks(seconds * s_->program->ticks_per_second());
}

void Player::advance_ticks(double ticks) {
    if (!std::isfinite(ticks) || ticks < 0) return;
    begin(*s_);
    step(*s_, ticks);
    finish(*s_);
}

void Player::seek(double tick) {
    if (!std::isfinite(tick) || tick < 0) return;
    State& s = *s_;
    begin(s);
    for (std::uint32_t t = 0; t < s.targets.size(); ++t) write_target(s, t);
    std::copy(s.out.begin(), s.out.end(), s.previous_out.begin());
    s.rewound = true;
    s.now = 0;
    std::copy(s.initial.begin(), s.initial.end(), s.targets.begin());
    s.camera = s.initial_camera;
    for (ColorState& c : s.colors) c.set = false, c.rgb = {};
    for (TrailState& t : s.trails) t.first = t.last = 0;
    for (AnimationState& o : s.out) o = AnimationState{};
    for (std::uint32_t c : s.capturing) s.channels[c].captured = false;
    for (Anim& a : s.anims) forget_hint(a);
    s.pending_count = 0;
    s.depth = 0;
    s.level_dirty.clear();
    schedule_initial(s);
    sensors_initial(s);
    step(s, tick);
    finish(s);
}

double Player::tick() const { return s_->now; }

void Player::post(InputEvent event, std::uint32_t target) {
    if (target >= s_->targets.size()) return;
    begin(*s_);
    const fb::Event e = event == InputEvent::click         ? fb::Event::OnLClick
                        : event == InputEvent::mouse_enter ? fb::Event::OnMouseEnter
                                                           : fb::Event::OnMouseLeave;
    fire_event(*s_, e, fb::RefKind::Target, static_cast<std::int32_t>(target), nullptr);
    run_due_actions(*s_);
    step(*s_, 0);
    finish(*s_);
}

void Player::activate(std::uint32_t a, std::uint32_t delay) {
    begin(*s_);
    control_activate(*s_, a, delay);
    step(*s_, 0);
    finish(*s_);
}
void Player::deactivate(std::uint32_t a) {
    begin(*s_);
    control_deactivate(*s_, a);
    step(*s_, 0);
    finish(*s_);
}
void Player::reset(std::uint32_t a) {
    begin(*s_);
    control_reset(*s_, a);
    step(*s_, 0);
    finish(*s_);
}
void Player::restart(std::uint32_t a) {
    begin(*s_);
    control_restart(*s_, a, 0);
    step(*s_, 0);
    finish(*s_);
}

// Out of range: a default state (documented), never an out-of-bounds read.
namespace {
const TargetState kNoTarget{};
const AnimationState kNoAnimation{};
}  // namespace

const TargetState& Player::target(std::uint32_t t) const { return t < s_->targets.size() ? s_->targets[t] : kNoTarget; }
std::uint32_t Player::target_count() const { return static_cast<std::uint32_t>(s_->targets.size()); }
const AnimationState& Player::animation(std::uint32_t a) const { return a < s_->out.size() ? s_->out[a] : kNoAnimation; }
std::span<const ColorState> Player::colors(const TargetState& t) const {
    return std::span<const ColorState>(s_->colors).subspan(t.first_color, t.color_count);
}
std::span<const TrailState> Player::trails(const TargetState& t) const {
    return std::span<const TrailState>(s_->trails).subspan(t.first_trail, t.trail_count);
}
Vec3 Player::trail_point(const TrailState& trail, std::uint32_t i) const {
    const Channel& c = s_->channels[trail.channel];
    const Vec3 p = sample_position(*s_, c, static_cast<double>(trail.first) + i);
    const fb::Vec3* pv = c.target == none ? nullptr : s_->doc->targets()->Get(c.target)->pivot();
    if (pv == nullptr) return p;
    return {p.x - pv->x(), p.y - pv->y(), p.z - pv->z()};
}
std::span<const SubTargetState> Player::sub_targets(const TargetState& t) const {
    return std::span<const SubTargetState>(s_->sub_targets).subspan(t.first_sub_target, t.sub_target_count);
}
const CameraState& Player::camera() const { return s_->camera; }
void Player::set_camera(const CameraState& camera) {
    begin(*s_);
    s_->initial_camera = camera;
    s_->initial_camera.changed = false;
    s_->camera = s_->initial_camera;
    step(*s_, 0);
    finish(*s_);
}
bool Player::sensor_armed(std::uint32_t sensor) const { return sensor < s_->sensors.size() && s_->sensors[sensor].armed; }
std::span<const HostAction> Player::actions() const { return std::span<const HostAction>(s_->queue).first(s_->queue_count); }
void Player::clear_actions() { s_->queue_count = 0; }
std::uint32_t Player::dropped_actions() const { return s_->dropped; }
void Player::set_action_callback(ActionCallback callback, void* user) {
    s_->callback = callback;
    s_->user = user;
}

}  // namespace hsfanim::rt
