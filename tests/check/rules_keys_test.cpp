// Key rules K1-K4 (validator/src/check/rules_keys.cpp).
#include <doctest/doctest.h>

#include <string>
#include <string_view>

#include "lint_string.h"

namespace {

using hsfanim::test::lint;
using hsfanim::test::lint_code;
using hsfanim::test::one_animation;

}  // namespace

// ---- K1 arity ---------------------------------------------------------------------------

TEST_CASE("keys: a position needs 3 numbers") {
    CHECK(lint_code(one_animation("<PosInterpolator Name=\"p\">[1 2] [1 2 3]</PosInterpolator>"),
                    "KEY_ARITY") ==
          "t.xml:4:31: error: PosInterpolator 'p' key has 2 numbers; expected 3 (x y z) "
          "[KEY_ARITY]\n");
    CHECK(
        lint_code(one_animation("<TrailInterpolator>[1 2 3] [5]</TrailInterpolator>"), "KEY_ARITY") ==
        "t.xml:4:32: error: TrailInterpolator key has 1 number; expected 3 (x y z) [KEY_ARITY]\n");
}

TEST_CASE("keys: scale and colour need 3 numbers, a quaternion 4, a matrix 16") {
    CHECK(
        lint_code(one_animation("<ScaleInterpolator>[1 1 1] [1 1 1 1]</ScaleInterpolator>"), "KEY_ARITY") ==
        "t.xml:4:32: error: ScaleInterpolator key has 4 numbers; expected 3 (sx sy sz) "
        "[KEY_ARITY]\n");
    CHECK(lint_code(one_animation("<ColorInterpolator>[b] [1 1 1]</ColorInterpolator>"), "KEY_ARITY") ==
          "t.xml:4:24: error: ColorInterpolator key has 0 numbers; expected 3 (r g b) "
          "[KEY_ARITY]\n");
    CHECK(lint_code(one_animation("<QuatRotInterpolator>[0 0 0 1] [l 0 0 1]</QuatRotInterpolator>"),
                    "KEY_ARITY") ==
          "t.xml:4:36: error: QuatRotInterpolator key has 3 numbers; expected 4 (x y z w) "
          "[KEY_ARITY]\n");
    CHECK(lint_code(one_animation("<MatrixInterpolator>[1 0 0 0 0 1 0 0 0 0 1 0 0 0 0]</MatrixInterpolator>",
                         "<Timeline>0</Timeline>"),
                    "KEY_ARITY") ==
          "t.xml:4:25: error: MatrixInterpolator key has 15 numbers; expected 16 [KEY_ARITY]\n");
}

TEST_CASE("keys: an axis rotation is one angle, bare or bracketed") {
    CHECK(lint_code(one_animation("<AxisRotInterpolator>0 [90 0]</AxisRotInterpolator>"), "KEY_ARITY") ==
          "t.xml:4:28: error: AxisRotInterpolator key has 2 numbers; expected 1 angle in degrees "
          "[KEY_ARITY]\n");
    CHECK(lint_code(one_animation("<AxisRotInterpolator>0 [90]</AxisRotInterpolator>"), "KEY_ARITY") == "");
}

TEST_CASE("keys: a word where numbers belong is a string, not nothing") {
    CHECK(lint_code(one_animation("<PosInterpolator>[0 0 0] up</PosInterpolator>"), "KEY_ARITY") ==
          "t.xml:4:30: error: PosInterpolator key has 0 numbers and a string; expected 3 (x y z) "
          "[KEY_ARITY]\n");
    CHECK(lint_code(one_animation("<ScaleInterpolator>[1 1 1] [1 1 1 \"big\"]</ScaleInterpolator>"),
                    "KEY_ARITY") ==
          "t.xml:4:32: error: ScaleInterpolator key has 3 numbers and a string; expected 3 "
          "(sx sy sz) [KEY_ARITY]\n");
}

