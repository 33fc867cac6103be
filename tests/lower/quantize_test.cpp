// --quantize (compiler/src/lower/quantize.cpp, runtime-min's rt/keys.h):
// generated tracks are compiled exactly and quantized, both files are opened
// with the runtime, every key of both is decoded (rt::key_value), and the
// measured error must stay within what lowering reported, within
// --max-error, and within the theoretical bound of the bits used.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "quantize_support.h"

namespace {

namespace fb = hsfanim::fb;
using namespace quantize_test;  // compile, open, quantizing, rotation_degrees; rt, lower

using Outcome = lower::TrackReport::Outcome;

// ---- documents -------------------------------------------------------------------------------

std::string num(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);
    return buf;
}

// One animation of `keys` keys on ticks 0..keys-1 with one interpolator of
// `element` whose keys are `values` (`stride` numbers each).
std::string document(std::string_view element, const std::vector<double>& values, std::size_t stride,
                     std::string_view attributes = "") {
    const std::size_t keys = values.size() / stride;
    std::string xml =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"10\">\n"
        "<Animation Name=\"a\" Target=\"SPATH:MODEL/x\"><Timeline>";
    for (std::size_t k = 0; k < keys; ++k) xml += (k > 0 ? " " : "") + std::to_string(k);
    xml += "</Timeline>\n<" + std::string(element) + std::string(attributes) + ">";
    for (std::size_t k = 0; k < keys; ++k) {
        xml += stride == 1 ? " " : " [";
        for (std::size_t c = 0; c < stride; ++c) xml += (c > 0 ? " " : "") + num(values[k * stride + c]);
        if (stride != 1) xml += "]";
    }
    xml += "</" + std::string(element) + ">\n</Animation>\n</Animdef>\n";
    return xml;
}

// ---- errors, measured here independently of the compiler ------------------------------------

struct Measured {
    double error = 0;  // vector kinds: largest component difference; QuatRot: degrees
    bool signs_kept = true;
    bool unit = true;
};

// Decodes every key of interpolator 0 of both programs.
Measured measure(const rt::Program& exact, const rt::Program& quantized) {
    Measured m;
    const std::uint32_t stride = rt::key_stride(exact, 0);
    REQUIRE(stride == rt::key_stride(quantized, 0));
    const std::uint32_t keys = exact.document().interpolators()->Get(0)->key_count();
    const bool quat = exact.document().interpolators()->Get(0)->kind() == fb::InterpolatorKind::QuatRot;
    float a[rt::max_key_floats], b[rt::max_key_floats];
    for (std::uint32_t k = 0; k < keys; ++k) {
        REQUIRE(rt::key_value(exact, 0, k, a));
        REQUIRE(rt::key_value(quantized, 0, k, b));
        if (quat) {
            m.error = std::max(m.error, rotation_degrees(a, b));
            double dot = 0, len = 0;
            for (int i = 0; i < 4; ++i) dot += double{a[i]} * b[i], len += double{b[i]} * b[i];
            m.signs_kept = m.signs_kept && dot > 0;
            m.unit = m.unit && std::fabs(std::sqrt(len) - 1) < 1e-6;
        } else {
            for (std::uint32_t c = 0; c < stride; ++c) {
                m.error = std::max(m.error, std::fabs(double{a[c]} - double{b[c]}));
            }
        }
    }
    CHECK(!rt::key_value(quantized, 0, keys, b));  // past the last key
    return m;
}

// The most a vector component can be off: half a step, plus the float
// rounding of the decoded value.
double vector_bound(const fb::Interpolator& ip) {
    const std::uint32_t top = (1U << ip.quant_bits()) - 1U;
    double bound = 0;
    for (std::uint32_t c = 0; c < ip.quant_min()->size(); ++c) {
        const double lo = ip.quant_min()->Get(c), step = ip.quant_step()->Get(c);
        const double hi = lo + step * top;
        bound = std::max(bound, step / 2 + std::ldexp(std::max(std::fabs(lo), std::fabs(hi)), -23));
    }
    return bound;
}

