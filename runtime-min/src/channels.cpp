// Evaluating one interpolator (a channel) at a timeline position, and
// applying its value to its target (reference §6.5-§6.16).
//
// Semantics decisions taken here:
//   - The velocity curve: a timeline entry's Ease remaps the fraction of its
//     interval by E (§6.5), Discrete holds the interval's start until its end;
//     other curves on timeline entries are linear time.
//   - Space curves per key k (segment k -> k + 1): Default and Linear lerp;
//     Discrete jumps exactly at t_{k+1}; Hermite `b` is the §6.6 spline
//     (neighbour replaced by the key itself at the ends or where the
//     neighbouring key is linear or default, timing correction); Tcb `t` is
//     the same with Kochanek-Bartels tangents (0 0 0 equals `b`); Follow is
//     Hermite without timing correction, FollowLinear linear (§6.10). `ea`
//     eases s first. Keys are placed at their timeline position's tick, which
//     gives the durations of the timing correction.
//   - `*` on key j takes key j-1's (effective) value; on key 0 the target's
//     state captured at the animation's first evaluation since it started.
//   - Quaternions: SLERP by default and on `l`; squad on `b` and `t`; [es N]
//     before both; Discrete steps. Signs are fixed locally (each neighbour is
//     put in the hemisphere of the key it meets), which gives the rotations of
//     §6.9's sequential fix without state.
//   - Follow path: the local Direction axis is turned onto the path's
//     direction (estimated 0.01 ahead, wrapping) by the shortest arc; no roll
//     correction (HOOPS's is unspecified, §13). Equal keys: position only.
//   - AxisRot: absolute angle in degrees about the axis through the pivot;
//     replaces the rotation. Scale and Pos replace their component.
//   - Step kinds use key k on [t_k, t_{k+1}] (§6.12), and the last key once
//     the animation has finished (at and after its end, as §6.12's "clamp"). Morphs: ids k and k+1
//     with weight s (eased by `ea`); a `d` key holds k until t_{k+1}.
//   - Trails: forward shows ticks [current, end], backward [0, current], full
//     [0, end] (schema/README.md), end = the tick of the last key.
#include <algorithm>
#include <cmath>

#include "hsfanim/rt/clock.h"
#include "state.h"

