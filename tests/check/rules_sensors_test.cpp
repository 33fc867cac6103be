// Sensor rules E1-E4 (validator/src/check/rules_sensors.cpp).
#include <doctest/doctest.h>

#include <string>

#include "lint_string.h"

namespace {

using hsfanim::test::lint;
using hsfanim::test::lint_code;

// An animation "fan" (lines 2-5) and a TargetObject "knob" (line 6) to aim at;
// sensors follow from line 7.
const std::string kHead =
    "<Animdef>\n"
    "  <Animation Name=\"fan\" Target=\"SPATH:MODEL/fan\" Active=\"0\">\n"
    "    <Timeline>0 10</Timeline>\n"
    "    <AxisRotInterpolator>0 360</AxisRotInterpolator>\n"
    "  </Animation>\n"
    "  <TargetObject Name=\"knob\" Path=\"SPATH:MODEL/knob\"/>\n";

std::string doc(const std::string& sensors) { return kHead + sensors + "</Animdef>\n"; }

}  // namespace

// ---- E1 events -------------------------------------------------------------------------------

TEST_CASE("sensors: every known event with a target of its kind gives no diagnostic") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONLCLICK\" IdleOnly=\"1\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMRUNNING\" Invert=\"1\"/>\n"
            "    <Condition Target=\"SSR:b\" Event=\"ONSENSORACTIVE\" Invert=\"0\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\" Value=\"5\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"b\">\n"
            "    <Condition Target=\"SPATH:MODEL/knob\" Event=\"ONMOUSEENTER\"/>\n"
            "    <Action Target=\"SSR:a\" Type=\"DEACTIVATE\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"c\">\n"
            "    <Condition Target=\"HKEY:-12\" Event=\"ONMOUSELEAVE\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"RESET\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"d\">\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMFINISHED\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"RESTART\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"e\">\n"
            "    <Condition Target=\"SSR:d\" Event=\"ONSENSORACTIVATED\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"CONTINUE\"/>\n"
            "    <Action Type=\"INFOTEXT\" Value=\"hello\"/>\n"
            "    <Action Target=\"TID:4\" Type=\"INFOTEXT\" Value=\"over here\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"f\">\n"
            "    <Condition Event=\"ONSENSORACTION\" Value=\"ping\"/>\n"
            "    <Action Type=\"LOADFILE\" Value=\"file:a.hsf,segment:a\"/>\n"
            "    <Action Type=\"LOADURL\" Value=\"https://example.com/\"/>\n"
            "    <Action Type=\"DOACTION\" Value=\"pong\"/>\n"
            "    <Action Target=\"SPATH:MODEL/knob\" Type=\"DOACTION\" Value=\"pong\"/>\n"
            "    <Action Type=\"$beep\" Value=\"3\"/>\n"
            "    <Action Target=\"whatever\" Type=\"$custom\"/>\n"
            "  </Sensor>\n");
    CHECK(lint_code(xml, "EVENT_UNKNOWN") == "");
    // A user-defined action type gives its Target a meaning of its own.
    CHECK(lint(xml).text == "");
}

TEST_CASE("sensors: unknown events, with suggestions") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"onlclick\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMFINSHED\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONDOUBLECLICK\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"\"/>\n"
            "    <Condition Target=\"TOB:knob\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n");
    CHECK(lint(xml).text ==
          "t.xml:8:41: error: unknown event 'onlclick'; did you mean 'ONLCLICK'? [EVENT_UNKNOWN]\n"
          "t.xml:9:41: error: unknown event 'ONANIMFINSHED'; did you mean 'ONANIMFINISHED'? "
          "[EVENT_UNKNOWN]\n"
          "t.xml:10:41: error: unknown event 'ONDOUBLECLICK' [EVENT_UNKNOWN]\n"
          "t.xml:11:41: error: unknown event '' [EVENT_UNKNOWN]\n"
          "t.xml:12:5: error: unknown event '' [EVENT_UNKNOWN]\n");
}

TEST_CASE("sensors: accepted alternative spellings are noted and then read as the event") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONCLICK\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANINIMRUNNING\" Invert=\"1\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONMOUSEENTER\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n");
    CHECK(lint(xml).text ==
          "t.xml:8:41: note: event 'ONCLICK' is read as 'ONLCLICK' [EVENT_ALIAS]\n"
          "t.xml:9:41: note: event 'ONANINIMRUNNING' is read as 'ONANIMRUNNING' [EVENT_ALIAS]\n"
          "t.xml:10:41: warning: sensor 'a' has two edge conditions ('ONCLICK' and "
          "'ONMOUSEENTER'), which never hold at once [SENSOR_TWO_EDGES]\n"
          "t.xml:8:41: note: first edge condition here\n");
}

// ---- E2 Invert and IdleOnly ------------------------------------------------------------------