// The most a smallest-three quaternion of `bits` bits can be off, in
// degrees: each stored component within e = 1/sqrt(2)/(2^(bits-1) - 1)/2,
// the largest (>= 1/2) within 6e + 6e^2, so |q - q'| <= d and the rotation
// angle <= 4 asin(d / 2).
double quat_bound(unsigned bits) {
    const double e = 1 / std::numbers::sqrt2 / ((1U << (bits - 1)) - 1) / 2;
    const double d = std::sqrt(3 * e * e + (6 * e + 6 * e * e) * (6 * e + 6 * e * e)) + 1e-6;
    return 4 * std::asin(std::min(1.0, d / 2)) * 180 / std::numbers::pi;
}

// Compiles `xml` exactly and with `options`, decodes every key of both and
// checks the bounds; returns the track's report.
lower::TrackReport check_track(const std::string& xml, const lower::LowerOptions& options) {
    const Compiled exact = compile(xml, lower::LowerOptions{});
    const Compiled quantized = compile(xml, options);
    const rt::Program pe = open(exact.bytes);
    const rt::Program pq = open(quantized.bytes);
    REQUIRE(quantized.report.tracks.size() == 1);
    const lower::TrackReport& r = quantized.report.tracks.front();
    const fb::Interpolator& ip = *pq.document().interpolators()->Get(0);
    const Measured m = measure(pe, pq);
    INFO("kind " << std::string(r.kind) << ", bits " << r.bits << ", reported " << r.max_error
                 << ", measured " << m.error);
    CHECK(pe.minor_version() == exact.report.format_minor);  // 1.0, or 1.2 with decimal keys
    CHECK(pe.minor_version() != lower::format_minor_quantized);
    if (r.outcome != Outcome::quantized) {
        CHECK(ip.quant_bits() == 0);
        CHECK(m.error <= 1e-9);  // the same floats (the bytes are compared below)
        CHECK(pq.minor_version() == pe.minor_version());
        CHECK(quantized.bytes == exact.bytes);
        return r;
    }
    CHECK(pq.minor_version() >= lower::format_minor_quantized);  // 1.2 with packed ticks too
    CHECK(ip.quant_bits() == r.bits);
    CHECK(ip.values() == nullptr);
    CHECK(r.bits <= std::max(options.quantize.bits, ip.kind() == fb::InterpolatorKind::QuatRot ? 2U : 1U));
    // The reported maximum is the measured one (the same decoder), so a true
    // bound; the slack is the rounding of two formulas for the same angle.
    CHECK(m.error <= r.max_error * (1 + 1e-9) + 1e-9);
    CHECK(m.error >= r.max_error * (1 - 1e-9) - 1e-9);
    if (options.quantize.max_error) CHECK(m.error <= *options.quantize.max_error);
    const bool quat = ip.kind() == fb::InterpolatorKind::QuatRot;
    if (quat) {
        CHECK(m.signs_kept);
        CHECK(m.unit);
        CHECK(r.bits >= 2);
        CHECK(r.bits <= 15);
        if (r.bits >= 4) CHECK(m.error <= quat_bound(r.bits));
    } else {
        CHECK(m.error <= vector_bound(ip));
    }
    // Quantized output plays.
    auto player = rt::Player::create(pq);
    REQUIRE(player.has_value());
    player->seek(0.5);
    player->advance_ticks(1000);
    return r;
}

std::vector<double> random_values(std::size_t n, double lo, double hi, unsigned seed) {
    std::mt19937 gen(seed);
    std::uniform_real_distribution<double> d(lo, hi);
    std::vector<double> v(n);
    for (double& x : v) x = d(gen);
    return v;
}

std::vector<double> random_quats(std::size_t n, unsigned seed) {
    std::mt19937 gen(seed);
    std::normal_distribution<double> d(0, 1);
    std::vector<double> v;
    for (std::size_t k = 0; k < n; ++k) {
        double q[4], l = 0;
        for (double& x : q) x = d(gen), l += x * x;
        for (double x : q) v.push_back(x / std::sqrt(l));
    }
    return v;
}

const unsigned kBits[] = {16, 12, 8, 5, 3, 1};

}  // namespace

