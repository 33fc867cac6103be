// The format's limits behind three fuzz findings (corpus/regress/):
// what the checker refuses, lowering refuses and runtime-min refuses must be
// the same, from hsfanim/check/limits.h and its mirror in hsfanim/rt/program.h.
//   - fuzz_compile loop-above-2-31: a Loop in [2^31, 2^32) linted clean,
//     compiled, and the runtime refused the file.
//   - fuzz_runtime nonfinite-state-huge-tcb: finite but huge TCB parameters
//     (and, likewise, key values, pivots, scales) played non-finite values.
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <string_view>
#include <vector>

#include "../runtime/rt_compile.h"
#include "fuzz_play.h"
#include "hsfanim/check/limits.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/keys.h"

namespace {

namespace rt = hsfanim::rt;
namespace check = hsfanim::check;

static_assert(check::kMaxKeyValue == double{rt::max_key_value});
static_assert(check::kMaxTcb == double{rt::max_tcb});
static_assert(static_cast<double>(static_cast<float>(check::kMaxKeyValue)) == check::kMaxKeyValue,
              "the key value limit must be a float exactly, so that a value within it stays within it as a float");

// lint's errors for `xml`, one "CODE message" per line.
std::string lint(std::string_view xml) {
    hsfanim::diag::DiagnosticSink sink;
    std::string out;
    if (auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink)) {
        (void)check::check(*doc, check::CheckOptions{}, sink);
    }
    for (const auto& d : sink.diagnostics()) {
        if (d.severity == hsfanim::diag::Severity::error) out += std::string(d.id()) + " " + d.message + "\n";
    }
    return out;
}

std::string doc_with(std::string_view animation_attrs, std::string_view body, std::string_view target = "") {
    return std::string("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"10\">\n") +
           std::string(target) + "<Animation Name=\"a\" Target=\"" +
           (target.empty() ? "SPATH:MODEL/a" : "TOB:t") + "\" " + std::string(animation_attrs) + ">" +
           std::string(body) + "</Animation>\n</Animdef>\n";
}

// `bytes` (an .hsfa file) with every float equal to `from` replaced by `to`
// and the trailer recomputed: what a writer other than hsfanim could produce.
std::vector<std::uint8_t> patched(std::vector<std::uint8_t> bytes, float from, float to) {
    const std::size_t n = bytes.size() - rt::trailer_size;
    std::size_t replaced = 0;
    for (std::size_t i = 0; i + 4 <= n; i += 4) {  // floats are 4-aligned in a FlatBuffer
        float f;
        std::memcpy(&f, bytes.data() + i, 4);
        if (f != from) continue;
        std::memcpy(bytes.data() + i, &to, 4);
        ++replaced;
    }
    REQUIRE(replaced > 0);
    rt::write_trailer(bytes.data(), n, bytes.data() + n);
    return bytes;
}

std::string open_error(const std::vector<std::uint8_t>& bytes) {
    rt::Error e;
    if (rt::Program::open(bytes.data(), bytes.size(), &e)) return "opens";
    return e.message;
}

}  // namespace

TEST_CASE("format limits: Loop is below 2^31, as the runtime requires (fuzz_compile: loop-above-2-31)") {
    const std::string body =
        "<Timeline>0 5 10</Timeline><ColorInterpolator>[1 0 0] [1 1 0] [1 0 0]</ColorInterpolator>";
    CHECK(lint(doc_with("Loop=\"2147483648\"", body)) ==
          "NUMBER_INVALID '2147483648' is not a valid number; Loop must be below 2^31\n");
    CHECK(lint(doc_with("Loop=\"4294967295\"", body)).find("Loop must be below 2^31") != std::string::npos);
    // The largest Loop lints, compiles and opens.
    CHECK(lint(doc_with("Loop=\"2147483647\"", body)).empty());
    rt_test::Played played(doc_with("Loop=\"2147483647\"", body));
    hsfanim::fuzz::play_and_check(*played.program);
    // TicksPerSecond keeps the bound of a count (the runtime takes any non-zero uint32).
    CHECK(check::below_bound(check::kMaxCount) == "2^32");
    CHECK(check::below_bound(check::kMaxLoop) == "2^31");
}

