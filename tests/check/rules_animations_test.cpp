// Animation rules A1-A5 (validator/src/check/rules_animations.cpp).
#include <doctest/doctest.h>

#include <string>

#include "lint_string.h"

namespace {

using hsfanim::test::lint_code;

}  // namespace

// ---- A1 targets -------------------------------------------------------------------------

TEST_CASE("animations: interpolators need a target") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"lost\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation>\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <ScaleInterpolator>[1 1 1] [2 2 2]</ScaleInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ANIMATION_NO_TARGET") ==
          "t.xml:2:3: error: animation 'lost' has interpolators but no Target "
          "[ANIMATION_NO_TARGET]\n"
          "t.xml:6:3: error: animation at line 6 has interpolators but no Target "
          "[ANIMATION_NO_TARGET]\n");
}

TEST_CASE("animations: a target may be inherited from the parent or the enclosing TargetObject") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/box/lid\">\n"
        "    <Animation Name=\"open\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </TargetObject>\n"
        "  <Animation Name=\"door\" Target=\"SPATH:MODEL/door\">\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"group\">\n"
        "    <Animation Name=\"inner\" Target=\"SPATH:MODEL/inner\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ANIMATION_NO_TARGET") == "");
}

TEST_CASE("animations: segment switches and instance creation need no target") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"flipbook\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <SegSwitchInterpolator>\"SPATH:MODEL/f1\" \"SPATH:MODEL/f2\"</SegSwitchInterpolator>\n"
        "    <InstanceCreateInterpolator>\"SPATH:MODEL/c$$SPATH:MODEL/lib$$\""
        "</InstanceCreateInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"styles\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AttSwitchInterpolator>\"SPATH:MODEL/s1\" \"SPATH:MODEL/s2\"</AttSwitchInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ANIMATION_NO_TARGET") ==
          "t.xml:7:3: error: animation 'styles' has interpolators but no Target "
          "[ANIMATION_NO_TARGET]\n");
}

TEST_CASE("animations: an instance plays its source's interpolators on its own target") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"swing\" Target=\"SPATH:MODEL/gate1\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 60</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"swing2\" InstanceOf=\"swing\"/>\n"
        "  <Animation Name=\"swing3\" Target=\"SPATH:MODEL/gate3\" InstanceOf=\"swing\"/>\n"
        "  <Animation Name=\"swing4\" InstanceOf=\"nowhere\"/>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ANIMATION_NO_TARGET") ==
          "t.xml:6:3: error: animation 'swing2' has interpolators but no Target "
          "[ANIMATION_NO_TARGET]\n");
}

// ---- A2 loops ---------------------------------------------------------------------------

TEST_CASE("animations: a looping animation needs a length") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" Loop=\"1\">\n"
        "    <Timeline>0</Timeline>\n"
        "    <PosInterpolator>[0 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" RLoop=\"1\">\n"
        "    <Timeline>0</Timeline>\n"
        "    <PosInterpolator>[0 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"once\" Target=\"SPATH:MODEL/c\" Loop=\"0\">\n"
        "    <Timeline>0</Timeline>\n"
        "    <PosInterpolator>[0 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"late\" Target=\"SPATH:MODEL/d\" Loop=\"3\">\n"
        "    <Timeline>5</Timeline>\n"
        "    <PosInterpolator>[0 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "LOOP_ZERO_LENGTH") ==
          "t.xml:2:3: error: animation 'a' loops but its Timeline ends at tick 0 "
          "[LOOP_ZERO_LENGTH]\n"
          "t.xml:6:3: error: animation 'b' loops but its Timeline ends at tick 0 "
          "[LOOP_ZERO_LENGTH]\n");
}

TEST_CASE("animations: an inherited loop points at where it is set") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"p\" Target=\"SPATH:MODEL/p\" Loop=\"1\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    <Animation Name=\"c\">\n"
        "      <Timeline>0</Timeline>\n"
        "      <PosInterpolator>[0 0 0]</PosInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"i\" Target=\"SPATH:MODEL/i\" InstanceOf=\"p/c\" Loop=\"2\"/>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "LOOP_ZERO_LENGTH") ==
          "t.xml:5:5: error: animation 'p/c' loops but its Timeline ends at tick 0 "
          "[LOOP_ZERO_LENGTH]\n"
          "t.xml:2:52: note: Loop is inherited from here\n"
          "t.xml:10:3: error: animation 'i' loops but its Timeline ends at tick 0 "
          "[LOOP_ZERO_LENGTH]\n"
          "t.xml:6:7: note: the Timeline it plays is here\n");
}

// ---- A3 negative times ------------------------------------------------------------------

TEST_CASE("animations: times and counts are not negative") {
    const std::string xml =
        "<Animdef Delay=\"-1\">\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" Delay=\"-2\" AccelTime=\"-3\""
        " DecelTime=\"-4\" CurrentTick=\"-5\" Loop=\"-6\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    <Animation Name=\"child\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\" Delay=\"-7\">\n"
        "    <Condition Target=\"SPATH:MODEL/a\" Event=\"ONLCLICK\"/>\n"
        "    <Action Target=\"ANIM:a\" Type=\"ACTIVATE\" Delay=\"-8\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "TIME_NEGATIVE") ==
          "t.xml:1:17: error: Delay is -1; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:2:53: error: Delay is -2; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:2:68: error: AccelTime is -3; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:2:83: error: DecelTime is -4; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:2:100: error: CurrentTick is -5; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:2:110: error: Loop is -6; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:10:27: error: Delay is -7; it cannot be negative [TIME_NEGATIVE]\n"
          "t.xml:12:52: error: Delay is -8; it cannot be negative [TIME_NEGATIVE]\n");
    // A negative Loop is not also a loop.
    CHECK(lint_code(xml, "LOOP_ZERO_LENGTH") == "");
}