TEST_CASE("quantize: random positions at every bit count, with and without --max-error") {
    const std::string xml = document("PosInterpolator", random_values(3 * 300, -100, 100, 1), 3);
    for (const unsigned bits : kBits) {
        const lower::TrackReport r = check_track(xml, quantizing(bits));
        CHECK(r.outcome == Outcome::quantized);
        CHECK(r.bits == bits);  // random values need every bit
        CHECK(r.max_error <= 200.0 / ((1U << bits) - 1) / 2 * 1.0001);
        for (const double e : {0.001, 0.01, 0.5, 10.0}) {
            const lower::TrackReport m = check_track(xml, quantizing(bits, e));
            if (m.outcome == Outcome::quantized) {
                CHECK(m.max_error <= e);
                if (m.bits > 1) {
                    // The fewest bits: one fewer does not meet e (step / 2 > e there).
                    CHECK(200.0 / ((1U << (m.bits - 1)) - 1) / 2 > e * 0.9);
                }
            } else {
                CHECK(m.outcome == Outcome::over_error);
                CHECK(200.0 / ((1U << bits) - 1) / 2 > e * 0.9);
            }
        }
    }
}

TEST_CASE("quantize: constant, negative, tiny and huge ranges") {
    SUBCASE("constant: 1 bit, no error") {
        std::vector<double> v;
        for (int k = 0; k < 50; ++k) v.insert(v.end(), {3.25, -7, 1e-3});
        const lower::TrackReport r = check_track(document("PosInterpolator", v, 3), quantizing(16));
        CHECK(r.bits == 1);
        CHECK(r.max_error == 0);
        CHECK(check_track(document("PosInterpolator", v, 3), quantizing(16, 0.0)).bits == 1);
    }
    SUBCASE("negative") {
        const std::string xml = document("ScaleInterpolator", random_values(3 * 200, -500, -499, 2), 3);
        for (const unsigned bits : kBits) check_track(xml, quantizing(bits));
        check_track(xml, quantizing(16, 1e-4));
    }
    SUBCASE("tiny: a few ulps apart") {
        std::vector<double> v;
        for (int k = 0; k < 100; ++k) {
            const double x = 1 + (k % 7) * std::ldexp(1.0, -23);
            v.insert(v.end(), {x, -x, 8.0 * (k % 2)});
        }
        const std::string xml = document("PosInterpolator", v, 3);
        for (const unsigned bits : kBits) check_track(xml, quantizing(bits));
        // 3 bits (a step of 6/7 ulp) reach each of the 7 floats exactly.
        const lower::TrackReport r = check_track(xml, quantizing(16, 0.0));
        CHECK(r.outcome == Outcome::quantized);
        CHECK(r.max_error == 0);
        CHECK(r.bits <= 3);
    }
    // Key values lie within +-1e10 (hsfanim/check/limits.h): the largest ranges a document can have.
    SUBCASE("huge") {
        const std::string xml = document("PosInterpolator", random_values(3 * 100, -1e10, 1e10, 3), 3);
        for (const unsigned bits : kBits) check_track(xml, quantizing(bits));
        check_track(xml, quantizing(16, 1e6));
    }
    SUBCASE("the whole range of key values") {
        std::vector<double> v;
        for (int k = 0; k < 20; ++k) v.insert(v.end(), {k % 2 == 0 ? -1e10 : 1e10, 0, k * 5e8});
        const std::string xml = document("PosInterpolator", v, 3);
        for (const unsigned bits : kBits)
            check_track(xml, quantizing(bits));  // quantized or kept exact, never wrong
    }
    SUBCASE("0 allows no loss: random tracks stay exact") {
        const std::string xml = document("PosInterpolator", random_values(3 * 50, 0, 1, 4), 3);
        CHECK(check_track(xml, quantizing(16, 0.0)).outcome == Outcome::over_error);
    }
}

TEST_CASE("quantize: scale, colour, trail and axis rotation") {
    for (const unsigned bits : kBits) {
        check_track(document("ScaleInterpolator", random_values(3 * 80, 0.1, 4, 5), 3), quantizing(bits));
        check_track(document("ColorInterpolator", random_values(3 * 80, 0, 1, 6), 3), quantizing(bits));
        check_track(document("TrailInterpolator", random_values(3 * 80, -10, 10, 7), 3), quantizing(bits));
        check_track(document("AxisRotInterpolator", random_values(80, -3600, 3600, 8), 1), quantizing(bits));
    }
    const lower::TrackReport r =
        check_track(document("AxisRotInterpolator", random_values(500, 0, 720, 9), 1), quantizing(16, 0.05));
    CHECK(r.outcome == Outcome::quantized);
    CHECK(r.bits < 16);
    CHECK(r.max_error <= 0.05);
}

