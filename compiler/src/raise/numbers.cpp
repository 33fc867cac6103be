// The model reads every number as a double (std::from_chars), refuses one
// beyond the float range (|v| > FLT_MAX), and lowering rounds it to float.
// The shortest decimal that reads back as a float is exact when read as a
// float directly, but not always through that path: read as a double first
// and then rounded it could land on the midpoint between two floats and
// round to the other one (double rounding), and for FLT_MAX itself it is
// 3.4028235e+38, which as a double is above FLT_MAX and refused. So the short
// form is checked through exactly that path, and where it fails the float's
// exact double value is written instead (its shortest double form), which
// reads back as that double and rounds to the float without any error.
//
// Unit vectors need more: lowering keeps one whose length, computed in double
// from the decimals, is within 2^-22 of 1, and divides any other by its
// length. The floats it kept came from decimals that passed, but their own
// shortest (or exact) decimals need not: each moves a component by up to half
// a float ulp, and the length with them (a found case: 1 + 2.75e-7 against a
// tolerance of 2.38e-7). Then each component is written as a double moved by
// just under half the distance to its neighbouring float, towards zero when
// the length is too long and away from it when too short: still that float,
// and the length back within the tolerance (the decimals lowering first read
// were in those same intervals, so one such choice exists).
#include "numbers.h"

#include <array>
#include <bit>
#include <cfloat>
#include <cmath>
#include <limits>
#include <vector>

namespace hsfanim::raise {

namespace {

// Lowering's test (compiler/src/lower/vectors.h, unit()): kept as written.
constexpr double kUnitTolerance = 1.0 / (1 << 22);

bool kept_as_written(std::span<const double> v) {
    double sq = 0;
    for (const double x : v) sq += x * x;
    return std::fabs(std::sqrt(sq) - 1.0) <= kUnitTolerance;
}

double shortest_reading(float f) {
    std::string text;
    append_float(text, f);
    double d = 0;
    std::from_chars(text.data(), text.data() + text.size(), d);
    return d;
}

void append_double(std::string& out, double d) {
    std::array<char, 64> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), d);
    out.append(buf.data(), r.ptr);
}

}  // namespace

void append_unit(std::string& out, std::span<const float> v) {
    std::vector<double> d(v.size());
    for (std::size_t i = 0; i < v.size(); ++i) d[i] = shortest_reading(v[i]);
    bool shortest = kept_as_written(d);
    if (!shortest) {
        double sq = 0;
        for (const float f : v) sq += static_cast<double>(f) * static_cast<double>(f);
        const bool shrink = std::sqrt(sq) > 1.0;
        for (std::size_t i = 0; i < v.size(); ++i) {
            const float f = v[i];
            const float toward = shrink == (f > 0) ? -std::numeric_limits<float>::infinity()
                                                   : std::numeric_limits<float>::infinity();
            const float neighbour = std::nextafter(f, toward);
            d[i] = f == 0 || !std::isfinite(neighbour)
                       ? static_cast<double>(f)
                       : static_cast<double>(f) +
                             0.499 * (static_cast<double>(neighbour) - static_cast<double>(f));
            if (static_cast<float>(d[i]) != f) d[i] = f;
        }
    }
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0) out += ' ';
        if (shortest) {
            append_float(out, v[i]);
        } else {
            append_double(out, d[i]);
        }
    }
}

void append_float(std::string& out, float f) {
    std::array<char, 64> buf{};
    auto r = std::to_chars(buf.data(), buf.data() + buf.size(), f);
    double d = 0;
    std::from_chars(buf.data(), r.ptr, d);
    if (!(std::fabs(d) <= static_cast<double>(FLT_MAX)) ||
        std::bit_cast<std::uint32_t>(static_cast<float>(d)) != std::bit_cast<std::uint32_t>(f)) {
        r = std::to_chars(buf.data(), buf.data() + buf.size(), static_cast<double>(f));
    }
    out.append(buf.data(), r.ptr);
}

}  // namespace hsfanim::raise
