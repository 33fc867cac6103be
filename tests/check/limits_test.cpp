// The format's ranges (validator/include/hsfanim/check/limits.h) at their
// edges: the largest values lint accepts also lower. One past them is
// corpus/invalid/{TICK_RANGE,NUMBER_INVALID,KEY_QUAT_ZERO,AXIS_ZERO,
// DIRECTION_ZERO}/, where the corpus runner checks that lowering agrees.
#include "hsfanim/check/limits.h"

#include <doctest/doctest.h>

#include <string>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "lint_string.h"

namespace {

using hsfanim::check::zero_length;

constexpr double kTiny[4] = {1e-200, 0, 0, 1e-200};
constexpr double kSmall[4] = {1e-150, 0, 0, 0};
constexpr double kZero[3] = {0, -0.0, 0};
static_assert(zero_length(kZero, 3));
static_assert(zero_length(kTiny, 4));
static_assert(!zero_length(kSmall, 4));

}  // namespace

TEST_CASE("limits: the largest times, counts and weights and the shortest vectors lint accepts are lowered") {
    const std::string xml =
        "<Animdef TicksPerSecond=\"4294967295\" Delay=\"2147483647\">\n"
        "  <TargetObject Name=\"panel\" Path=\"SPATH:MODEL/panel\" Rotation=\"1e-150 0 0 0\">\n"
        "    <SubTarget Name=\"faces\" Type=\"FACES\" Indices=\"0 4294967295\"/>\n"
        "  </TargetObject>\n"
        "  <Animation Name=\"a\" Target=\"TOB:panel\" Loop=\"2147483647\" Delay=\"2147483647\"\n"
        "             CurrentTick=\"2147483647\">\n"
        "    <Timeline>0 2147483647</Timeline>\n"
        "    <TrailInterpolator Weight=\"-2147483648\">[0 0 0] [1 0 0]</TrailInterpolator>\n"
        "    <TrailInterpolator Weight=\"2147483647\">[0 0 0] [1 0 0]</TrailInterpolator>\n"
        "    <QuatRotInterpolator>[1e-150 0 0 0] [0 0 0 1]</QuatRotInterpolator>\n"
        "    <AxisRotInterpolator Modifiers=\"v 1e-150 0 0\">0 90</AxisRotInterpolator>\n"
        "    <PosInterpolator Direction=\"0 0 1e-150\">[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" AccelTime=\"2147483647\" DecelTime=\"0\">\n"
        "    <Timeline>0 2147483647</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\" Delay=\"2147483647\">\n"
        "    <Condition Target=\"SPATH:MODEL/b\" Event=\"ONLCLICK\"/>\n"
        "    <Action Target=\"ANIM:a\" Type=\"ACTIVATE\" Value=\"2147483647\" Delay=\"2147483647\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    const hsfanim::test::LintRun run = hsfanim::test::lint(xml);
    INFO(run.text);
    CHECK(run.errors == 0);

    hsfanim::diag::DiagnosticSink sink;
    const auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink);
    REQUIRE(doc.has_value());
    REQUIRE(hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink));
    const hsfanim::check::Resolved resolved = hsfanim::check::resolve(*doc);
    CHECK(hsfanim::lower::lower(*doc, resolved, hsfanim::lower::LowerOptions{}, sink).has_value());
    CHECK(sink.errors() == 0);
}