TEST_CASE("quantize: quaternions, random, near each axis, with w < 0") {
    const std::string random_xml = document("QuatRotInterpolator", random_quats(400, 10), 4);
    for (const unsigned bits : kBits) {
        const lower::TrackReport r = check_track(random_xml, quantizing(bits));
        CHECK(r.bits == std::clamp(bits, 2U, 15U));
    }
    for (const double e : {1.0, 0.1, 0.01}) {
        const lower::TrackReport r = check_track(random_xml, quantizing(16, e));
        CHECK(r.outcome == Outcome::quantized);
        CHECK(r.max_error <= e);
    }
    // 15 bits: up to about 0.005 degrees on random rotations.
    CHECK(check_track(random_xml, quantizing(16)).max_error < 0.006);
    CHECK(check_track(random_xml, quantizing(16, 0.001)).outcome == Outcome::over_error);

    // Near each axis (the largest component is x, y, z or w, of either sign),
    // and exactly on them.
    std::vector<double> v;
    std::mt19937 gen(11);
    std::uniform_real_distribution<double> small(-0.01, 0.01);
    for (int axis = 0; axis < 4; ++axis) {
        for (const double sign : {1.0, -1.0}) {
            for (int k = 0; k < 10; ++k) {
                double q[4] = {0, 0, 0, 0}, l = 0;
                for (int i = 0; i < 4; ++i) q[i] = k == 0 ? 0 : small(gen);
                q[axis] = sign;
                for (const double x : q) l += x * x;
                for (const double x : q) v.push_back(x / std::sqrt(l));
            }
        }
    }
    // Ties: two, three and four components of equal magnitude.
    for (const auto& q : {std::vector<double>{0.5, -0.5, 0.5, -0.5},
                          {0.70710678, 0, 0, -0.70710678},
                          {0.57735027, 0.57735027, 0.57735027, 0},
                          {0, 0, 0, -1}}) {
        v.insert(v.end(), q.begin(), q.end());
    }
    const std::string axes_xml = document("QuatRotInterpolator", v, 4);
    for (const unsigned bits : kBits) check_track(axes_xml, quantizing(bits));
    check_track(axes_xml, quantizing(16, 0.01));
}

TEST_CASE("quantize: many keys") {
    check_track(document("PosInterpolator", random_values(3 * 20000, -1000, 1000, 12), 3), quantizing(16));
    check_track(document("QuatRotInterpolator", random_quats(20000, 13), 4), quantizing(16, 0.01));
}

TEST_CASE("quantize: a track is kept exact where quantizing would not make it smaller") {
    const std::string small = document("PosInterpolator", {0, 0, 0, 1, 2, 3, 4, 5, 6}, 3);
    const lower::TrackReport r = check_track(small, quantizing(16, std::nullopt, false));
    CHECK(r.outcome == Outcome::not_smaller);
    CHECK(check_track(small, quantizing(16, std::nullopt, true)).outcome == Outcome::quantized);
    // Quaternions have no range to store: a few keys already gain, even with
    // the longer vtable the appended fields need; three do not.
    const std::string quats = document("QuatRotInterpolator", random_quats(6, 14), 4);
    CHECK(check_track(quats, quantizing(16, std::nullopt, false)).outcome == Outcome::quantized);
    const std::string three = document("QuatRotInterpolator", random_quats(3, 14), 4);
    CHECK(check_track(three, quantizing(16, std::nullopt, false)).outcome == Outcome::not_smaller);
    // Large tracks get smaller, and the sections say so.
    const std::string big = document("PosInterpolator", random_values(3 * 1000, -1, 1, 15), 3);
    const Compiled exact = compile(big, lower::LowerOptions{});
    const Compiled q = compile(big, quantizing(16, std::nullopt, false));
    CHECK(q.report.tracks.front().outcome == Outcome::quantized);
    CHECK(q.bytes.size() + 5900 < exact.bytes.size());  // 12 bytes a key become 6 (ticks stay 4)
    CHECK(q.report.sections.total() == q.bytes.size());
    CHECK(exact.report.sections.total() == exact.bytes.size());
    CHECK(exact.report.sections.keys_exact >= 12000);
    CHECK(exact.report.sections.keys_quantized == 0);
    CHECK(q.report.sections.keys_exact == 0);
    CHECK(q.report.sections.keys_quantized >= 6000);
    CHECK(q.report.sections.keys_quantized < 6100);
    CHECK(q.report.sections.trailer == rt::trailer_size);
}

