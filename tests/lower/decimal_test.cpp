// Decimal keys (compiler/src/lower/decimal.cpp, runtime-min's rt/keys.h): the
// compiler stores a numeric track as decimal keys only where every key decodes
// to exactly the float it read from the XML, and only where that is smaller;
// everything else stays floats. Checked by opening the output with the
// runtime and comparing every decoded key with the float that the same
// number reads as (std::from_chars, as the model reads it).
#include <doctest/doctest.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/keys.h"
#include "quantize_support.h"

namespace {

namespace fb = hsfanim::fb;
using namespace quantize_test;  // compile, open; rt, lower

// One animation on ticks 0..n-1 with one interpolator `element` whose keys are
// the numbers `keys` (as written), `stride` per key.
std::string document(std::string_view element, const std::vector<std::string>& keys, std::size_t stride) {
    const std::size_t n = keys.size() / stride;
    std::string xml =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"10\">\n"
        "<Animation Name=\"a\" Target=\"SPATH:MODEL/x\"><Timeline>";
    for (std::size_t k = 0; k < n; ++k) xml += (k > 0 ? " " : "") + std::to_string(k);
    xml += "</Timeline>\n<" + std::string(element) + ">";
    for (std::size_t k = 0; k < n; ++k) {
        xml += stride == 1 ? " " : " [";
        for (std::size_t c = 0; c < stride; ++c) xml += (c > 0 ? " " : "") + keys[k * stride + c];
        if (stride != 1) xml += "]";
    }
    xml += "</" + std::string(element) + ">\n</Animation>\n</Animdef>\n";
    return xml;
}

float read_float(const std::string& text) {
    float f = 0;
    std::from_chars(text.data(), text.data() + text.size(), f);
    return f;
}

// Every key of interpolator 0 decodes to the float of its text, bit for bit.
void decodes_exactly(const rt::Program& p, const std::vector<std::string>& keys) {
    const std::uint32_t stride = rt::key_stride(p, 0);
    REQUIRE(stride > 0);
    float k[rt::max_key_floats];
    for (std::size_t i = 0; i < keys.size() / stride; ++i) {
        REQUIRE(rt::key_value(p, 0, static_cast<std::uint32_t>(i), k));
        for (std::uint32_t c = 0; c < stride; ++c) {
            const float want = read_float(keys[i * stride + c]);
            CHECK_MESSAGE(std::memcmp(&k[c], &want, sizeof want) == 0, keys[i * stride + c]);
        }
    }
}

// `n` keys of 3 components written with `decimals` decimals, a random walk.
std::vector<std::string> walk(std::size_t n, int decimals, std::uint32_t seed, double step = 0.05) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(-step, step);
    std::vector<std::string> out;
    double v[3] = {-16.0, 3.5, 120.0};
    for (std::size_t i = 0; i < n; ++i) {
        for (double& x : v) {
            x += d(rng);
            char buf[40];
            std::snprintf(buf, sizeof buf, "%.*f", decimals, x);
            out.emplace_back(buf);
        }
    }
    return out;
}

const fb::Interpolator& first(const rt::Program& p) { return *p.document().interpolators()->Get(0); }

}  // namespace

TEST_CASE("decimal keys: a track written with two decimals") {
    const std::vector<std::string> keys = walk(200, 2, 1);
    const Compiled c = compile(document("PosInterpolator", keys, 3), lower::LowerOptions{});
    const rt::Program p = open(c.bytes);
    const fb::Interpolator& ip = first(p);
    REQUIRE(ip.dec_base() != nullptr);
    CHECK(ip.values() == nullptr);
    CHECK(ip.dec_digits() == 2);
    CHECK(p.minor_version() == lower::format_minor_decimal);
    CHECK(c.report.format_minor == lower::format_minor_decimal);
    // Each width is what the component's range in hundredths needs.
    for (std::uint32_t comp = 0; comp < 3; ++comp) {
        long lo = 1L << 40, hi = -(1L << 40);
        for (std::size_t i = comp; i < keys.size(); i += 3) {
            const long k = std::lround(std::stod(keys[i]) * 100);
            lo = std::min(lo, k);
            hi = std::max(hi, k);
        }
        CHECK(ip.dec_base()->Get(comp) == lo);
        CHECK(ip.dec_bits()->Get(comp) == std::bit_width(static_cast<unsigned long>(hi - lo)));
    }
    decodes_exactly(p, keys);
    CHECK(c.report.sections.keys_decimal > 0);
    CHECK(c.report.sections.keys_exact == 0);
    CHECK(c.report.sections.keys_decimal < 200 * 12 / 2);  // under half of the floats
}

