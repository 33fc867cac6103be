// Reference rules R1-R4 (validator/src/check/rules_references.cpp).
#include <doctest/doctest.h>

#include <string>

#include "lint_string.h"

namespace {

using hsfanim::test::lint;
using hsfanim::test::lint_code;

}  // namespace

// ---- R1 prefixes -----------------------------------------------------------------------------

TEST_CASE("references: a near-miss prefix is corrected") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPTH:MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"spath:MODEL/b\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"c\" Target=\"XYZ:MODEL/c\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "TARGET_PREFIX") ==
          "t.xml:2:31: error: target 'SPTH:MODEL/a' has no known prefix; did you mean "
          "'SPATH:MODEL/a'? [TARGET_PREFIX]\n"
          "t.xml:6:31: error: target 'spath:MODEL/b' has no known prefix; did you mean "
          "'SPATH:MODEL/b'? [TARGET_PREFIX]\n"
          "t.xml:10:31: error: target 'XYZ:MODEL/c' has no known prefix [TARGET_PREFIX]\n");
}

TEST_CASE("references: a target without a colon is taken for a path or a bare name") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"MODEL/box/lid\"/>\n"
        "  <Animation Name=\"open\" Target=\"lid\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"lid\" Event=\"ONLCLICK\"/>\n"
        "    <Action Target=\"open\" Type=\"ACTIVATE\"/>\n"
        "    <Action Target=\"s\" Type=\"DEACTIVATE\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:34: error: target 'MODEL/box/lid' has no known prefix; write "
          "SPATH:MODEL/box/lid for a segment [TARGET_PREFIX]\n"
          "t.xml:3:34: error: target 'lid' has no known prefix; did you mean 'TOB:lid'? "
          "[TARGET_PREFIX]\n"
          "t.xml:8:24: error: target 'lid' has no known prefix; did you mean 'TOB:lid'? "
          "[TARGET_PREFIX]\n"
          "t.xml:9:21: error: target 'open' has no known prefix; did you mean 'ANIM:open'? "
          "[TARGET_PREFIX]\n"
          "t.xml:10:21: error: target 's' has no known prefix; did you mean 'SSR:s'? "
          "[TARGET_PREFIX]\n");
}

TEST_CASE("references: a prefix with nothing after it") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"TOB:  \" Event=\"ONLCLICK\"/>\n"
        "    <Action Target=\"ANIM:\" Type=\"ACTIVATE\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:31: error: target 'SPATH:' has an empty descriptor [TARGET_EMPTY]\n"
          "t.xml:7:24: error: target 'TOB:  ' has an empty descriptor [TARGET_EMPTY]\n"
          "t.xml:8:21: error: target 'ANIM:' has an empty descriptor [TARGET_EMPTY]\n");
}

TEST_CASE("references: TID and HKEY take integers") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"TID:seven\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"HKEY:12.5\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"c\" Target=\"HKEY:-4711\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"d\" Target=\"TID: 17\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:31: error: 'TID:seven' needs an integer after 'TID:' [TARGET_NOT_INTEGER]\n"
          "t.xml:6:31: error: 'HKEY:12.5' needs an integer after 'HKEY:' [TARGET_NOT_INTEGER]\n");
}

TEST_CASE("references: descriptors inside keys") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <SegSwitchInterpolator>\"SPATH:MODEL/f1\" \"MODEL/f2\"</SegSwitchInterpolator>\n"
        "    <AttSwitchInterpolator>\"\" \"SPATH:MODEL/styles/x\"</AttSwitchInterpolator>\n"
        "    <SegMoveInterpolator>\"TOB:nowhere\" \"SPATH:MODEL/b\"</SegMoveInterpolator>\n"
        "    <InstanceCreateInterpolator>\"SPATH:MODEL/c1$$SPAT:MODEL/bolt$$faces = red\" "
        "\"SPATH:MODEL/c2$$SPATH:MODEL/bolt$$faces = red\"</InstanceCreateInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"m\" Target=\"TID:3\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <VertexMorphInterpolator Name=\"v\">\"SPATH:0\" \"1\"</VertexMorphInterpolator>\n"
        "    <ColorMorphInterpolator Name=\"c\">\"SPATH:0\" [d "
        "\"TID:x\"]</ColorMorphInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:4:46: error: target 'MODEL/f2' has no known prefix; write SPATH:MODEL/f2 for a "
          "segment [TARGET_PREFIX]\n"
          "t.xml:6:27: error: no TargetObject named 'nowhere' [TOB_UNRESOLVED]\n"
          "t.xml:7:50: error: target 'SPAT:MODEL/bolt' has no known prefix; did you mean "
          "'SPATH:MODEL/bolt'? [TARGET_PREFIX]\n"
          "t.xml:11:50: error: target '1' has no known prefix; write SPATH:1 for a segment "
          "[TARGET_PREFIX]\n"
          "t.xml:12:52: error: 'TID:x' needs an integer after 'TID:' [TARGET_NOT_INTEGER]\n");
}

