// Time to positions. Decisions (beyond the header's contract):
//   - A cycle runs from the first tick to the end: its period is L - t_0,
//     not L (HOOPS measures it from tick 0 and so plays a dead stretch
//     [0, t_0) in every cycle, a quirk, reference §6.3 [Q], DECISIONS §6).
//     Before t_0 on the way in, nothing is applied (§6.1), as for a delay.
//   - AccelTime and DecelTime shape the first and the last interval of the
//     timeline (DECISIONS §5.3: "ease the first and last intervals"; the
//     specification: "from the first to the second (or second last to last)
//     value"), each keeping its duration, so the other intervals and the
//     cycle are untouched. An interval that is both (two ticks) takes both.
//   - An animation is finished on the tick it reaches the end of its last
//     cycle (r >= total), so ONANIMFINISHED of a timeline ending at 8 fires at
//     tick 8 (HOOPS: the first frame after it).
//   - Positions within 1e-9 of a key's exact position count as exact, so that
//     rounding of j / keys_per_tick does not move a switch by a segment.
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "hsfanim/rt/clock.h"
#include "hsfanim/rt/maths.h"

namespace hsfanim::rt {

TimelinePos locate(const Ticks& ticks, double r, std::uint32_t hint) {
    TimelinePos out;
    const std::size_t n = ticks.size();
    if (n == 0 || r < ticks.front()) {
        out.before = true;
        return out;
    }
    if (n == 1) {
        // The single tick: position 0 at it, extended by one tick per position after it.
        out.k = 0;
        out.f = 0;
        if (r > ticks[0]) {
            const double e = r - ticks[0];
            out.k = static_cast<std::uint32_t>(std::min(std::ceil(e) - 1, 2147483647.0));
            out.f = e - out.k;
        }
        return out;
    }
    const double last = ticks[n - 1];
    if (r > last) {
        const double span = last - ticks[n - 2];
        const double e = (r - last) / span;  // intervals past the last tick
        const double whole = std::min(std::ceil(e) - 1, 2147483647.0);
        out.k = static_cast<std::uint32_t>(n - 1 + static_cast<std::size_t>(whole));
        out.f = e - whole;
        return out;
    }
    // Smallest i >= 1 with t_i >= r: try the hint (and the next interval) first.
    std::size_t i = 0;
    if (hint + 1 < n && ticks[hint] <= r && r <= ticks[hint + 1] && (hint == 0 || ticks[hint] < r)) {
        i = hint + 1;
    } else if (hint + 2 < n && ticks[hint + 1] < r && r <= ticks[hint + 2]) {
        i = hint + 2;
    } else {
        i = ticks.lower_bound(1, r);
    }
    if (r == ticks.front()) i = 1;
    out.k = static_cast<std::uint32_t>(i - 1);
    out.f = (r - ticks[i - 1]) / (static_cast<double>(ticks[i]) - ticks[i - 1]);
    return out;
}

double time_of(const Ticks& ticks, double x) {
    const std::size_t n = ticks.size();
    if (n == 0) return 0;
    if (n == 1) return ticks[0] + std::max(0.0, x);
    if (x <= 0) return ticks[0];
    const double last = static_cast<double>(n - 1);
    if (x >= last) return ticks[n - 1] + (x - last) * (static_cast<double>(ticks[n - 1]) - ticks[n - 2]);
    const auto k = static_cast<std::size_t>(x);
    const double f = x - static_cast<double>(k);
    return ticks[k] + f * (static_cast<double>(ticks[k + 1]) - ticks[k]);
}

// Positions within 1e-9 of a key are taken as the key (y snapped to the
// nearest integer). The nearest integer and the ceiling come from one
// truncation instead of libm's round and ceil (calls on baseline x86-64,
// which the player makes for every channel of a frame); for 0 < y <= key
// count they are exactly std::round's and std::ceil's, and y <= 0 gives the
// first segment whether snapped or not.
KeySegment key_segment(double x, std::uint32_t key_count, std::uint32_t keys_per_tick) {
    KeySegment out;
    if (key_count <= 1) {
        out.last = true;
        return out;
    }
    double y = x * keys_per_tick;
    const double last = key_count - 1;
    if (!(y > 0)) return out;
    if (y > last + 1) {  // no snapping brings it back to the last key
        out.k = key_count - 1;
        out.last = true;
        out.s = 1;
        return out;
    }
    const auto floor = static_cast<double>(static_cast<std::int64_t>(y));  // y > 0: trunc is floor
    const double nearest = y - floor < 0.5 ? floor : floor + 1;            // ties away from zero, as std::round
    if (std::fabs(y - nearest) < 1e-9) y = nearest;
    if (y <= 0) return out;
    if (y > last) {
        out.k = key_count - 1;
        out.last = true;
        out.s = 1;
        return out;
    }
    const auto below = static_cast<double>(static_cast<std::int64_t>(y));
    const double c = (below < y ? below + 1 : below) - 1;  // std::ceil(y) - 1
    out.k = static_cast<std::uint32_t>(c);
    out.s = y - c;
    return out;
}

double ease_ends(double x, const Ticks& ticks, double end, double accel, double decel) {
    if (ticks.empty() || (accel <= 0 && decel <= 0)) return x;
    const double t0 = ticks[0];
    const std::size_t n = ticks.size();
    const double first_end = n >= 3 ? static_cast<double>(ticks[1]) : end;  // first interval [t0, first_end]
    const double last_start = n >= 3 ? static_cast<double>(ticks[n - 2]) : t0;  // last interval [last_start, end]
    if (x <= t0 || x >= end) return x;
    if (n < 3) return t0 + trapezoid(x - t0, end - t0, accel, decel);
    if (x < first_end) {
        const double d = first_end - t0;
        return t0 + trapezoid(x - t0, d, std::min(accel, d), 0);
    }
    if (x > last_start) {
        const double d = end - last_start;
        return last_start + trapezoid(x - last_start, d, 0, std::min(decel, d));
    }
    return x;
}

Phase phase(double r, const Ticks& ticks, double end, std::uint32_t loop, bool rloop, double accel,
            double decel) {
    Phase out;
    if (r < 0) return out;
    out.started = true;
    const double start = ticks.empty() ? 0 : ticks.front();
    if (r < start) {  // on the way in: nothing applies yet (locate says `before`)
        out.position = r;
        return out;
    }
    const double length = end - start;
    if (length <= 0) {
        out.finished = true;
        out.position = start;
        return out;
    }
    const double cycle = rloop ? 2 * length : length;
    double q = r - start;
    if (loop != 1) {
        const double cycles = loop == 0 ? 1.0 : static_cast<double>(loop);
        if (q >= cycles * cycle) {
            out.finished = true;
            out.position = rloop ? start : end;
            return out;
        }
    }
    q = std::fmod(q, cycle);
    if (rloop && q > length) q = cycle - q;
    out.position = ease_ends(start + q, ticks, end, accel, decel);
    return out;
}

}  // namespace hsfanim::rt
