// Test helpers for quantization (tests/lower/quantize_*_test.cpp): compiling
// a document with lowering options, opening the result with the runtime, and
// the rotation metric measured independently of the compiler.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/rt/program.h"

namespace quantize_test {

namespace lower = hsfanim::lower;
namespace rt = hsfanim::rt;

struct Compiled {
    std::vector<std::uint8_t> bytes;
    lower::LowerReport report;
};

inline Compiled compile(std::string_view xml, const lower::LowerOptions& options) {
    hsfanim::diag::DiagnosticSink sink(hsfanim::diag::SinkOptions{});
    Compiled out;
    std::optional<std::vector<std::uint8_t>> bytes;
    if (auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink)) {
        (void)hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink);
        REQUIRE(!sink.has_errors());
        bytes = lower::lower(*doc, hsfanim::check::resolve(*doc), options, sink, &out.report);
    }
    REQUIRE(bytes.has_value());
    out.bytes = std::move(*bytes);
    return out;
}

inline lower::LowerOptions quantizing(unsigned bits, std::optional<double> max_error = std::nullopt,
                                      bool even_if_larger = true) {
    lower::LowerOptions o;
    o.quantize.enabled = true;
    o.quantize.bits = bits;
    o.quantize.max_error = max_error;
    o.quantize.even_if_larger = even_if_larger;
    return o;
}

inline rt::Program open(const std::vector<std::uint8_t>& bytes) {
    rt::Error e;
    auto p = rt::Program::open(bytes.data(), bytes.size(), &e);
    REQUIRE_MESSAGE(p.has_value(), e.message);
    return std::move(*p);
}

// The angle in degrees of the rotation between two quaternions: that of the
// relative rotation r = conj(a) b (each normalised, in double), 2 atan2(|r.xyz|,
// |r.w|), which keeps small angles that acos(r.w) would round away.
inline double rotation_degrees(const float* fa, const float* fb) {
    double la = 0, lb = 0;
    for (int i = 0; i < 4; ++i) la += double{fa[i]} * fa[i], lb += double{fb[i]} * fb[i];
    const double ax = -fa[0] / std::sqrt(la), ay = -fa[1] / std::sqrt(la), az = -fa[2] / std::sqrt(la);
    const double aw = fa[3] / std::sqrt(la);
    const double bx = fb[0] / std::sqrt(lb), by = fb[1] / std::sqrt(lb), bz = fb[2] / std::sqrt(lb);
    const double bw = fb[3] / std::sqrt(lb);
    const double rx = aw * bx + ax * bw + ay * bz - az * by;
    const double ry = aw * by - ax * bz + ay * bw + az * bx;
    const double rz = aw * bz + ax * by - ay * bx + az * bw;
    const double rw = aw * bw - ax * bx - ay * by - az * bz;
    return 2 * std::atan2(std::sqrt(rx * rx + ry * ry + rz * rz), std::fabs(rw)) * 180 / std::numbers::pi;
}

}  // namespace quantize_test