TEST_CASE("keys: '*' keys may be empty on positions, trails and quaternions only") {
    CHECK(lint_code(one_animation("<PosInterpolator>* [1 2 3]</PosInterpolator>"), "KEY_ARITY") == "");
    CHECK(lint_code(one_animation("<TrailInterpolator>[*] [1 2 3]</TrailInterpolator>"), "KEY_ARITY") == "");
    CHECK(lint_code(one_animation("<QuatRotInterpolator>* [0 0 0 1]</QuatRotInterpolator>"), "KEY_ARITY") ==
          "");
    CHECK(lint_code(one_animation("<PosInterpolator>[* 1 2 3] [1 2 3]</PosInterpolator>"), "KEY_ARITY") ==
          "");
    CHECK(lint_code(one_animation("<PosInterpolator>[* 1 2] [1 2 3]</PosInterpolator>"), "KEY_ARITY") ==
          "t.xml:4:22: error: PosInterpolator key has 2 numbers; expected 3 (x y z), or none "
          "after '*' [KEY_ARITY]\n");
    CHECK(lint_code(one_animation("<ScaleInterpolator>* [1 1 1]</ScaleInterpolator>"), "KEY_ARITY") ==
          "t.xml:4:24: error: ScaleInterpolator key has 0 numbers; expected 3 (sx sy sz) "
          "[KEY_ARITY]\n");
}

TEST_CASE("keys: switches, moves, morphs and instance creation take a string") {
    CHECK(lint_code(one_animation("<SegSwitchInterpolator Name=\"f\">\"SPATH:MODEL/f1\" 2"
                         "</SegSwitchInterpolator>"),
                    "KEY_STRING_EXPECTED") ==
          "t.xml:4:54: error: SegSwitchInterpolator 'f' key must be a string, found '2' "
          "[KEY_STRING_EXPECTED]\n");
    // [d 2] reads 2 as 0 in HOOPS (reference §4.9); the id must be quoted.
    CHECK(lint_code(one_animation("<VertexMorphInterpolator>\"SPATH:0\" [d 2]</VertexMorphInterpolator>"),
                    "KEY_STRING_EXPECTED") ==
          "t.xml:4:40: error: VertexMorphInterpolator key must be a string, found '[d 2]' "
          "[KEY_STRING_EXPECTED]\n");
    CHECK(lint_code(one_animation("<AttSwitchInterpolator>\"SPATH:MODEL/s\" [\"SPATH:MODEL/t\" 1]"
                         "</AttSwitchInterpolator>"),
                    "KEY_STRING_EXPECTED") ==
          "t.xml:4:44: error: AttSwitchInterpolator key must be a string, found "
          "'[\"SPATH:MODEL/t\" 1]' [KEY_STRING_EXPECTED]\n");
    // The item is quoted as written, on one line.
    CHECK(
        lint_code(one_animation("<SegMoveInterpolator>[1\n      2] \"SPATH:MODEL/b\"</SegMoveInterpolator>"),
                  "KEY_STRING_EXPECTED") ==
        "t.xml:4:26: error: SegMoveInterpolator key must be a string, found '[1 2]' "
        "[KEY_STRING_EXPECTED]\n");
    CHECK(lint_code(one_animation("<ColorMorphInterpolator>\"SPATH:0\" [d \"SPATH:1\"]"
                         "</ColorMorphInterpolator>"),
                    "KEY_STRING_EXPECTED") == "");
}

// ---- K2 values --------------------------------------------------------------------------

TEST_CASE("keys: quaternions are unit length") {
    CHECK(lint_code(one_animation("<QuatRotInterpolator>[0 0 0 1] [0 0 0 0]</QuatRotInterpolator>"),
                    "KEY_QUAT_ZERO") ==
          "t.xml:4:36: error: quaternion has zero length [KEY_QUAT_ZERO]\n");
    CHECK(lint_code(one_animation("<QuatRotInterpolator>[1 1 0 0] [0 0 0 1]</QuatRotInterpolator>"),
                    "KEY_QUAT_NOT_UNIT") ==
          "t.xml:4:26: warning: quaternion has length 1.414; it is normalised when compiled "
          "[KEY_QUAT_NOT_UNIT]\n");
    // HOOPS writes six decimals; a length within 0.01 of 1 is fine.
    CHECK(lint_code(one_animation("<QuatRotInterpolator>[0.707107 0 0 0.707107] [0 0 0 1.009]"
                         "</QuatRotInterpolator>"),
                    "KEY_QUAT_NOT_UNIT") == "");
    // Values are only judged on keys of the right arity.
    CHECK(lint_code(one_animation("<QuatRotInterpolator>[0 0 0] [0 0 0 1]</QuatRotInterpolator>"),
                    "KEY_QUAT_ZERO") == "");
}