TEST_CASE("animations: zero times are fine") {
    const std::string xml =
        "<Animdef Delay=\"0\">\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" Delay=\"0\" AccelTime=\"0\""
        " DecelTime=\"0\" CurrentTick=\"0\" Loop=\"0\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "TIME_NEGATIVE") == "");
}

// ---- A4 acceleration and deceleration ---------------------------------------------------

TEST_CASE("animations: AccelTime and DecelTime fit within the animation") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" AccelTime=\"6\" DecelTime=\"5\">\n"
        "    <Timeline>10 20</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" DecelTime=\"5\" AccelTime=\"6\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"exact\" Target=\"SPATH:MODEL/c\" AccelTime=\"5\" DecelTime=\"5\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"d\" Target=\"SPATH:MODEL/d\" AccelTime=\"12\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ACCEL_DECEL_TOO_LONG") ==
          "t.xml:2:71: error: AccelTime 6 plus DecelTime 5 is longer than the animation (10 ticks) "
          "[ACCEL_DECEL_TOO_LONG]\n"
          "t.xml:6:71: error: AccelTime 6 plus DecelTime 5 is longer than the animation (10 ticks) "
          "[ACCEL_DECEL_TOO_LONG]\n"
          "t.xml:14:57: error: AccelTime 12 plus DecelTime 0 is longer than the animation "
          "(10 ticks) [ACCEL_DECEL_TOO_LONG]\n");
}

TEST_CASE("animations: inherited AccelTime and DecelTime are judged against each timeline") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"p\" Target=\"SPATH:MODEL/p\" AccelTime=\"4\" DecelTime=\"4\">\n"
        "    <Timeline>0 20</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    <Animation Name=\"short\">\n"
        "      <Timeline>0 5</Timeline>\n"
        "      <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    </Animation>\n"
        "    <Animation Name=\"mixed\" DecelTime=\"7\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ACCEL_DECEL_TOO_LONG") ==
          "t.xml:5:5: error: AccelTime 4 plus DecelTime 4 is longer than the animation (5 ticks) "
          "[ACCEL_DECEL_TOO_LONG]\n"
          "t.xml:2:57: note: AccelTime is inherited from here\n"
          "t.xml:2:71: note: DecelTime is inherited from here\n"
          "t.xml:9:40: error: AccelTime 4 plus DecelTime 7 is longer than the animation (10 ticks) "
          "[ACCEL_DECEL_TOO_LONG]\n"
          "t.xml:2:57: note: AccelTime is inherited from here\n");
}

// ---- A5 TicksPerSecond and CurrentTick --------------------------------------------------

TEST_CASE("animations: TicksPerSecond is positive") {
    CHECK(lint_code("<Animdef TicksPerSecond=\"0\"/>\n", "TICKS_PER_SECOND") ==
          "t.xml:1:26: error: TicksPerSecond is 0; it must be positive [TICKS_PER_SECOND]\n");
    CHECK(lint_code("<Animdef TicksPerSecond=\"-10\"/>\n", "TICKS_PER_SECOND") ==
          "t.xml:1:26: error: TicksPerSecond is -10; it must be positive [TICKS_PER_SECOND]\n");
    CHECK(lint_code("<Animdef TicksPerSecond=\"1\"/>\n", "TICKS_PER_SECOND") == "");
    CHECK(lint_code("<Animdef/>\n", "TICKS_PER_SECOND") == "");
}

TEST_CASE("animations: CurrentTick lies within a non-looping timeline") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" CurrentTick=\"30\">\n"
        "    <Timeline>0 20</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    <Animation Name=\"c\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"end\" Target=\"SPATH:MODEL/b\" CurrentTick=\"20\">\n"
        "    <Timeline>0 20</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"loop\" Target=\"SPATH:MODEL/c\" CurrentTick=\"30\" Loop=\"1\">\n"
        "    <Timeline>0 20</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"inst\" Target=\"SPATH:MODEL/d\" InstanceOf=\"end\" "
        "CurrentTick=\"30\"/>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "CURRENT_TICK_RANGE") ==
          "t.xml:2:59: warning: CurrentTick 30 is past the last tick 20 [CURRENT_TICK_RANGE]\n"
          "t.xml:5:5: warning: CurrentTick 30 is past the last tick 10 [CURRENT_TICK_RANGE]\n"
          "t.xml:2:59: note: CurrentTick is inherited from here\n");
}

TEST_CASE("animations: AccelTime and DecelTime are not judged on broken or huge timelines") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" AccelTime=\"1\">\n"
        "    <Timeline>10 5</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\">\n"
        "    <Timeline>-9000000000000000000 9000000000000000000</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" AccelTime=\"9000000000000000000\""
        " DecelTime=\"9000000000000000000\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "ACCEL_DECEL_TOO_LONG") ==
          "t.xml:10:89: error: AccelTime 9000000000000000000 plus DecelTime 9000000000000000000 "
          "is longer than the animation (10 ticks) [ACCEL_DECEL_TOO_LONG]\n");
}