TEST_CASE("decimal keys: every spelling decodes exactly or stays floats") {
    SUBCASE("many decimals, integers, exponents") {
        for (const int decimals : {0, 1, 3, 5, 6}) {
            const std::vector<std::string> keys = walk(64, decimals, static_cast<std::uint32_t>(7 + decimals), 3.0);
            const Compiled c_p = compile(document("ScaleInterpolator", keys, 3), {});  // the Program reads these bytes in place
            const rt::Program p = open(c_p.bytes);
            decodes_exactly(p, keys);
        }
        const std::vector<std::string> keys = {"1e3", "2.5e-4", "-7E2", "0.000125", "1500000", "0", "3", "-0.5", "12.25"};
        const Compiled c_p = compile(document("ScaleInterpolator", keys, 3), {});  // the Program reads these bytes in place
        const rt::Program p = open(c_p.bytes);
        decodes_exactly(p, keys);
    }
    SUBCASE("values a decimal integer cannot hold stay floats") {
        // 1e-30 needs 30 decimals (more than 22); 3e9 with a decimal point
        // needs an integer beyond 32 bits; 9 digits everywhere overflow too.
        for (const auto& keys : {std::vector<std::string>{"1e-30", "1", "2", "3", "4", "5", "6", "7", "8"},
                                 std::vector<std::string>{"3e9", "0.5", "2", "3", "4", "5", "6", "7", "8"},
                                 std::vector<std::string>{"0.123456789", "1234.5678", "2", "3", "4", "5", "6", "7",
                                                          "8"}}) {
            const Compiled c = compile(document("PosInterpolator", keys, 3), {});
            const rt::Program p = open(c.bytes);
            CHECK(first(p).dec_base() == nullptr);
            CHECK(first(p).values() != nullptr);
            CHECK(p.minor_version() == lower::format_minor);
            decodes_exactly(p, keys);
        }
    }
    SUBCASE("negative zero stays floats: it would decode as +0") {
        const std::vector<std::string> keys = {"-0", "1", "2", "3", "4", "5", "6", "7", "8"};
        const Compiled c_p = compile(document("PosInterpolator", keys, 3), {});  // the Program reads these bytes in place
        const rt::Program p = open(c_p.bytes);
        CHECK(first(p).dec_base() == nullptr);
        decodes_exactly(p, keys);
    }
}

TEST_CASE("decimal keys: only where smaller") {
    // One key of one angle: 4 bytes of float beat the decimal fields.
    const Compiled one = compile(document("AxisRotInterpolator", {"90"}, 1), {});
    CHECK(first(open(one.bytes)).dec_base() == nullptr);
    CHECK(one.report.format_minor == lower::format_minor);
    // Many angles: decimal.
    std::vector<std::string> angles;
    for (int i = 0; i < 100; ++i) angles.push_back(std::to_string(i * 3) + ".5");
    const Compiled many = compile(document("AxisRotInterpolator", angles, 1), {});
    const rt::Program p = open(many.bytes);
    CHECK(first(p).dec_base() != nullptr);
    decodes_exactly(p, angles);
}

TEST_CASE("decimal keys: matrices and quaternions as written") {
    std::vector<std::string> m;
    for (int k = 0; k < 12; ++k) {
        for (int i = 0; i < 16; ++i) m.push_back(i % 5 == 0 ? "1" : (i >= 12 && i < 15 ? std::to_string(k) + ".25" : "0"));
    }
    const Compiled c_pm = compile(document("MatrixInterpolator", m, 16), {});  // the Program reads these bytes in place
    const rt::Program pm = open(c_pm.bytes);
    CHECK(first(pm).dec_base() != nullptr);
    decodes_exactly(pm, m);

    std::vector<std::string> q;
    for (int k = 0; k < 40; ++k) {
        const bool even = k % 2 == 0;
        for (const char* c : {"0", "0", even ? "0.6" : "0.8", even ? "0.8" : "0.6"}) q.emplace_back(c);
    }
    const Compiled c_pq = compile(document("QuatRotInterpolator", q, 4), {});  // the Program reads these bytes in place
    const rt::Program pq = open(c_pq.bytes);
    CHECK(first(pq).dec_base() != nullptr);
    decodes_exactly(pq, q);
}

TEST_CASE("decimal keys: quantization is measured against them and replaces them") {
    const std::vector<std::string> keys = walk(300, 3, 11, 0.5);
    const Compiled q = compile(document("PosInterpolator", keys, 3), quantizing(8, std::nullopt, false));
    const rt::Program p = open(q.bytes);
    REQUIRE(q.report.tracks.size() == 1);
    const lower::TrackReport& t = q.report.tracks[0];
    // exact_bytes is the decimal keys' size, not 12 bytes a key.
    CHECK(t.exact_bytes < std::size_t{300} * 12);
    if (t.outcome == lower::TrackReport::Outcome::quantized) {
        CHECK(first(p).quant_bits() == 8);
        CHECK(first(p).dec_base() == nullptr);
        CHECK(p.minor_version() >= lower::format_minor_quantized);
    } else {
        CHECK(t.outcome == lower::TrackReport::Outcome::not_smaller);
        CHECK(first(p).dec_base() != nullptr);
    }
}