TEST_CASE("sensors: Invert on an edge event has no effect") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONLCLICK\" Invert=\"1\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMRUNNING\" Invert=\"1\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"b\">\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMFINISHED\" Invert=\"1\"/>\n"
            "    <Condition Target=\"SSR:a\" Event=\"ONSENSORACTIVE\" Invert=\"1\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"c\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONCLICK\" Invert=\"1\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONMOUSELEAVE\" Invert=\"0\"/>\n"
            "  </Sensor>\n");
    CHECK(lint_code(xml, "INVERT_ON_EDGE") ==
          "t.xml:8:59: warning: Invert has no effect on the edge event 'ONLCLICK' "
          "[INVERT_ON_EDGE]\n"
          "t.xml:13:65: warning: Invert has no effect on the edge event 'ONANIMFINISHED' "
          "[INVERT_ON_EDGE]\n"
          "t.xml:18:58: warning: Invert has no effect on the edge event 'ONCLICK' "
          "[INVERT_ON_EDGE]\n");
}

TEST_CASE("sensors: IdleOnly needs an object target") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMFINISHED\" IdleOnly=\"1\"/>\n"
            "    <Condition Target=\"SSR:a\" Event=\"ONSENSORACTIVE\" IdleOnly=\"1\"/>\n"
            "    <Condition Target=\"SSR:a\" Event=\"ONSENSORACTIVE\" IdleOnly=\"0\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONMOUSEENTER\" IdleOnly=\"1\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n"
            "  <Sensor Name=\"b\">\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONLCLICK\" IdleOnly=\"1\"/>\n"
            "    <Condition Event=\"ONSENSORACTION\" Value=\"x\" IdleOnly=\"1\"/>\n"
            "    <Condition Target=\"BAD:fan\" Event=\"ONSENSORACTION\" IdleOnly=\"1\"/>\n"
            "  </Sensor>\n");
    // One mistake, one diagnostic: ONLCLICK on an animation is TARGET_KIND's.
    CHECK(lint_code(xml, "IDLE_ONLY_TARGET") ==
          "t.xml:8:67: warning: IdleOnly has no effect on 'ANIM:fan', which is not an object "
          "[IDLE_ONLY_TARGET]\n"
          "t.xml:9:64: warning: IdleOnly has no effect on 'SSR:a', which is not an object "
          "[IDLE_ONLY_TARGET]\n");
}

// ---- E3 target kinds, action types, values ---------------------------------------------------

TEST_CASE("sensors: each event needs its kind of target") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONLCLICK\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONANIMRUNNING\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONSENSORACTIVE\"/>\n"
            "    <Condition Event=\"ONMOUSEENTER\"/>\n"
            "    <Condition Target=\"\" Event=\"ONANIMFINISHED\"/>\n"
            "    <Condition Target=\"SPTH:MODEL/x\" Event=\"ONSENSORACTIVATED\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n");
    CHECK(lint_code(xml, "TARGET_KIND") ==
          "t.xml:8:24: error: ONLCLICK needs an object (SPATH:, TOB:, TID: or HKEY:), not "
          "'ANIM:fan' [TARGET_KIND]\n"
          "t.xml:9:24: error: ONANIMRUNNING needs an animation (ANIM:), not 'TOB:knob' "
          "[TARGET_KIND]\n"
          "t.xml:10:24: error: ONSENSORACTIVE needs a sensor (SSR:), not 'ANIM:fan' "
          "[TARGET_KIND]\n"
          "t.xml:11:5: error: ONMOUSEENTER needs an object (SPATH:, TOB:, TID: or HKEY:) as its "
          "Target [TARGET_KIND]\n"
          "t.xml:12:24: error: ONANIMFINISHED needs an animation (ANIM:) as its Target "
          "[TARGET_KIND]\n");
}

TEST_CASE("sensors: each action type needs its kind of target") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONLCLICK\"/>\n"
            "    <Action Target=\"TOB:knob\" Type=\"ACTIVATE\"/>\n"
            "    <Action Type=\"DEACTIVATE\"/>\n"
            "    <Action Target=\"SSR:a\" Type=\"RESET\"/>\n"
            "    <Action Target=\"SSR:a\" Type=\"RESTART\"/>\n"
            "    <Action Target=\"SSR:a\" Type=\"CONTINUE\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"INFOTEXT\" Value=\"x\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"LOADURL\" Value=\"https://example.com/\"/>\n"
            "  </Sensor>\n");
    CHECK(lint_code(xml, "TARGET_KIND") ==
          "t.xml:9:21: error: ACTIVATE needs an animation (ANIM:) or a sensor (SSR:), not "
          "'TOB:knob' [TARGET_KIND]\n"
          "t.xml:10:5: error: DEACTIVATE needs an animation (ANIM:) or a sensor (SSR:) as its "
          "Target [TARGET_KIND]\n"
          "t.xml:11:21: error: RESET needs an animation (ANIM:), not 'SSR:a' [TARGET_KIND]\n"
          "t.xml:12:21: error: RESTART needs an animation (ANIM:), not 'SSR:a' [TARGET_KIND]\n"
          "t.xml:13:21: error: CONTINUE needs an animation (ANIM:), not 'SSR:a' [TARGET_KIND]\n"
          "t.xml:14:21: error: INFOTEXT needs an object (SPATH:, TOB:, TID: or HKEY:) or no "
          "target, not 'ANIM:fan' [TARGET_KIND]\n");
}

