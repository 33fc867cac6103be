// fuzz_roundtrip's generator: the fuzzer's bytes, read as a stream of
// choices, build a Document (roundtrip_model.h) that is valid by
// construction: every choice picks among valid options only, and running out
// of bytes picks the first. So the mutator explores structures (how many
// animations, how deep, which channels, how many keys of which kind, ticks,
// values) instead of syntax. Values are multiples of 1/16 (exact in float and
// in decimal); quaternions are normalised and then read back from the text
// the XML writer prints, so the model holds what the compiler reads.
#pragma once

#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include "roundtrip_model.h"

namespace hsfanim::fuzz::roundtrip {

// At most 4 animations: enough for every structure the model tells apart (a
// root, a child, a grandchild and a sibling or second root; each with its
// own channels, kinds, key counts and target by path or TargetObject). The
// checks are per animation, and each further one repeats them on one more
// target while every step plays all of them, so the work grew with the square
// of the count: with 8 the median 4 KB input made 3.4 KB of XML (6.7 KB at
// most; with 4, 2.2 KB and 4 KB, the size of the other targets' inputs), and
// the target ran 1.4 times fewer inputs per CPU-second than with 4
// for 0.5-0.9 % more edges (of 5 800) at the end of a 20 s run
// (tests/fuzz/README.md, "Speed").
inline constexpr std::size_t kMaxAnimations = 4;
inline constexpr int kMaxDepth = 3;
inline constexpr std::size_t kMaxTicks = 6;

class Choices {
public:
    Choices(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}
    /// 0..n-1 (0 when the bytes are used up).
    unsigned pick(unsigned n) { return pos_ < size_ ? data_[pos_++] % n : 0; }
    /// A multiple of 1/16 in [-range, range].
    double value(unsigned range) {
        const unsigned hi = pick(256), lo = pick(256);
        const int steps = static_cast<int>((hi << 8 | lo) % (32 * range + 1)) - static_cast<int>(16 * range);
        return steps / 16.0;
    }

private:
    const std::uint8_t* data_;
    std::size_t size_;
    std::size_t pos_ = 0;
};

/// The float the XML text of `v` reads as (shortest round-trip form).
inline double as_written(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, static_cast<float>(v));
    float back = 0;
    std::from_chars(buf, r.ptr, back);
    return back;
}

inline std::optional<Kind> pick_kind(Choices& c, Channel channel) {
    // Position and scale: l, d, t and b; rotation: l, d and b (squad).
    switch (c.pick(channel == Channel::rotation ? 4 : 5)) {
        case 0: return std::nullopt;
        case 1: return Kind::linear;
        case 2: return Kind::discrete;
        case 3: return Kind::spline;
        default: return Kind::tcb;
    }
}

inline Key make_key(Choices& c, Channel channel) {
    Key k;
    k.kind = pick_kind(c, channel);
    if (channel == Channel::rotation) {
        double q[4], n = 0;
        for (double& x : q) {
            x = c.value(1);
            n += x * x;
        }
        if (n < 1e-3) q[3] = n = 1;
        for (int i = 0; i < 4; ++i) k.v[i] = as_written(q[i] / std::sqrt(n));
    } else if (channel == Channel::scale) {
        for (int i = 0; i < 3; ++i) k.v[i] = 0.0625 + std::fabs(c.value(8));
    } else {
        for (int i = 0; i < 3; ++i) k.v[i] = c.value(64);
    }
    return k;
}

inline Animation make_animation(Choices& c, Document& doc, std::size_t& count, std::size_t most, int depth) {
    Animation a;
    a.name = "a" + std::to_string(count++);
    a.target = static_cast<std::uint32_t>(doc.targets.size());
    doc.targets.push_back("SPATH:MODEL/t" + std::to_string(a.target));
    a.through_target_object = c.pick(2) == 1;
    const std::size_t ticks = 2 + c.pick(kMaxTicks - 1);
    double tick = 0;
    for (std::size_t i = 0; i < ticks; ++i) {
        a.timeline.push_back(tick);
        tick += 1 + c.pick(40);
    }
    const unsigned channels = 1 + c.pick(7);  // a non-empty subset of the three
    for (unsigned ch = 0; ch < 3; ++ch) {
        if ((channels & (1U << ch)) == 0) continue;
        Track t;
        t.channel = static_cast<Channel>(ch);
        t.default_kind = pick_kind(c, t.channel);
        const std::size_t keys = ticks * (1 + c.pick(2));  // n or 2 n
        t.keys.reserve(keys);
        for (std::size_t j = 0; j < keys; ++j) t.keys.push_back(make_key(c, t.channel));
        a.tracks.push_back(std::move(t));
    }
    if (depth < kMaxDepth) {
        const unsigned children = c.pick(3);
        for (unsigned i = 0; i < children && count < most; ++i)
            a.children.push_back(make_animation(c, doc, count, most, depth + 1));
    }
    return a;
}

/// The document of `data`, with at most `most` animations (tests/fuzz/speed
/// prints larger ones, of up to 8, for the other targets' inputs).
inline Document generate(const std::uint8_t* data, std::size_t size, std::size_t most = kMaxAnimations) {
    Choices c(data, size);
    Document doc;
    doc.ticks_per_second = 1 + c.pick(60);
    static const char* const separators[] = {" ", "  ", "\n      ", "\t"};
    doc.separator = separators[c.pick(4)];
    std::size_t count = 0;
    const unsigned roots = 1 + c.pick(3);
    for (unsigned i = 0; i < roots && count < most; ++i)
        doc.animations.push_back(make_animation(c, doc, count, most, 1));
    return doc;
}

}  // namespace hsfanim::fuzz::roundtrip