TEST_CASE("references: well-formed targets of every kind give no diagnostic") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"gear\" Path=\"SPATH:MODEL/gear\"/>\n"
        "  <Animation Name=\"a\" Target=\"SPATH: MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"TOB:gear\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"c\" Target=\"TID:17\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"d\" Target=\"HKEY:+4711\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"SSR:s\" Event=\"ONSENSORACTIVE\"/>\n"
        "    <Condition Target=\"TOB:gear\" Event=\"ONLCLICK\"/>\n"
        "    <Action Target=\"ANIM:a\" Type=\"ACTIVATE\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text == "");
}

TEST_CASE("references: blanks before the prefix are not skipped") {
    // HOOPS takes everything before the first ':' as the type, blanks included.
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\" SPATH:MODEL/box/lid\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:34: error: target ' SPATH:MODEL/box/lid' has no known prefix; did you mean "
          "'SPATH:MODEL/box/lid'? [TARGET_PREFIX]\n");
}

// ---- R2 resolution ---------------------------------------------------------------------------

TEST_CASE("references: TOB: names a TargetObject, wherever it is defined") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"TOB:lidd\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"TOB:lid\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"TOB:Lid\" Event=\"ONLCLICK\"/>\n"
        "    <Action Type=\"DOACTION\" Value=\"x\"/>\n"
        "  </Sensor>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/box/lid\"/>\n"
        "  <TargetObject Name=\"alias\" Path=\"TOB:box\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:31: error: no TargetObject named 'lidd'; did you mean 'lid'? [TOB_UNRESOLVED]\n"
          "t.xml:11:24: error: no TargetObject named 'Lid'; did you mean 'lid'? "
          "[TOB_UNRESOLVED]\n"
          "t.xml:15:36: error: no TargetObject named 'box' [TOB_UNRESOLVED]\n");
}

TEST_CASE("references: ANIM: resolves hierarchical names") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"door\" Target=\"SPATH:MODEL/door\">\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"ANIM:door/hinge\" Event=\"ONANIMFINISHED\"/>\n"
        "    <Action Target=\"ANIM:door/hnge\" Type=\"RESET\"/>\n"
        "    <Action Target=\"ANIM:hinge\" Type=\"RESET\"/>\n"
        "    <Action Target=\"ANIM:dor\" Type=\"RESTART\"/>\n"
        "    <Action Target=\"ANIM:door\" Type=\"RESTART\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:10:21: error: no animation named 'door/hnge'; did you mean 'door/hinge'? "
          "[ANIM_UNRESOLVED]\n"
          "t.xml:11:21: error: no animation named 'hinge'; did you mean 'door/hinge'? "
          "[ANIM_UNRESOLVED]\n"
          "t.xml:12:21: error: no animation named 'dor'; did you mean 'door'? "
          "[ANIM_UNRESOLVED]\n");
}

TEST_CASE("references: SSR: names a sensor") {
    const std::string xml =
        "<Animdef>\n"
        "  <Sensor Name=\"arm\">\n"
        "    <Condition Target=\"SPATH:MODEL/key\" Event=\"ONLCLICK\"/>\n"
        "    <Action Type=\"DOACTION\" Value=\"armed\"/>\n"
        "  </Sensor>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"SSR:armm\" Event=\"ONSENSORACTIVATED\"/>\n"
        "    <Action Target=\"SSR:disarm\" Type=\"DEACTIVATE\"/>\n"
        "    <Action Target=\"SSR:arm\" Type=\"DEACTIVATE\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:7:24: error: no sensor named 'armm'; did you mean 'arm'? [SSR_UNRESOLVED]\n"
          "t.xml:8:21: error: no sensor named 'disarm' [SSR_UNRESOLVED]\n");
}

TEST_CASE("references: an inherited target is judged once, where it is written") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"door\" Target=\"TOB:leaf\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <TargetObject Path=\"SPATH:MODEL/unnamed\">\n"
        "    <Animation Name=\"spin\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </TargetObject>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text == "t.xml:2:34: error: no TargetObject named 'leaf' [TOB_UNRESOLVED]\n");
}

// ---- R3 names --------------------------------------------------------------------------------

