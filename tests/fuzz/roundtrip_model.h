// The document structure fuzz_roundtrip generates (roundtrip_generate.h),
// writes as XML (roundtrip_xml.h) and compares the runtime with: a small
// model of its own, independent of the validator's, holding exactly the
// values the XML says, and the value each channel must have at a tick where
// the format fixes it:
//   - at a key's tick: that key's value, whatever the interpolation;
//   - inside a linear segment (l): the linear interpolation of its two keys
//     (SLERP for a quaternion channel, unless its keys are a half turn
//     apart); inside a discrete one (d): the
//     segment's first key; inside a spline segment (t, b): not fixed here;
//   - before the first key: the first key; after the last: the last.
// A segment's kind is its first key's modifier, else the interpolator's
// Modifiers, else linear (DECISIONS §3.3). With m = k n keys on a timeline of
// n ticks, key j sits at timeline position j / k (DECISIONS §4), past the
// last tick on the extension of the last interval.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsfanim::fuzz::roundtrip {

enum class Kind : std::uint8_t { linear, discrete, tcb, spline };
enum class Channel : std::uint8_t { position, scale, rotation };

struct Key {
    std::optional<Kind> kind;  // the key's own modifier, if written
    double v[4] = {0, 0, 0, 1};  // x y z (w for a quaternion), as the XML reads
};

struct Track {
    Channel channel = Channel::position;
    std::optional<Kind> default_kind;  // the interpolator's Modifiers
    std::vector<Key> keys;             // a multiple of the timeline's length, or equal to it
};

struct Animation {
    std::string name;
    std::uint32_t target = 0;  // index into Document::targets, one animation each
    bool through_target_object = false;  // Target="TOB:oN" instead of the path
    std::vector<double> timeline;        // strictly increasing integer ticks, from 0
    std::vector<Track> tracks;           // at most one per channel
    std::vector<Animation> children;
};

struct Document {
    unsigned ticks_per_second = 10;
    std::vector<std::string> targets;  // "SPATH:MODEL/tN"
    std::vector<Animation> animations;
    std::string separator = " ";       // between items of a list
};

/// The tick of key j of a track of `keys` keys on `timeline`.
inline double key_tick(const std::vector<double>& timeline, std::size_t keys, std::size_t j) {
    const std::size_t n = timeline.size();
    const std::size_t k = keys / n;  // keys >= n: a multiple; keys < n never happens here
    const double p = static_cast<double>(j) / static_cast<double>(k);
    auto i = static_cast<std::size_t>(p);
    if (i >= n - 1) i = n - 2;  // the last interval, extended past the last tick
    return timeline[i] + (p - static_cast<double>(i)) * (timeline[i + 1] - timeline[i]);
}

inline double track_end(const Animation& a, const Track& t) {
    return key_tick(a.timeline, t.keys.size(), t.keys.size() - 1);
}

/// A value the format fixes, or nullopt (inside a spline segment).
struct Expected {
    double v[4] = {0, 0, 0, 1};
};

inline void slerp(const double* a, const double* b_in, double s, double* out) {
    double b[4] = {b_in[0], b_in[1], b_in[2], b_in[3]};
    double c = a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3];
    if (c < 0) {  // the shorter way
        for (double& x : b) x = -x;
        c = -c;
    }
    double wa = 1 - s, wb = s;
    if (c < 0.9995) {
        const double omega = std::acos(c > 1 ? 1 : c);
        wa = std::sin((1 - s) * omega) / std::sin(omega);
        wb = std::sin(s * omega) / std::sin(omega);
    }
    double n = 0;
    for (int i = 0; i < 4; ++i) {
        out[i] = wa * a[i] + wb * b[i];
        n += out[i] * out[i];
    }
    n = std::sqrt(n);
    for (int i = 0; i < 4; ++i) out[i] /= n;
}

inline std::optional<Expected> expected(const Animation& a, const Track& t, double tick) {
    const std::size_t m = t.keys.size();
    Expected e;
    auto copy = [&](std::size_t j) {
        for (int i = 0; i < 4; ++i) e.v[i] = t.keys[j].v[i];
        return e;
    };
    if (tick <= key_tick(a.timeline, m, 0)) return copy(0);
    if (tick >= key_tick(a.timeline, m, m - 1)) return copy(m - 1);
    // The segment [j, j + 1) holding the tick: key ticks increase with j.
    std::size_t j = 0, above = m - 1;  // key_tick(j) < tick < key_tick(above)
    while (above - j > 1) {
        const std::size_t mid = j + (above - j) / 2;
        (key_tick(a.timeline, m, mid) <= tick ? j : above) = mid;
    }
    const double t0 = key_tick(a.timeline, m, j);
    if (tick == t0) return copy(j);
    const double u = (tick - t0) / (key_tick(a.timeline, m, j + 1) - t0);
    const Kind kind = t.keys[j].kind.value_or(t.default_kind.value_or(Kind::linear));
    if (kind == Kind::discrete) return copy(j);
    if (kind != Kind::linear) return std::nullopt;
    const double* p = t.keys[j].v;
    const double* q = t.keys[j + 1].v;
    if (t.channel == Channel::rotation) {
        // Keys (nearly) 90 degrees apart in 4D, i.e. a half turn: both ways
        // round are as short, and which one is taken hangs on rounding (the
        // lowering normalises, quantization moves keys). Not fixed.
        const double c = p[0] * q[0] + p[1] * q[1] + p[2] * q[2] + p[3] * q[3];
        if (std::fabs(c) < 0.02) return std::nullopt;
        slerp(p, q, u, e.v);
    } else {
        for (int i = 0; i < 3; ++i) e.v[i] = p[i] + u * (q[i] - p[i]);
    }
    return e;
}

}  // namespace hsfanim::fuzz::roundtrip