TEST_CASE("keys: a TargetObject's Rotation is a unit quaternion too") {
    const std::string xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/lid\" Rotation=\"0 0 0.5 0.5\"/>\n"
        "  <TargetObject Name=\"box\" Path=\"SPATH:MODEL/box\" Rotation=\"0 0 0 0\"/>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "KEY_QUAT_NOT_UNIT") ==
          "t.xml:2:61: warning: quaternion has length 0.7071; it is normalised when compiled "
          "[KEY_QUAT_NOT_UNIT]\n");
    CHECK(lint_code(xml, "KEY_QUAT_ZERO") ==
          "t.xml:3:61: error: quaternion has zero length [KEY_QUAT_ZERO]\n");
}

TEST_CASE("keys: colour components lie in 0..1") {
    CHECK(lint_code(one_animation("<ColorInterpolator>[1.2 -0.5 1] [0 1 0.5]</ColorInterpolator>"),
                    "KEY_COLOR_RANGE") ==
          "t.xml:4:24: warning: colour component 1.2 is outside 0..1 [KEY_COLOR_RANGE]\n"
          "t.xml:4:24: warning: colour component -0.5 is outside 0..1 [KEY_COLOR_RANGE]\n");
    // Trail keys are positions, whatever their values.
    CHECK(lint_code(one_animation("<TrailInterpolator>[5 -5 2] [0 0 0]</TrailInterpolator>"),
                    "KEY_COLOR_RANGE") == "");
}

TEST_CASE("keys: matrices are affine in HOOPS order") {
    CHECK(lint_code(one_animation("<MatrixInterpolator>[1 0 0 0.5 0 1 0 0 0 0 1 0 2 3 4 2]"
                         "</MatrixInterpolator>",
                         "<Timeline>0</Timeline>"),
                    "KEY_MATRIX_NOT_AFFINE") ==
          "t.xml:4:25: warning: matrix element 3 is 0.5; expected 0 [KEY_MATRIX_NOT_AFFINE]\n"
          "t.xml:4:25: warning: matrix element 15 is 2; expected 1 [KEY_MATRIX_NOT_AFFINE]\n");
    // The translation (12, 13, 14) is free; rounding below 1e-6 is tolerated.
    CHECK(lint_code(one_animation("<MatrixInterpolator>[2 0 0 0 0 2 0 0 0 0 2 1e-7 5 6 7 1.0000001]"
                         "</MatrixInterpolator>",
                         "<Timeline>0</Timeline>"),
                    "KEY_MATRIX_NOT_AFFINE") == "");
}

// ---- K3 modifiers -----------------------------------------------------------------------

TEST_CASE("keys: modifiers a position or trail key ignores") {
    CHECK(lint_code(one_animation("<PosInterpolator>[[es 2] 0 0 0] [c 1 0 0]</PosInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:23: warning: modifier 'es' has no effect on a PosInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n"
          "t.xml:4:38: warning: modifier 'c' has no effect on a PosInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<TrailInterpolator>[fl 0 0 0] [1 0 0]</TrailInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:25: warning: modifier 'fl' has no effect on a TrailInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<PosInterpolator Modifiers=\"[ea] b\">[l 0 0 0] [[t 0.5 0 0] f 1 0 0] "
                         "[fl 2 0 0] [d 3 0 0] * [ea 4 0 0]</PosInterpolator>",
                         "<Timeline>0 10 20 30 40 50</Timeline>"),
                    "MODIFIER_NOT_APPLICABLE") == "");
}

