// Packing (packing.h; encodings: schema/hsfanim.fbs "Decimal keys" and
// "Packed ticks").
//
// Decimal keys, per numeric track:
//   1. every value's shortest decimal spelling (std::to_chars: the fewest
//      digits that read back as the same float, which is how the XML wrote
//      it unless it wrote more digits than a float holds) gives an integer
//      mantissa m and exponent e, value = m * 10^e;
//   2. d is the most decimals any value needs (max of -e, at least 0); every
//      value is then the integer k = m * 10^(e + d), and k must fit in 32
//      bits signed (else the track stays floats);
//   3. each component stores k - (its smallest k) in the bits its range
//      needs;
//   4. every value is decoded with rt::KeyReader and must be bit for bit its
//      float (division in double then rounding to float can, rarely, land on
//      the other neighbour, and -0 decodes as +0): else the track stays
//      floats;
//   5. the track is stored this way only if that is smaller.
//
// Packed ticks, per timeline: tick - (first tick) in the bits the last one
// needs, where that is smaller than plain ticks. (Ticks are integers: there
// is nothing to verify.)
#include "packing.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <limits>
#include <optional>

#include "bit_stream.h"
#include "hsfanim/rt/keys.h"

namespace hsfanim::lower {
namespace {

constexpr unsigned kMaxDigits = 22;  // P1: 10^d is an exact double

struct Decimal {
    std::int64_t mantissa = 0;  // at most 9 digits: a float's shortest spelling
    int exponent = 0;           // value = mantissa * 10^exponent
};

// The shortest decimal that reads back as `v` (finite).
Decimal shortest(float v) {
    char text[64];
    const auto [end, ec] = std::to_chars(text, text + sizeof text, v);
    Decimal d;
    bool negative = false;
    const char* p = text;
    if (p < end && *p == '-') {
        negative = true;
        ++p;
    }
    bool fraction = false;
    for (; p < end && *p != 'e'; ++p) {
        if (*p == '.') {
            fraction = true;
            continue;
        }
        d.mantissa = d.mantissa * 10 + (*p - '0');
        if (fraction) --d.exponent;
    }
    if (p < end) {  // 'e', sign, digits
        int e = 0;
        std::from_chars(p + 1 + (p[1] == '+' ? 1 : 0), end, e);
        d.exponent += e;
    }
    while (d.mantissa != 0 && d.mantissa % 10 == 0) {
        d.mantissa /= 10;
        ++d.exponent;
    }
    if (negative) d.mantissa = -d.mantissa;
    return d;
}

// m * 10^p for p >= 0 if it fits in int32, else nothing.
std::optional<std::int32_t> scaled(std::int64_t m, int p) {
    constexpr std::int64_t lo = std::numeric_limits<std::int32_t>::min();
    constexpr std::int64_t hi = std::numeric_limits<std::int32_t>::max();
    for (; p > 0; --p) {
        if (m > hi || m < lo) return std::nullopt;
        m *= 10;
    }
    if (m > hi || m < lo) return std::nullopt;
    return static_cast<std::int32_t>(m);
}

std::size_t round4(std::size_t n) { return (n + 3) & ~std::size_t{3}; }

std::size_t floats_written(const PlanInterpolator& ip) { return 4 + 4 + 4 * ip.values.size(); }

std::size_t decimal_written(const PlanInterpolator& ip) {
    const std::size_t stride = ip.dec_base.size();
    return 4 + 4                                   // dec_digits, with its vtable slot
           + 4 + 4 + 4 * stride                    // dec_base
           + 4 + round4(4 + stride)                // dec_bits
           + (ip.dec_keys.empty() ? 0 : 4 + round4(4 + ip.dec_keys.size()));  // dec_keys
}

// Steps 1-4 for one track; false leaves `ip` without decimal keys.
bool encode(PlanInterpolator& ip) {
    const std::size_t n = ip.values.size();
    const std::size_t stride = n / ip.key_count;
    std::vector<Decimal> decimals(n);
    int digits = 0;
    for (std::size_t v = 0; v < n; ++v) {
        decimals[v] = shortest(ip.values[v]);
        digits = std::max(digits, -decimals[v].exponent);
    }
    if (digits > static_cast<int>(kMaxDigits)) return false;
    std::vector<std::int32_t> k(n);
    for (std::size_t v = 0; v < n; ++v) {
        const auto x = scaled(decimals[v].mantissa, decimals[v].exponent + digits);
        if (!x) return false;
        k[v] = *x;
    }
    std::vector<std::int32_t> base(stride, std::numeric_limits<std::int32_t>::max());
    std::vector<std::int32_t> top(stride, std::numeric_limits<std::int32_t>::min());
    for (std::size_t v = 0; v < n; ++v) {
        base[v % stride] = std::min(base[v % stride], k[v]);
        top[v % stride] = std::max(top[v % stride], k[v]);
    }
    std::vector<std::uint8_t> widths(stride);
    std::uint64_t record = 0;
    for (std::size_t c = 0; c < stride; ++c) {
        const auto range = static_cast<std::uint64_t>(std::int64_t{top[c]} - base[c]);
        widths[c] = static_cast<std::uint8_t>(std::bit_width(range));
        record += widths[c];
    }
    std::vector<std::uint8_t> packed((record * ip.key_count + 7) / 8);
    std::uint64_t at = 0;
    for (std::size_t v = 0; v < n; ++v) {
        const std::size_t c = v % stride;
        put_bits(packed, at, static_cast<std::uint32_t>(std::int64_t{k[v]} - base[c]), widths[c]);
        at += widths[c];
    }
    const rt::KeyReader reader = rt::KeyReader::decimal(packed.data(), base.data(), widths.data(),
                                                        static_cast<std::uint32_t>(stride),
                                                        static_cast<unsigned>(digits));
    float key[rt::max_key_floats];
    for (std::uint32_t j = 0; j < ip.key_count; ++j) {
        reader.read(j, key);
        if (std::memcmp(key, &ip.values[j * stride], stride * sizeof(float)) != 0) return false;
    }
    ip.dec_digits = static_cast<std::uint8_t>(digits);
    ip.dec_base = std::move(base);
    ip.dec_bits = std::move(widths);
    ip.dec_keys = std::move(packed);
    return true;
}

void drop_decimal(PlanInterpolator& ip) {
    ip.dec_digits = 0;
    ip.dec_base.clear();
    ip.dec_bits.clear();
    ip.dec_keys.clear();
}

std::size_t plain_ticks_written(const PlanTimeline& t) { return 4 + 4 + 4 * t.ticks.size(); }
std::size_t packed_ticks_written(const PlanTimeline& t) {
    // An empty `ticks` (it is required), tick_count, tick_base and tick_bits
    // with their vtable slots, and tick_keys.
    return 4 + 4 + (4 + 2) * 2 + (1 + 2) + 4 + round4(4 + t.tick_keys.size());
}

}  // namespace

void encode_decimal(Plan& plan) {
    for (PlanInterpolator& ip : plan.interpolators) {
        if (ip.values.empty() || ip.key_count == 0) continue;
        if (encode(ip) && decimal_written(ip) >= floats_written(ip)) drop_decimal(ip);
    }
}

void pack_ticks(Plan& plan) {
    for (PlanTimeline& t : plan.timelines) {
        if (t.ticks.size() < 2) continue;
        const std::uint32_t base = t.ticks.front();
        const auto bits = static_cast<unsigned>(std::bit_width(t.ticks.back() - base));
        std::vector<std::uint8_t> packed((std::uint64_t{bits} * t.ticks.size() + 7) / 8);
        for (std::size_t j = 0; j < t.ticks.size(); ++j) put_bits(packed, j * bits, t.ticks[j] - base, bits);
        t.tick_base = base;
        t.tick_bits = static_cast<std::uint8_t>(bits);
        t.tick_keys = std::move(packed);
        if (packed_ticks_written(t) >= plain_ticks_written(t)) {
            t.tick_base = 0;
            t.tick_bits = 0;
            t.tick_keys.clear();
        }
    }
}

bool packed(const Plan& plan) {
    return std::any_of(plan.interpolators.begin(), plan.interpolators.end(),
                       [](const PlanInterpolator& ip) { return ip.decimal(); }) ||
           std::any_of(plan.timelines.begin(), plan.timelines.end(),
                       [](const PlanTimeline& t) { return t.packed(); });
}

// Moved, not copied: lower.cpp emits the plan unpacked and, where the
// packed file is smaller, repacks it (a copy of the whole plan for that took
// 7 % of lowering's time in fuzz_roundtrip).
Packing unpack(Plan& plan) {
    Packing out;
    out.interpolators.reserve(plan.interpolators.size());
    for (PlanInterpolator& ip : plan.interpolators) {
        out.interpolators.push_back(
            {ip.dec_digits, std::move(ip.dec_base), std::move(ip.dec_bits), std::move(ip.dec_keys)});
        drop_decimal(ip);
    }
    out.timelines.reserve(plan.timelines.size());
    for (PlanTimeline& t : plan.timelines) {
        out.timelines.push_back({t.tick_base, t.tick_bits, std::move(t.tick_keys)});
        t.tick_base = 0;
        t.tick_bits = 0;
        t.tick_keys.clear();
    }
    return out;
}

void repack(Plan& plan, Packing&& packing) {
    for (std::size_t i = 0; i < plan.interpolators.size(); ++i) {
        PlanInterpolator& ip = plan.interpolators[i];
        Packing::Keys& k = packing.interpolators[i];
        ip.dec_digits = k.digits;
        ip.dec_base = std::move(k.base);
        ip.dec_bits = std::move(k.bits);
        ip.dec_keys = std::move(k.keys);
    }
    for (std::size_t i = 0; i < plan.timelines.size(); ++i) {
        PlanTimeline& t = plan.timelines[i];
        Packing::Ticks& p = packing.timelines[i];
        t.tick_base = p.base;
        t.tick_bits = p.bits;
        t.tick_keys = std::move(p.keys);
    }
}

std::size_t packing_saving(const Plan& plan) {
    std::size_t saved = 0;
    for (const PlanInterpolator& ip : plan.interpolators) {
        if (ip.decimal()) saved += floats_written(ip) - decimal_written(ip);
    }
    for (const PlanTimeline& t : plan.timelines) {
        if (t.packed()) saved += plain_ticks_written(t) - packed_ticks_written(t);
    }
    return saved;
}

std::size_t exact_keys_written(const PlanInterpolator& ip) {
    return ip.dec_base.empty() ? floats_written(ip) : decimal_written(ip);
}

}  // namespace hsfanim::lower