TEST_CASE("format limits: key values, pivots, scales and TCB parameters beyond the format's range are NUMBER_INVALID") {
    const std::string timeline = "<Timeline>0 10 20</Timeline>";
    CHECK(lint(doc_with("", timeline + "<PosInterpolator>[0 0 0] [1 2 -1.5e10] [0 0 0]</PosInterpolator>")) ==
          "NUMBER_INVALID '-1.5e+10' is not a valid number; key values must lie within -1e10..1e10\n");
    CHECK(lint(doc_with("", timeline + "<AxisRotInterpolator>0 1e11 0</AxisRotInterpolator>")) ==
          "NUMBER_INVALID '1e+11' is not a valid number; key values must lie within -1e10..1e10\n");
    CHECK(lint(doc_with("", timeline + "<PosInterpolator>[t 0 0 0] [[t 0 11 0] 1 1 1] [2 2 2]</PosInterpolator>")) ==
          "NUMBER_INVALID '11' is not a valid number; tension, continuity and bias must lie within -10..10\n");
    CHECK(lint(doc_with("", "<Timeline Modifiers=\"[t -20]\">0 10 20</Timeline>"
                            "<PosInterpolator>[0 0 0] [1 1 1] [2 2 2]</PosInterpolator>"))
              .find("'-20' is not a valid number; tension") != std::string::npos);
    CHECK(lint(doc_with("", timeline + "<ScaleInterpolator Modifiers=\"[t 0 0 1e3]\">[1 1 1] [2 2 2] [1 1 1]"
                                       "</ScaleInterpolator>"))
              .find("'1000' is not a valid number; tension") != std::string::npos);
    const std::string pos = timeline + "<PosInterpolator>[0 0 0] [1 1 1] [2 2 2]</PosInterpolator>";
    CHECK(lint(doc_with("", pos, "<TargetObject Name=\"t\" Path=\"SPATH:MODEL/t\" Pivot=\"0 2e10 0\"/>")) ==
          "NUMBER_INVALID '2e+10' is not a valid number; key values must lie within -1e10..1e10\n");
    CHECK(lint(doc_with("", pos, "<TargetObject Name=\"t\" Path=\"SPATH:MODEL/t\" Scale=\"1 1 -1e12\"/>")) ==
          "NUMBER_INVALID '-1e+12' is not a valid number; key values must lie within -1e10..1e10\n");
    // Quaternions are normalised: their magnitude is not limited.
    CHECK(lint(doc_with("", timeline + "<QuatRotInterpolator>[0 0 0 1e20] [0 0 0 1] [0 0 0 1]</QuatRotInterpolator>"))
              .find("NUMBER_INVALID") == std::string::npos);
}

TEST_CASE("format limits: a document at every limit compiles, opens and plays finite values") {
    // Keys at +-1e10 and TCB parameters at +-10, chosen to make the tangents as
    // large as the limits allow, on a target whose pivot is at the limit too;
    // the state stays within the bound program.cpp works out (4.8e23).
    const std::string target = "<TargetObject Name=\"t\" Path=\"SPATH:MODEL/t\" Pivot=\"1e10 -1e10 1e10\"/>";
    const std::string body =
        "<Timeline>0 1 1000 1001 2000</Timeline>"
        "<PosInterpolator>[[t -10 10 10] -1e10 1e10 -1e10] [[t -10 -10 -10] 1e10 -1e10 1e10] "
        "[[t -10 10 -10] -1e10 -1e10 1e10] [[t -10 -10 10] 1e10 1e10 -1e10] [t -1e10 1e10 1e10]</PosInterpolator>"
        "<ScaleInterpolator>[[t -10 10 10] 1e10 -1e10 1e10] [[t -10 -10 -10] -1e10 1e10 -1e10] "
        "[[t -10 10 -10] 1e10 1e10 -1e10] [[t -10 -10 10] -1e10 -1e10 1e10] [t 1e10 -1e10 -1e10]</ScaleInterpolator>"
        "<AxisRotInterpolator>[[t -10 10 10] -1e10] [[t -10 -10 -10] 1e10] [t 1e10] [t -1e10] [t 1e10]"
        "</AxisRotInterpolator>";
    const std::string xml = doc_with("Loop=\"1\"", body, target);
    REQUIRE(lint(xml).empty());
    rt_test::Played played(xml);
    hsfanim::fuzz::play_and_check(*played.program);
    double largest = 0;
    for (double tick = 0; tick <= 2000; tick += 0.25) {
        played->seek(tick);
        const rt::TargetState& s = played->target(0);
        for (const float m : s.matrix.m) largest = std::max(largest, std::fabs(double{m}));
        for (const float v : {s.translation.x, s.translation.y, s.translation.z, s.scale.x, s.scale.y, s.scale.z}) {
            largest = std::max(largest, std::fabs(double{v}));
        }
    }
    CHECK(std::isfinite(largest));
    CHECK(largest > 1e10);  // the curves do overshoot the keys ...
    CHECK(largest < 4.8e23);  // ... within the bound
}