TEST_CASE("keys: quaternion modifiers") {
    CHECK(lint_code(one_animation("<QuatRotInterpolator>[t 0 0 0 1] [f 0 0 0 1]</QuatRotInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:27: warning: modifier 't' has no effect on a QuatRotInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n"
          "t.xml:4:39: warning: modifier 'f' has no effect on a QuatRotInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<QuatRotInterpolator Modifiers=\"[es 1] r\">* [[es 2] l 0 0 0 1] "
                         "[b r 0 0 0 1] [d ea 0 0 0 1]</QuatRotInterpolator>",
                         "<Timeline>0 10 20 30</Timeline>"),
                    "MODIFIER_NOT_APPLICABLE") == "");
}

TEST_CASE("keys: the rotation axis belongs in AxisRot's Modifiers, not on a key") {
    CHECK(lint_code(one_animation("<AxisRotInterpolator Modifiers=\"[v 0 1 0] ea\">[d 0] [[v 1 0 0] 90]"
                         "</AxisRotInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:58: warning: modifier 'v' has no effect on an AxisRotInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<PosInterpolator Modifiers=\"[v 0 1 0]\">[0 0 0] [1 0 0]"
                         "</PosInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:33: warning: modifier 'v' has no effect on the Modifiers of a PosInterpolator "
          "[MODIFIER_NOT_APPLICABLE]\n");
}

TEST_CASE("keys: scale and colour keys are per component; 'c' is tolerated") {
    CHECK(lint_code(one_animation("<ScaleInterpolator Modifiers=\"c\">[c 1 1 1] [f 2 2 2]"
                         "</ScaleInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:49: warning: modifier 'f' has no effect on a ScaleInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<ColorInterpolator>[t 0 0 0] [[es 1] 1 1 1]</ColorInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:35: warning: modifier 'es' has no effect on a ColorInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
}

TEST_CASE("keys: morphs take l and d; step interpolators only d") {
    CHECK(lint_code(one_animation("<VertexMorphInterpolator Modifiers=\"l\">[b \"SPATH:0\"] [d \"SPATH:1\"]"
                         "</VertexMorphInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:45: warning: modifier 'b' has no effect on a VertexMorphInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<MatrixInterpolator Modifiers=\"l\">[d 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]"
                         "</MatrixInterpolator>",
                         "<Timeline>0</Timeline>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:36: warning: modifier 'l' has no effect on the Modifiers of a "
          "MatrixInterpolator [MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(one_animation("<InstanceCreateInterpolator>[[ea] \"a$$b$$c\"] [d \"a$$b$$d\"]"
                         "</InstanceCreateInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:34: warning: modifier 'ea' has no effect on an InstanceCreateInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(
              one_animation("<SegSwitchInterpolator Modifiers=\"d\">\"SPATH:MODEL/a\" [d \"SPATH:MODEL/b\"]"
                   "</SegSwitchInterpolator>"),
              "MODIFIER_NOT_APPLICABLE") == "");
}

TEST_CASE("keys: '*' is for single keys, not for a Modifiers default") {
    CHECK(lint_code(one_animation("<PosInterpolator Modifiers=\"*\">[0 0 0] [1 0 0]</PosInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:33: warning: modifier '*' has no effect on the Modifiers of a PosInterpolator "
          "[MODIFIER_NOT_APPLICABLE]\n");
}

TEST_CASE("keys: timeline entries and the Timeline's Modifiers take l t b d ea") {
    CHECK(lint_code(one_animation("<PosInterpolator>[0 0 0] [1 0 0] [2 0 0]</PosInterpolator>",
                         "<Timeline Modifiers=\"f\">0 [ea 10] [* 20]</Timeline>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:3:26: warning: modifier 'f' has no effect on the Modifiers of a Timeline "
          "[MODIFIER_NOT_APPLICABLE]\n"
          "t.xml:3:40: warning: modifier '*' has no effect on a Timeline entry "
          "[MODIFIER_NOT_APPLICABLE]\n");
    CHECK(lint_code(
              one_animation("<PosInterpolator>[0 0 0] [1 0 0] [2 0 0] [3 0 0]</PosInterpolator>",
                   "<Timeline Modifiers=\"[ea] b\">0 [d 10] [[t 0.5 0 0] 20] [l 30]</Timeline>"),
              "MODIFIER_NOT_APPLICABLE") == "");
}

// ---- K4 instance keys, axis, direction --------------------------------------------------

TEST_CASE("keys: instance keys have three fields") {
    CHECK(lint_code(one_animation("<InstanceCreateInterpolator>\"SPATH:MODEL/c$$SPATH:MODEL/lib/bolt\" "
                         "\"$$SPATH:MODEL/lib/nut$$faces = red\"</InstanceCreateInterpolator>"),
                    "KEY_INSTANCE_FIELDS") ==
          "t.xml:4:33: error: instance key 'SPATH:MODEL/c$$SPATH:MODEL/lib/bolt' needs three "
          "fields separated by '$$' [KEY_INSTANCE_FIELDS]\n"
          "t.xml:4:71: error: instance key '$$SPATH:MODEL/lib/nut$$faces = red' needs three "
          "fields separated by '$$' [KEY_INSTANCE_FIELDS]\n");
    CHECK(lint_code(one_animation("<InstanceCreateInterpolator>\"a$$b$$c$$d\" \"a$$b$$\""
                         "</InstanceCreateInterpolator>"),
                    "KEY_INSTANCE_FIELDS") ==
          "t.xml:4:33: error: instance key 'a$$b$$c$$d' needs three fields separated by '$$' "
          "[KEY_INSTANCE_FIELDS]\n");
}

TEST_CASE("keys: the rotation axis is not zero") {
    CHECK(lint_code(one_animation("<AxisRotInterpolator Modifiers=\"[v 0 0 0]\">0 90</AxisRotInterpolator>"),
                    "AXIS_ZERO") == "t.xml:4:37: error: rotation axis is (0, 0, 0) [AXIS_ZERO]\n");
    CHECK(lint_code(one_animation("<AxisRotInterpolator Modifiers=\"l v 0 0 0\">0 90</AxisRotInterpolator>"),
                    "AXIS_ZERO") == "t.xml:4:37: error: rotation axis is (0, 0, 0) [AXIS_ZERO]\n");
    CHECK(lint_code(one_animation("<AxisRotInterpolator Modifiers=\"v 0 0 -1\">0 90</AxisRotInterpolator>"),
                    "AXIS_ZERO") == "");
    CHECK(lint_code(one_animation("<AxisRotInterpolator>0 90</AxisRotInterpolator>"), "AXIS_ZERO") == "");
}

TEST_CASE("keys: the follow-path Direction is not zero") {
    CHECK(lint_code(one_animation("<PosInterpolator FollowPath=\"1\" Direction=\"[0 0 0]\">[0 0 0] [1 0 0]"
                         "</PosInterpolator>"),
                    "DIRECTION_ZERO") ==
          "t.xml:4:48: error: Direction is (0, 0, 0) [DIRECTION_ZERO]\n");
    CHECK(lint_code(one_animation("<PosInterpolator FollowPath=\"1\" Direction=\"0 0 1\">[0 0 0] [1 0 0]"
                         "</PosInterpolator>"),
                    "DIRECTION_ZERO") == "");
}

// ---- scope and negatives ----------------------------------------------------------------

TEST_CASE("keys: an instance's own interpolators are not judged") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"a\">\n"
        "    <PosInterpolator>[0 0] [1 0 0]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "KEY_ARITY") == "");
}

TEST_CASE("keys: a document using every interpolator correctly has no key diagnostics") {
    const std::string xml =
        "<Animdef TicksPerSecond=\"10\">\n"
        "  <TargetObject Name=\"t\" Path=\"SPATH:MODEL/t\" Rotation=\"0 0 0.382683 0.923880\"/>\n"
        "  <Animation Name=\"all\" Target=\"TOB:t\">\n"
        "    <Timeline Modifiers=\"l\">0 [ea 10] 20</Timeline>\n"
        "    <PosInterpolator Modifiers=\"b\" FollowPath=\"1\" Direction=\"1 0 0\">"
        "* [f 1 0 0] [[ea] 2 0 0]</PosInterpolator>\n"
        "    <TrailInterpolator Type=\"full\">[0 0 0] [b 1 0 0] [2 0 0]</TrailInterpolator>\n"
        "    <QuatRotInterpolator>[0 0 0 1] [[es 1] l 1 0 0 0] [r 0 0 0 1]</QuatRotInterpolator>\n"
        "    <AxisRotInterpolator Modifiers=\"[v 0 1 0]\">0 [d 90] 180</AxisRotInterpolator>\n"
        "    <ScaleInterpolator>[1 1 1] [c 2 2 2] [t 1 1 1]</ScaleInterpolator>\n"
        "    <ColorInterpolator>[0 0 0] [1 1 1] [l 0.5 0.5 0.5]</ColorInterpolator>\n"
        "    <MatrixInterpolator>[1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1] "
        "[1 0 0 0 0 1 0 0 0 0 1 0 1 2 3 1] [d 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 "
        "1]</MatrixInterpolator>\n"
        "    <SegSwitchInterpolator>\"SPATH:MODEL/f1\" \"SPATH:MODEL/f2\" \"SPATH:MODEL/f3\""
        "</SegSwitchInterpolator>\n"
        "    <AttSwitchInterpolator>\"SPATH:MODEL/s1\" \"\" \"SPATH:MODEL/s1\""
        "</AttSwitchInterpolator>\n"
        "    <SegMoveInterpolator>\"SPATH:MODEL/a/t\" \"SPATH:MODEL/b/t\" \"SPATH:MODEL/a/t\""
        "</SegMoveInterpolator>\n"
        "    <InstanceCreateInterpolator>\"SPATH:MODEL/c1$$SPATH:MODEL/lib$$faces = red\" "
        "\"SPATH:MODEL/c2$$SPATH:MODEL/lib$$\" "
        "[d \"SPATH:MODEL/c3$$SPATH:MODEL/lib$$edges = blue\"]</InstanceCreateInterpolator>\n"
        "    <VertexMorphInterpolator Name=\"m\">\"SPATH:0\" [d \"SPATH:1\"] [l \"SPATH:2\"]"
        "</VertexMorphInterpolator>\n"
        "    <ColorMorphInterpolator Name=\"c\" Modifiers=\"d\">\"SPATH:0\" \"SPATH:1\" \"SPATH:2\""
        "</ColorMorphInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint(xml).loaded);
    // Only this family's codes: other families may have notes of their own on this document.
    for (const char* code : {"KEY_ARITY", "KEY_QUAT_NOT_UNIT", "KEY_QUAT_ZERO", "KEY_COLOR_RANGE",
                             "KEY_MATRIX_NOT_AFFINE", "KEY_STRING_EXPECTED", "KEY_INSTANCE_FIELDS",
                             "AXIS_ZERO", "DIRECTION_ZERO", "MODIFIER_NOT_APPLICABLE"}) {
        CAPTURE(code);
        CHECK(lint_code(xml, code) == "");
    }
}

TEST_CASE("keys: an item the parser refused is not judged again") {
    // The parser stops at 1.2.3 and reports it; the two numbers it did not read are not also a
    // KEY_ARITY, nor is the morph key it stopped in a KEY_STRING_EXPECTED.
    CHECK(lint(one_animation("<PosInterpolator>[0 0 0] [1.2.3 0 0]</PosInterpolator>")).text ==
          "t.xml:4:31: error: '1.2.3' is not a valid number [NUMBER_INVALID]\n");
    CHECK(lint(one_animation("<PosInterpolator>[q 0 0 0] [1 0 0]</PosInterpolator>")).text ==
          "t.xml:4:23: error: unknown modifier 'q' [MODIFIER_UNKNOWN]\n");
    CHECK(
        lint(one_animation("<VertexMorphInterpolator>\"SPATH:0\" [d nan]</VertexMorphInterpolator>")).text ==
        "t.xml:4:43: error: 'nan' is not a valid number (not finite) [NUMBER_INVALID]\n");
    // Modifiers read before the mistake are still judged.
    CHECK(lint_code(one_animation("<PosInterpolator>[0 0 0] [c 1 x]</PosInterpolator>"),
                    "MODIFIER_NOT_APPLICABLE") ==
          "t.xml:4:31: warning: modifier 'c' has no effect on a PosInterpolator key "
          "[MODIFIER_NOT_APPLICABLE]\n");
}