TEST_CASE("references: top-level animations share one namespace, TargetObjects included") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/lid\">\n"
        "    <Animation Name=\"open\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </TargetObject>\n"
        "  <Animation Name=\"open\" Target=\"SPATH:MODEL/door\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:8:20: error: animation name 'open' is already used [NAME_DUPLICATE]\n"
          "t.xml:3:22: note: first defined here\n");
}

TEST_CASE("references: nested names are unique among siblings only") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"door\" Target=\"SPATH:MODEL/door\">\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 -90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"lid\" Target=\"SPATH:MODEL/lid\">\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"hinge\" Target=\"SPATH:MODEL/hinge\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:7:22: error: animation name 'door/hinge' is already used [NAME_DUPLICATE]\n"
          "t.xml:3:22: note: first defined here\n");
}

TEST_CASE("references: children of unnamed animations land in the enclosing namespace") {
    // "ANIM:hinge" could mean either animation: the name is ambiguous.
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Target=\"SPATH:MODEL/door\">\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"hinge\" Target=\"SPATH:MODEL/hinge\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "NAME_DUPLICATE") ==
          "t.xml:8:20: error: animation name 'hinge' is already used [NAME_DUPLICATE]\n"
          "t.xml:3:22: note: first defined here\n");
}

TEST_CASE("references: an unnamed animation adds no level to the names below it") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"door\" Target=\"SPATH:MODEL/door\">\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "      <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "    <Animation>\n"
        "      <Animation Name=\"hinge\">\n"
        "        <Timeline>0 10</Timeline>\n"
        "        <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "      </Animation>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "NAME_DUPLICATE") ==
          "t.xml:8:24: error: animation name 'door/hinge' is already used [NAME_DUPLICATE]\n"
          "t.xml:3:22: note: first defined here\n");
}

TEST_CASE("references: sensor and TargetObject names are unique; unnamed ones never clash") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/lid\"/>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/lid2\"/>\n"
        "  <TargetObject Path=\"SPATH:MODEL/x\"/>\n"
        "  <TargetObject Path=\"SPATH:MODEL/y\"/>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"TOB:lid\" Event=\"ONLCLICK\"/>\n"
        "  </Sensor>\n"
        "  <Sensor Name=\"s\">\n"
        "    <Condition Target=\"TOB:lid\" Event=\"ONMOUSEENTER\"/>\n"
        "  </Sensor>\n"
        "  <Sensor>\n"
        "    <Condition Target=\"TOB:lid\" Event=\"ONMOUSELEAVE\"/>\n"
        "  </Sensor>\n"
        "  <Sensor Name=\"\">\n"
        "    <Condition Target=\"TOB:lid\" Event=\"ONMOUSELEAVE\"/>\n"
        "  </Sensor>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:3:23: error: TargetObject name 'lid' is already used [NAME_DUPLICATE]\n"
          "t.xml:2:23: note: first defined here\n"
          "t.xml:9:17: error: sensor name 's' is already used [NAME_DUPLICATE]\n"
          "t.xml:6:17: note: first defined here\n");
}

TEST_CASE("references: one alias per path") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/box/lid\"/>\n"
        "  <TargetObject Name=\"cover\" Path=\"SPATH: MODEL/box/lid\"/>\n"
        "  <TargetObject Path=\"SPATH:MODEL/box/lid\"/>\n"
        "  <TargetObject Name=\"box\" Path=\"SPATH:MODEL/box\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:3:36: error: TargetObject 'cover' has the same Path 'SPATH: MODEL/box/lid' as "
          "another [TARGET_OBJECT_DUPLICATE]\n"
          "t.xml:2:34: note: 'lid' has it here\n"
          "t.xml:4:23: error: TargetObject 'at line 4' has the same Path 'SPATH:MODEL/box/lid' as "
          "another [TARGET_OBJECT_DUPLICATE]\n"
          "t.xml:2:34: note: 'lid' has it here\n");
}

// ---- R4 animation targets are objects --------------------------------------------------------

TEST_CASE("references: an Animation's Target and a TargetObject's Path are objects") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"t\" Path=\"SSR:s\"/>\n"
        "  <Animation Name=\"a\" Target=\"ANIM:b\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:32: error: a TargetObject's Path needs an object (SPATH:, TOB:, TID: or HKEY:), "
          "not 'SSR:s' [TARGET_KIND]\n"
          "t.xml:3:31: error: an Animation's Target needs an object (SPATH:, TOB:, TID: or HKEY:), "
          "not 'ANIM:b' [TARGET_KIND]\n");
}