TEST_CASE("sensors: unknown action types are noted; user-defined ones are not") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONLCLICK\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"activate\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"RESATRT\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"PLAY_SOUND\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"\"/>\n"
            "    <Action Target=\"ANIM:fan\"/>\n"
            "    <Action Type=\"$PLAY_SOUND\" Value=\"bell.wav\"/>\n"
            "  </Sensor>\n");
    CHECK(lint(xml).text ==
          "t.xml:9:37: note: unknown action type 'activate' is ignored by players; did you mean "
          "'ACTIVATE'? [ACTION_UNKNOWN]\n"
          "t.xml:10:37: note: unknown action type 'RESATRT' is ignored by players; did you mean "
          "'RESTART'? [ACTION_UNKNOWN]\n"
          "t.xml:11:37: note: unknown action type 'PLAY_SOUND' is ignored by players "
          "[ACTION_UNKNOWN]\n"
          "t.xml:12:37: note: unknown action type '' is ignored by players [ACTION_UNKNOWN]\n"
          "t.xml:13:5: note: unknown action type '' is ignored by players [ACTION_UNKNOWN]\n");
}

TEST_CASE("sensors: ACTIVATE's Value is a delay in ticks") {
    const std::string xml =
        doc("  <Sensor Name=\"a\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONLCLICK\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\" Value=\"soon\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\" Value=\"2.5\"/>\n"
            "    <Action Target=\"SSR:a\" Type=\"ACTIVATE\" Value=\"-3\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"CONTINUE\" Value=\"x\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\" Value=\" 10 \"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\" Value=\"\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\" Value=\"0\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"DEACTIVATE\" Value=\"now\"/>\n"
            "  </Sensor>\n");
    CHECK(lint(xml).text ==
          "t.xml:9:54: error: ACTIVATE Value 'soon' must be a delay in ticks (an integer >= 0) "
          "[VALUE_NOT_NUMBER]\n"
          "t.xml:10:54: error: ACTIVATE Value '2.5' must be a delay in ticks (an integer >= 0) "
          "[VALUE_NOT_NUMBER]\n"
          "t.xml:11:51: error: ACTIVATE Value '-3' must be a delay in ticks (an integer >= 0) "
          "[VALUE_NOT_NUMBER]\n"
          "t.xml:12:54: error: CONTINUE Value 'x' must be a delay in ticks (an integer >= 0) "
          "[VALUE_NOT_NUMBER]\n");
}

// ---- E4 sensors that can fire ----------------------------------------------------------------

TEST_CASE("sensors: a sensor without a Condition never fires") {
    const std::string xml =
        doc("  <Sensor Name=\"lonely\">\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n"
            "  <Sensor/>\n"
            "  <Sensor Name=\"ok\">\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMRUNNING\"/>\n"
            "  </Sensor>\n");
    CHECK(lint(xml).text ==
          "t.xml:7:3: warning: sensor 'lonely' has no Condition and can never fire "
          "[SENSOR_NO_CONDITION]\n"
          "t.xml:10:3: warning: sensor at line 10 has no Condition and can never fire "
          "[SENSOR_NO_CONDITION]\n");
}

TEST_CASE("sensors: two edge conditions never hold at once") {
    const std::string xml =
        doc("  <Sensor Name=\"both\">\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONLCLICK\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMRUNNING\"/>\n"
            "    <Condition Target=\"ANIM:fan\" Event=\"ONANIMFINISHED\"/>\n"
            "    <Condition Target=\"SSR:both\" Event=\"ONSENSORACTIVE\"/>\n"
            "    <Condition Event=\"ONSENSORACTION\" Value=\"go\"/>\n"
            "    <Condition Target=\"TOB:knob\" Event=\"ONKLICK\"/>\n"
            "    <Action Target=\"ANIM:fan\" Type=\"ACTIVATE\"/>\n"
            "  </Sensor>\n");
    CHECK(lint_code(xml, "SENSOR_TWO_EDGES") ==
          "t.xml:10:41: warning: sensor 'both' has two edge conditions ('ONLCLICK' and "
          "'ONANIMFINISHED'), which never hold at once [SENSOR_TWO_EDGES]\n"
          "t.xml:8:41: note: first edge condition here\n"
          "t.xml:12:23: warning: sensor 'both' has two edge conditions ('ONLCLICK' and "
          "'ONSENSORACTION'), which never hold at once [SENSOR_TWO_EDGES]\n"
          "t.xml:8:41: note: first edge condition here\n");
}