TEST_CASE("format limits: Program::open refuses values beyond the limits that another writer could store") {
    const std::string target = "<TargetObject Name=\"t\" Path=\"SPATH:MODEL/t\" Pivot=\"0 -9.5e9 0\" Scale=\"1 8.5e9 1\"/>";
    const std::string body = "<Timeline>0 10 20</Timeline>"
                             "<PosInterpolator>[t 0 0 0] [[t 9.5 -9.25 0] 7.5e9 1 0] [0 0 0]</PosInterpolator>";
    const std::vector<std::uint8_t> bytes = rt_test::compile(doc_with("", body, target));
    CHECK(open_error(bytes) == "opens");
    CHECK(open_error(patched(bytes, 7.5e9F, 1.25e10F)) == "interpolator 0 has a key value beyond 1e+10 in magnitude");
    CHECK(open_error(patched(bytes, 7.5e9F, 3e38F)) == "interpolator 0 has a key value beyond 1e+10 in magnitude");
    CHECK(open_error(patched(bytes, 9.5F, 10.5F)) == "interpolator 0 has a TCB parameter beyond 10 in magnitude");
    CHECK(open_error(patched(bytes, -9.25F, -1e30F)) == "interpolator 0 has a TCB parameter beyond 10 in magnitude");
    CHECK(open_error(patched(bytes, -9.5e9F, -2e10F)) == "target 0 has a pivot or scale beyond 1e+10 in magnitude");
    CHECK(open_error(patched(bytes, 8.5e9F, 1e11F)) == "target 0 has a pivot or scale beyond 1e+10 in magnitude");
    // At the limit exactly, it opens.
    CHECK(open_error(patched(bytes, 7.5e9F, rt::max_key_value)) == "opens");
    CHECK(open_error(patched(bytes, 9.5F, rt::max_tcb)) == "opens");
    CHECK(rt::key_value_in_range(-1e10F));
    CHECK(!rt::key_value_in_range(std::nextafter(1e10F, 2e10F)));
    CHECK(!rt::key_value_in_range(NAN));
    CHECK(!rt::tcb_in_range(-INFINITY));
}

TEST_CASE("format limits: quantized keys are bounded by their decoded range") {
    // Values at the limit quantize and open: the compiler keeps the decoded top within 1e10.
    const std::string body = "<Timeline>0 10 20 30</Timeline>"
                             "<PosInterpolator>[-1e10 1e10 0] [1e10 -1e10 3] [0.5 1e10 -1e10] [-1e10 0 1e10]"
                             "</PosInterpolator>";
    hsfanim::diag::DiagnosticSink sink;
    auto doc = hsfanim::model::load(doc_with("", body), "t.xml", hsfanim::model::LoadOptions{}, sink);
    REQUIRE(doc);
    REQUIRE(check::check(*doc, check::CheckOptions{}, sink));
    for (const unsigned bits : {1U, 3U, 8U, 16U}) {
        hsfanim::lower::LowerOptions options;
        options.quantize.enabled = true;
        options.quantize.bits = bits;
        options.quantize.even_if_larger = true;
        const auto out = hsfanim::lower::lower(*doc, check::resolve(*doc), options, sink);
        REQUIRE(out);
        rt::Error e;
        const auto program = rt::Program::open(out->data(), out->size(), &e);
        REQUIRE_MESSAGE(program, e.message);
        hsfanim::fuzz::play_and_check(*program);
        float key[rt::max_key_floats];
        for (std::uint32_t k = 0; k < 4; ++k) {
            REQUIRE(rt::key_value(*program, 0, k, key));
            for (std::uint32_t c = 0; c < 3; ++c) CHECK(rt::key_value_in_range(key[c]));
        }
    }
}

TEST_CASE("format limits: the fuzz_runtime input with huge TCB parameters is refused") {
    // Relative to the source root, where ctest runs every unit test (hsfanim_add_test).
    const std::filesystem::path input = "corpus/regress/fuzz_runtime/nonfinite-state-huge-tcb";
    std::ifstream in(input, std::ios::binary);
    REQUIRE(in);
    std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    // As the fuzz target does: taken as the FlatBuffer, and sealed.
    const std::size_t n = bytes.size();
    bytes.resize(n + rt::trailer_size);
    rt::write_trailer(bytes.data(), n, bytes.data() + n);
    CHECK(open_error(bytes) == "interpolator 0 has a TCB parameter beyond 10 in magnitude");
}

// In the player (runtime-min/src/channels.cpp, capture()): `*` on key 0
// starts from the target's state captured when the animation (re)starts,
// which is itself a sampled value, not a key; restarted while its TCB curve
// overshoots, the state grew by up to H / V (program.cpp) each time, here
// x197, and was -inf after 13 restarts, though every key and parameter is
// within the limits. capture() clamps what it takes to rt::max_key_value.
TEST_CASE("format limits: a '*' first key restarted while its curve overshoots stays finite") {
    const std::string body = "<Timeline>0 1000 1001</Timeline>"
                             "<PosInterpolator Modifiers=\"[t 1 0 0]\">* [[t -10 -10 10] 1e10 0 0] [0 0 0]"
                             "</PosInterpolator>";
    rt_test::Played played(doc_with("", body));
    for (int n = 0; n < 40; ++n) {
        played->advance_ticks(667);
        const rt::Vec3 v = played->target(0).translation;
        REQUIRE(std::isfinite(v.x));
        REQUIRE(std::fabs(v.x) <= 1.6e13);  // H, program.cpp's bound of one segment
        played->restart(0);
    }
}