namespace hsfanim::rt {
namespace {

using fb::Curve;
using fb::InterpolatorKind;
using fb::KeyFlags;

bool has(fb::Modifier m, KeyFlags f) { return (m.flags() & f) != KeyFlags::NONE; }

bool linear_like(Curve c) { return c == Curve::Default || c == Curve::Linear || c == Curve::FollowLinear; }

// The timeline entry whose interval holds key k's segment, or none past the last interval.
std::uint32_t entry_of(const Player::State& s, const Channel& c, std::uint32_t k) {
    const Anim& a = s.anims[c.animation];
    const std::uint32_t e = k / c.ip->keys_per_tick();
    return a.tl_mods != nullptr && std::size_t{e} + 1 < a.ticks.size() ? e : none;
}

// Key k's modifier as it plays: the curve is the key's own (the key's, else
// its interpolator's Modifiers: resolved by the compiler), else the curve of
// the timeline entry its segment lies in (DECISIONS §3.3: keyframe, then
// interpolator default, then timeline); the flags are the key's.
fb::Modifier modifier(const Player::State& s, const Channel& c, std::uint32_t k) {
    const fb::Modifier own = c.mods == nullptr ? fb::Modifier() : c.mods[k];
    if (own.curve() != Curve::Default) return own;
    const std::uint32_t e = entry_of(s, c, k);
    if (e == none) return own;
    return fb::Modifier(s.anims[c.animation].tl_mods[e].curve(), own.flags());
}

// The effective value of key j (its stride components), following '*' back
// to key 0. Every key value the player uses is read here, through the one
// decoder (KeyReader, hsfanim/rt/keys.h), exact or quantized alike.
struct Key {
    double v[4] = {0, 0, 0, 0};  // stride 1, 3 or 4 (Matrix keys are read whole, in evaluate_channel)
};

Key key_value(const Channel& c, std::uint32_t j) {
    Key out;
    if (c.mods != nullptr) {
        while (j > 0 && has(c.mods[j], KeyFlags::Hold)) --j;
        if (j == 0 && has(c.mods[0], KeyFlags::Hold) && c.captured) {
            for (std::uint32_t i = 0; i < 4; ++i) out.v[i] = c.start[i];
            return out;
        }
    }
    float f[max_key_floats];
    c.keys.read(j, f);
    for (std::uint32_t i = 0; i < c.keys.stride() && i < 4; ++i) out.v[i] = f[i];
    return out;
}

double key_time(const Player::State& s, const Channel& c, std::uint32_t j) {
    return time_of(s.anims[c.animation].ticks, static_cast<double>(j) / c.ip->keys_per_tick());
}

TcbParams tcb(const fb::Tcb* t) { return t == nullptr ? TcbParams{} : TcbParams{t->tension(), t->continuity(), t->bias()}; }

// Key k's TCB parameters: its own when its own curve is `t`, else its timeline entry's.
TcbParams tcb(const Player::State& s, const Channel& c, std::uint32_t k) {
    const fb::Interpolator* ip = c.ip;
    if (c.mods != nullptr && c.mods[k].curve() != Curve::Default) {
        return ip->tcb() == nullptr ? TcbParams{} : tcb(ip->tcb()->Get(k));
    }
    const Anim& a = s.anims[c.animation];
    const std::uint32_t e = entry_of(s, c, k);
    return e == none || a.tl_tcb == nullptr ? TcbParams{} : tcb(&a.tl_tcb[e]);
}

// A numeric channel (stride 1 or 3) at key segment (k, s): `out` gets `n` components.
void numeric(const Player::State& st, const Channel& c, KeySegment ks, double* out, std::uint32_t n) {
    const fb::Interpolator* ip = c.ip;
    const std::uint32_t m = ip->key_count();
    if (ks.last || m == 1) {
        const Key key = key_value(c, ks.last ? std::min(ks.k, m - 1) : 0);
        for (std::uint32_t i = 0; i < n; ++i) out[i] = key.v[i];
        return;
    }
    const std::uint32_t k = ks.k;
    const fb::Modifier mod = modifier(st, c, k);
    double s = ks.s;
    if (has(mod, KeyFlags::Ease)) s = ease(s);
    const Curve curve = mod.curve();
    if (curve == Curve::Discrete) {
        const Key key = key_value(c, s < 1 ? k : k + 1);
        for (std::uint32_t i = 0; i < n; ++i) out[i] = key.v[i];
        return;
    }
    const Key from = key_value(c, k), to = key_value(c, k + 1);
    if (linear_like(curve)) {
        for (std::uint32_t i = 0; i < n; ++i) out[i] = from.v[i] + s * (to.v[i] - from.v[i]);
        return;
    }
    // Hermite, Tcb, Follow.
    const bool prev_ok = k > 0 && !linear_like(modifier(st, c, k - 1).curve());
    const bool next_ok = k + 2 < m && !linear_like(modifier(st, c, k + 1).curve());
    const double t1 = key_time(st, c, k), t2 = key_time(st, c, k + 1);
    const double d0 = k > 0 ? t1 - key_time(st, c, k - 1) : 0;
    const double d2 = k + 2 < m ? key_time(st, c, k + 2) - t2 : 0;
    const bool tcb_curve = curve == Curve::Tcb;
    const TcbParams a = tcb_curve ? tcb(st, c, k) : TcbParams{};
    const TcbParams b = tcb_curve ? tcb(st, c, k + 1) : TcbParams{};
    const Key before = prev_ok ? key_value(c, k - 1) : from;
    const Key after = next_ok ? key_value(c, k + 2) : to;
    for (std::uint32_t i = 0; i < n; ++i) {
        const double p1 = from.v[i], p2 = to.v[i];
        const double p0 = before.v[i];
        const double p3 = after.v[i];
        const Tangents t = kb_tangents(p0, p1, p2, p3, a, b, d0, t2 - t1, d2, curve != Curve::Follow);
        out[i] = hermite(p1, p2, t.out, t.in, s);
    }
}

Quat key_quat(const Channel& c, std::uint32_t j) {
    const Key q = key_value(c, j);
    return {static_cast<float>(q.v[0]), static_cast<float>(q.v[1]), static_cast<float>(q.v[2]),
            static_cast<float>(q.v[3])};
}

Quat quaternion(const Player::State& st, const Channel& c, KeySegment ks) {
    const fb::Interpolator* ip = c.ip;
    const std::uint32_t m = ip->key_count();
    if (ks.last || m == 1) return key_quat(c, ks.last ? std::min(ks.k, m - 1) : 0);
    const std::uint32_t k = ks.k;
    const fb::Modifier mod = modifier(st, c, k);
    double s = ks.s;
    if (has(mod, KeyFlags::Ease)) s = ease(s);
    Quat qa = key_quat(c, k), qb = key_quat(c, k + 1);
    if (has(mod, KeyFlags::Spins) && ip->spins() != nullptr) return slerp_spins(qa, qb, s, ip->spins()->Get(k));
    if (mod.curve() == Curve::Discrete) return s < 1 ? qa : qb;
    if (mod.curve() == Curve::Hermite || mod.curve() == Curve::Tcb) {
        if (dot(qa, qb) < 0) qb = negated(qb);
        Quat q0 = k > 0 ? key_quat(c, k - 1) : qa;
        Quat q3 = k + 2 < m ? key_quat(c, k + 2) : qb;
        if (dot(q0, qa) < 0) q0 = negated(q0);
        if (dot(qb, q3) < 0) q3 = negated(q3);
        return squad(q0, qa, qb, q3, s);
    }
    return slerp(qa, qb, s);
}

// The velocity curve of a `b` or `t` timeline entry k: the timeline
// position as a function of time is the §6.6 Hermite segment through the
// positions p_j = j at the ticks t_j (neighbours replaced where the
// neighbouring entry is linear, timing correction by the tick durations),
// fraction f of interval k to the fraction of position. Its tangents are at
// most 2 for `b` (Catmull-Rom with timing correction), so the position never
// runs backwards there; extreme TCB parameters may overshoot, as in space.
double velocity_spline(const Anim& a, std::uint32_t k, double f, Curve curve) {
    const std::size_t n = a.ticks.size();
    const auto linear_entry = [&](std::size_t e) { return linear_like(a.tl_mods[e].curve()); };
    const double p1 = k, p2 = k + 1.0;
    const double p0 = k > 0 && !linear_entry(k - 1) ? p1 - 1 : p1;
    const double p3 = k + 2 < n && !linear_entry(k + 1) ? p2 + 1 : p2;
    const double d0 = k > 0 ? static_cast<double>(a.ticks[k]) - a.ticks[k - 1] : 0;
    const double d1 = static_cast<double>(a.ticks[k + 1]) - a.ticks[k];
    const double d2 = k + 2 < n ? static_cast<double>(a.ticks[k + 2]) - a.ticks[k + 1] : 0;
    const bool tcb_curve = curve == Curve::Tcb && a.tl_tcb != nullptr;
    const TcbParams ta = tcb_curve ? tcb(&a.tl_tcb[k]) : TcbParams{};
    const TcbParams tb = tcb_curve ? tcb(&a.tl_tcb[k + 1]) : TcbParams{};
    const Tangents t = kb_tangents(p0, p1, p2, p3, ta, tb, d0, d1, d2, true);
    return hermite(p1, p2, t.out, t.in, f) - p1;
}

// The key segment of a channel at `position` (ticks within the timeline);
// false before the timeline starts. The timeline entry's modifier shapes the
// velocity curve (DECISIONS §3.3): `ea` always; its curve (`d`, `b`, `t`)
// only where the key segment has a curve of its own, since elsewhere that
// curve is the keys' space curve (modifier above) and acts there instead.
KeySegment segment_at(const Player::State& s, const Channel& c, TimelinePos tp) {
    const Anim& a = s.anims[c.animation];
    if (a.tl_mods != nullptr && tp.k + 1 < a.ticks.size()) {
        const fb::Modifier m = a.tl_mods[tp.k];
        if (has(m, KeyFlags::Ease)) tp.f = ease(tp.f);
        if (m.curve() == Curve::Discrete || m.curve() == Curve::Hermite || m.curve() == Curve::Tcb) {
            const KeySegment linear = key_segment(tp.x(), c.ip->key_count(), c.ip->keys_per_tick());
            const std::uint32_t k = std::min(linear.k, c.ip->key_count() - 1);
            const bool own_curve = c.mods != nullptr && c.mods[k].curve() != Curve::Default;
            if (own_curve && m.curve() == Curve::Discrete) tp.f = tp.f < 1 ? 0 : 1;
            if (own_curve && m.curve() != Curve::Discrete) tp.f = velocity_spline(a, tp.k, tp.f, m.curve());
        }
    }
    return key_segment(tp.x(), c.key_count, c.keys_per_tick);
}

// The key segment of a channel on a common path at timeline position x:
// key_segment, computed without rounding when x lies in the segment read
// last (forward playback, most frames).
KeySegment hot_segment(const HotChannel& h, double x) {
    if (h.segment != none) {
        // key_segment snaps y to the nearest integer within 1e-9, then takes
        // ceil(y) - 1. In segment k, more than 1e-9 past its start, that is
        // (k, y - k) strictly inside and (k, 1) within 1e-9 of its end (a
        // frame on a key's tick). Both distances are computed exactly
        // (Sterbenz), as key_segment computes the one to the nearer integer.
        const double y = x * h.keys_per_tick;
        const double k = h.segment;
        const double d = y - k;
        if (d > 1e-9) {
            if ((k + 1) - y > 1e-9) return {h.segment, d, false};
            if (std::fabs(y - (k + 1)) < 1e-9) return {h.segment, 1, false};
        }
    }
    return key_segment(x, h.key_count, h.keys_per_tick);
}

// Key j as stored: what key_value gives on the common paths, which have no
// modifiers (so no holds to follow), without reading the Channel's other
// fields (another cache line per channel).
Quat stored_quat(const Channel& c, std::uint32_t j) {
    float f[max_key_floats];
    c.keys.read(j, f);
    return {f[0], f[1], f[2], f[3]};
}

// numeric() on the linear paths (no modifiers: linear, no ease), reading
// keys k and k + 1 once per segment.
void linear(HotChannel& h, const Channel& c, KeySegment ks, double* out) {
    const std::uint32_t m = h.key_count;
    if (ks.last || m == 1) {
        float f[max_key_floats];
        c.keys.read(ks.last ? std::min(ks.k, m - 1) : 0, f);
        for (std::uint32_t i = 0; i < 3; ++i) out[i] = f[i];
        return;
    }
    if (h.segment != ks.k) {
        // Forward playback moves to the next segment: its first key is the last one's end.
        float f[max_key_floats];
        if (h.segment != none && h.segment + 1 == ks.k) {
            std::copy(h.to, h.to + 3, h.from);
        } else {
            c.keys.read(ks.k, f);
            std::copy(f, f + 3, h.from);
        }
        c.keys.read(ks.k + 1, f);
        std::copy(f, f + 3, h.to);
        h.segment = ks.k;
    }
    for (std::uint32_t i = 0; i < 3; ++i) out[i] = h.from[i] + ks.s * (double{h.to[i]} - h.from[i]);
}

// quaternion() on the slerp path (no modifiers: slerp, no ease, no spins),
// preparing each segment's slerp once.
Quat turn(HotChannel& h, Turn& t, const Channel& c, KeySegment ks) {
    const std::uint32_t m = h.key_count;
    if (ks.last || m == 1) return stored_quat(c, ks.last ? std::min(ks.k, m - 1) : 0);
    if (h.segment != ks.k) {
        const Quat from = h.segment != none && h.segment + 1 == ks.k ? t.next : stored_quat(c, ks.k);
        t.next = stored_quat(c, ks.k + 1);
        t.slerp = prepare_slerp(from, t.next);
        h.segment = ks.k;
    }
    return slerp(t.slerp, ks.s);
}

Vec3 v3(const double* d) { return {static_cast<float>(d[0]), static_cast<float>(d[1]), static_cast<float>(d[2])}; }

std::uint32_t string_key(const Channel& c, std::uint32_t key, std::uint32_t field, std::uint32_t stride) {
    return c.ip->strings()->Get(key * stride + field);
}

float clamp_key(float v) { return std::clamp(v, -max_key_value, max_key_value); }

void capture(Player::State& s, Channel& c) {
    if (c.captured || c.mods == nullptr || !has(c.mods[0], KeyFlags::Hold)) return;
    c.captured = true;
    const TargetState* t = c.target == none ? nullptr : &s.targets[c.target];
    switch (c.ip->kind()) {
        // A captured state stands in for key 0, so it is held to the limit
        // keys are held to (max_key_value): otherwise a curve that overshoots
        // would feed its overshoot back in at every restart (program.cpp's
        // bound covers one segment from keys within the limit).
        case InterpolatorKind::Pos:
        case InterpolatorKind::Trail:
            if (t != nullptr) {
                c.start[0] = clamp_key(t->translation.x), c.start[1] = clamp_key(t->translation.y);
                c.start[2] = clamp_key(t->translation.z);
            }
            break;
        case InterpolatorKind::Scale:
            if (t != nullptr) {
                c.start[0] = clamp_key(t->scale.x), c.start[1] = clamp_key(t->scale.y), c.start[2] = clamp_key(t->scale.z);
            }
            break;
        case InterpolatorKind::QuatRot:
            if (t != nullptr) {
                c.start[0] = t->rotation.x, c.start[1] = t->rotation.y, c.start[2] = t->rotation.z;
                c.start[3] = t->rotation.w;
            }
            break;
        case InterpolatorKind::Color:
            if (c.slot != none && s.colors[c.slot].set) {
                const Vec3 v = s.colors[c.slot].rgb;
                c.start[0] = v.x, c.start[1] = v.y, c.start[2] = v.z;
            }
            break;
        default: break;  // AxisRot: 0 degrees
    }
}

// evaluate_channel for channel `index` on a common path, at timeline
// position x: what the switch there does for its kind, without its lookups.
void evaluate_hot(Player::State& s, std::uint32_t index, double x, bool at_end) {
    HotChannel& h = s.hot[index];
    const Channel& c = s.channels[index];
    const KeySegment ks = at_end ? KeySegment{h.key_count - 1, 1, true} : hot_segment(h, x);
    TargetState& t = write_pose(s, h.target);
    if (h.path == Path::slerp) {
        t.rotation = turn(h, s.turns[h.turn], c, ks);
    } else {
        double v[3];
        linear(h, c, ks, v);
        (h.path == Path::linear_pos ? t.translation : t.scale) = v3(v);
    }
    if (h.camera) camera_apply(s, c, t);
}

}  // namespace

Path channel_path(const Anim& a, const Channel& c) {
    if (c.mods != nullptr || a.tl_mods != nullptr || c.target == none) return Path::general;
    switch (c.ip->kind()) {
        case InterpolatorKind::Pos: return c.ip->follow_path() ? Path::general : Path::linear_pos;
        case InterpolatorKind::Scale: return Path::linear_scale;
        case InterpolatorKind::QuatRot: return Path::slerp;
        default: return Path::general;
    }
}

Vec3 sample_position(const Player::State& s, const Channel& c, double tick) {
    double p[3] = {0, 0, 0};
    const TimelinePos tp = locate(s.anims[c.animation].ticks, tick);
    if (!tp.before) numeric(s, c, segment_at(s, c, tp), p, 3);
    return v3(p);
}


void prefetch_keys(Player::State& s, const Anim& a) {
    const double x = a.tp.x();
    const std::uint32_t first = a.first_channel, end = a.first_channel + a.channel_count;
    const HotChannel* hot = s.hot.data();
    const Channel* channels = s.channels.data();
    for (std::uint32_t c = first; c < end; ++c) {
        const HotChannel& h = hot[c];
        if (h.path == Path::general) continue;
        const KeySegment ks = hot_segment(h, x);
        if (ks.last || ks.k == h.segment || h.keys.base == nullptr) continue;
        __builtin_prefetch(&channels[c].keys);
        __builtin_prefetch(h.keys.base + std::uint64_t{ks.k} * h.keys.bits / 8);
        __builtin_prefetch(h.keys.base + std::uint64_t{ks.k + 1} * h.keys.bits / 8);
    }
}

void evaluate_channels(Player::State& s, const Anim& a, bool end) {
    const double x = a.tp.x();
    const std::uint32_t first = a.first_channel, last = a.first_channel + a.channel_count;
    for (std::uint32_t c = first; c < last; ++c) {
        if (s.hot[c].path != Path::general) {
            evaluate_hot(s, c, x, end);
        } else {
            evaluate_channel(s, s.channels[c], a.tp, a.ph.position, end);
        }
    }
}

void evaluate_channel(Player::State& s, Channel& c, const TimelinePos& tp, double position, bool at_end) {
    KeySegment ks = segment_at(s, c, tp);
    if (at_end) ks = KeySegment{c.key_count - 1, 1, true};
    TargetState* t = c.target == none ? nullptr : &write_target(s, c.target);
    capture(s, c);
    AnimationState& out = s.out[c.animation];
    const std::uint32_t m = c.ip->key_count();
    const std::uint32_t step_key = ks.last ? m - 1 : ks.k;
    double v[3] = {0, 0, 0};
    switch (c.ip->kind()) {
        case InterpolatorKind::Pos: {
            if (t == nullptr) break;
            numeric(s, c, ks, v, 3);
            t->translation = v3(v);
            const Curve curve = modifier(s, c, std::min(ks.k, m - 1)).curve();
            if ((c.ip->follow_path() || curve == Curve::Follow || curve == Curve::FollowLinear) && m > 1) {
                // Direction from 0.01 further along the parameter, wrapping to the next segment (and to 0).
                KeySegment ahead = ks.last ? KeySegment{m - 2, 1, false} : ks;
                ahead.s += 0.01;
                if (ahead.s > 1) {
                    ahead.s -= 1;
                    ahead.k = ahead.k + 1 < m - 1 ? ahead.k + 1 : 0;
                }
                double w[3];
                numeric(s, c, ahead, w, 3);
                double here[3];
                KeySegment base = ks.last ? KeySegment{m - 2, 1, false} : ks;
                numeric(s, c, base, here, 3);
                const double dx = w[0] - here[0], dy = w[1] - here[1], dz = w[2] - here[2];
                const double l = std::sqrt(dx * dx + dy * dy + dz * dz);
                if (l > 1e-9) {
                    const fb::Vec3* d = c.ip->direction();
                    const Vec3 from = d == nullptr ? Vec3{0, 1, 0} : Vec3{d->x(), d->y(), d->z()};
                    t->rotation = rotation_between(
                        from, {static_cast<float>(dx / l), static_cast<float>(dy / l), static_cast<float>(dz / l)});
                }
            }
            break;
        }
        case InterpolatorKind::Scale:
            if (t == nullptr) break;
            numeric(s, c, ks, v, 3);
            t->scale = v3(v);
            break;
        case InterpolatorKind::AxisRot: {
            if (t == nullptr) break;
            numeric(s, c, ks, v, 1);
            const fb::Vec3* ax = c.ip->axis();
            const Vec3 axis = ax == nullptr ? Vec3{0, 0, 1} : Vec3{ax->x(), ax->y(), ax->z()};
            t->rotation = axis_angle(axis, v[0]);
            break;
        }
        case InterpolatorKind::QuatRot:
            if (t == nullptr) break;
            t->rotation = quaternion(s, c, ks);
            break;
        case InterpolatorKind::Color:
            if (c.slot == none) break;
            numeric(s, c, ks, v, 3);
            s.colors[c.slot].rgb = v3(v);
            s.colors[c.slot].set = true;
            break;
        case InterpolatorKind::Matrix:
            if (t == nullptr) break;
            c.keys.read(step_key, t->matrix.m);
            t->matrix_key = true;
            break;
        case InterpolatorKind::SegSwitch: {
            const std::uint32_t shown = string_key(c, step_key, 0, 1);
            out.seg_switch = shown;
            for (std::uint32_t j = 0; j < m; ++j) {
                const std::uint32_t str = string_key(c, j, 0, 1);
                const std::uint32_t tt = s.string_target[str];
                if (tt != none) write_target(s, tt).visible = str == shown;
            }
            break;
        }
        case InterpolatorKind::AttSwitch:
            if (t != nullptr) t->attribute = string_key(c, step_key, 0, 1);
            break;
        case InterpolatorKind::SegMove:
            if (t != nullptr) t->segment = string_key(c, step_key, 0, 1);
            break;
        case InterpolatorKind::InstanceCreate:
            for (std::uint32_t f = 0; f < 3; ++f) out.instance[f] = string_key(c, step_key, f, 3);
            break;
        case InterpolatorKind::VertexMorph:
        case InterpolatorKind::ColorMorph: {
            if (t == nullptr) break;
            MorphState& ms = c.ip->kind() == InterpolatorKind::VertexMorph ? t->vertex_morph : t->color_morph;
            if (ks.last || m == 1) {
                ms.from = ms.to = string_key(c, step_key, 0, 1);
                ms.weight = 0;
                break;
            }
            const fb::Modifier mod = modifier(s, c, ks.k);
            double w = ks.s;
            if (has(mod, KeyFlags::Ease)) w = ease(w);
            if (mod.curve() == Curve::Discrete) {
                ms.from = ms.to = string_key(c, w < 1 ? ks.k : ks.k + 1, 0, 1);
                ms.weight = 0;
            } else {
                ms.from = string_key(c, ks.k, 0, 1);
                ms.to = string_key(c, ks.k + 1, 0, 1);
                ms.weight = static_cast<float>(w);
            }
            break;
        }
        case InterpolatorKind::Trail: {
            if (c.slot == none) break;
            TrailState& tr = s.trails[c.slot];
            const double end_tick = time_of(s.anims[c.animation].ticks, static_cast<double>(m - 1) / c.ip->keys_per_tick());
            const auto end = static_cast<std::uint32_t>(std::floor(end_tick)) + 1;
            const auto now = std::min(end, static_cast<std::uint32_t>(std::floor(std::max(0.0, position))) + 1);
            switch (c.ip->trail_type()) {
                case fb::TrailType::Forward: tr.first = now - 1, tr.last = end; break;
                case fb::TrailType::Backward: tr.first = 0, tr.last = now; break;
                case fb::TrailType::Full: tr.first = 0, tr.last = end; break;
            }
            break;
        }
    }
    if (t != nullptr && c.camera != fb::CameraRole::None) camera_apply(s, c, *t);
}

}  // namespace hsfanim::rt
