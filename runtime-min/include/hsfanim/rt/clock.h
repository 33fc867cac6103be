// Time: from an animation's relative tick to a timeline position, and from a
// timeline position to a key segment (hoops-mvo-reference.md §6.1, §6.3;
// DECISIONS.md §4, §5.1-5.3). Pure functions, no allocation.
#pragma once

#include <cstdint>
#include <span>

#include "hsfanim/rt/ticks.h"

namespace hsfanim::rt {

/// A timeline position: the interval k (ticks t_k .. t_{k+1}) and the
/// fraction f in [0, 1] within it. At an exact tick t_j (j >= 1) it is
/// (j - 1, 1), as §6.1 says: the previous segment, finished. Past the last
/// tick the last interval is extended (k >= n - 1 is possible there, DECISIONS
/// §4), so x() = k + f is the continuous position, 0 .. beyond n - 1.
struct TimelinePos {
    bool before = false;  // r < t_0: nothing is applied (§6.1)
    std::uint32_t k = 0;
    double f = 0;
    [[nodiscard]] double x() const { return k + f; }
};

/// Where relative tick `r` lies on `ticks` (non-empty, strictly increasing).
/// `hint` is the interval of the previous call (forward playback then costs
/// O(1)); any value is allowed, a wrong hint costs one binary search.
[[nodiscard]] TimelinePos locate(const Ticks& ticks, double r, std::uint32_t hint = 0);

/// The tick of a continuous timeline position x (the inverse of locate):
/// within [0, n - 1] the linear interpolation of the neighbouring ticks,
/// beyond it the last interval extended (one tick for a single-tick timeline).
[[nodiscard]] double time_of(const Ticks& ticks, double x);

/// A key segment: keys k and k + 1, parameter s in [0, 1]. `last` means
/// the position is at or past the last key (its value applies).
struct KeySegment {
    std::uint32_t k = 0;
    double s = 0;
    bool last = false;
};

/// The key segment of timeline position x for `key_count` keys placed at
/// positions j / keys_per_tick (DECISIONS §4). At a key's exact position
/// j > 0 this is (j - 1, 1), like locate.
[[nodiscard]] KeySegment key_segment(double x, std::uint32_t key_count, std::uint32_t keys_per_tick);

/// Where an animation is within its playback.
struct Phase {
    bool started = false;   // r >= 0
    bool finished = false;  // every cycle has been played (never with Loop 1)
    double position = 0;    // the tick within the timeline (below t_0 only on the way in)
};

/// AccelTime and DecelTime (DECISIONS §5.3): tick x of a timeline `ticks`
/// that ends at `end` (>= its last tick) remapped within the first interval
/// [t_0, t_1] by the trapezoidal profile (maths.h trapezoid) accelerating
/// for min(accel, t_1 - t_0) ticks, and within the last interval
/// [t_n-2, end] decelerating for min(decel, end - t_n-2) ticks; each interval
/// keeps its duration, the others are untouched. With two ticks (or one)
/// the one interval [t_0, end] takes both.
[[nodiscard]] double ease_ends(double x, const Ticks& ticks, double end, double accel, double decel);

/// The phase of relative tick r (ticks since the animation's start, its
/// Delay excluded) of an animation on timeline `ticks` whose last key is at
/// tick `end` (>= the last tick):
///   - before t_0 (on the way in) nothing applies: position r;
///   - a cycle is the timeline from t_0 to `end`, L = end - t_0 ticks, or 2L
///     with `rloop` (forward, then backward: ping-pong, DECISIONS §5.2); the
///     next cycle starts at t_0 again (no dead stretch: HOOPS's period from
///     tick 0 is a quirk, reference §6.3, DECISIONS §6);
///   - loop 0 plays one cycle, 1 repeats forever, N >= 2 plays N cycles; at
///     r >= t_0 + N cycles the animation is finished, resting at `end` (t_0
///     after a ping-pong);
///   - within a cycle, AccelTime/DecelTime remap the tick by ease_ends.
/// L = 0 never loops: it is finished at r >= t_0.
[[nodiscard]] Phase phase(double r, const Ticks& ticks, double end, std::uint32_t loop, bool rloop,
                          double accel, double decel);

}  // namespace hsfanim::rt