TEST_CASE("quantize: deterministic, and exact output is unchanged") {
    const std::string xml = document("QuatRotInterpolator", random_quats(100, 16), 4);
    CHECK(compile(xml, quantizing(12)).bytes == compile(xml, quantizing(12)).bytes);
    CHECK(compile(xml, quantizing(16, 0.01)).bytes == compile(xml, quantizing(16, 0.01)).bytes);
    lower::LowerOptions off;
    off.quantize.bits = 3;  // ignored: not enabled
    CHECK(compile(xml, off).bytes == compile(xml, lower::LowerOptions{}).bytes);
    CHECK(compile(xml, off).report.tracks.empty());
}

TEST_CASE("quantize: position tracks that orient their target along the path stay exact") {
    const std::vector<double> pos = random_values(3 * 100, -5, 5, 18);
    for (const char* attributes : {" FollowPath=\"1\"", " Modifiers=\"f\"", " Modifiers=\"fl\""}) {
        const lower::TrackReport r =
            check_track(document("PosInterpolator", pos, 3, attributes), quantizing(16));
        CHECK(r.outcome == Outcome::follows_path);
    }
    CHECK(check_track(document("PosInterpolator", pos, 3, " Modifiers=\"b\""), quantizing(16)).outcome ==
          Outcome::quantized);
    // One key with its own f is enough.
    std::string xml = document("PosInterpolator", pos, 3);
    xml.replace(xml.find("[") + 1, 0, "f ");
    CHECK(check_track(xml, quantizing(16)).outcome == Outcome::follows_path);
}

TEST_CASE("quantize: quaternion tracks with spins stay exact") {
    std::string xml = document("QuatRotInterpolator", random_quats(50, 19), 4);
    CHECK(check_track(xml, quantizing(16)).outcome == Outcome::quantized);
    xml.replace(xml.find("[") + 1, 0, "[es 2] ");
    CHECK(check_track(xml, quantizing(16)).outcome == Outcome::spins);
}

TEST_CASE("quantize: string kinds and matrices stay exact and are not reported") {
    const std::string xml =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef>\n<Animation Name=\"a\" "
        "Target=\"SPATH:MODEL/x\">"
        "<Timeline>0 10</Timeline>"
        "<MatrixInterpolator>[1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] [1 0 0 0 0 1 0 0 0 0 1 0 5 0 0 "
        "1]</MatrixInterpolator>"
        "<SegSwitchInterpolator>\"SPATH:MODEL/a\" \"SPATH:MODEL/b\"</SegSwitchInterpolator>"
        "</Animation>\n</Animdef>\n";
    const Compiled c = compile(xml, quantizing(8));
    CHECK(c.report.tracks.empty());
    CHECK(c.bytes == compile(xml, lower::LowerOptions{}).bytes);
}

TEST_CASE("quantize: playback of quantized keys follows the exact playback") {
    // Linear keys: between keys the error stays within the keys' error.
    const std::vector<double> pos = random_values(3 * 30, -50, 50, 17);
    const std::string xml = document("PosInterpolator", pos, 3);
    const Compiled exact = compile(xml, lower::LowerOptions{});
    const Compiled q = compile(xml, quantizing(10));
    const rt::Program pe = open(exact.bytes), pq = open(q.bytes);
    auto a = rt::Player::create(pe);
    auto b = rt::Player::create(pq);
    REQUIRE(a.has_value());
    REQUIRE(b.has_value());
    const double bound = q.report.tracks.front().max_error;
    for (double t = 0; t <= 30; t += 0.37) {
        a->seek(t);
        b->seek(t);
        const rt::Vec3 x = a->target(0).translation, y = b->target(0).translation;
        CHECK(std::fabs(x.x - y.x) <= bound * (1 + 1e-6) + 1e-5);
        CHECK(std::fabs(x.y - y.y) <= bound * (1 + 1e-6) + 1e-5);
        CHECK(std::fabs(x.z - y.z) <= bound * (1 + 1e-6) + 1e-5);
    }
}
