// The HOOPS portability family (rules_hoops.cpp): one case per check, with
// the exact rendered diagnostics, and the proof that nothing is reported
// unless the family is asked for (`lint --hoops`). The case names carry the
// check numbers of the list at the top of rules_hoops.cpp.
#include <doctest/doctest.h>

#include <string>
#include <string_view>

#include "lint_string.h"

namespace {

// The diagnostics of `code` with the HOOPS family on; and, checked on the
// way, none of them without it.
std::string hoops(const std::string& xml, std::string_view code) {
    CHECK(hsfanim::test::lint_code(xml, code) == "");
    return hsfanim::test::lint_code(xml, code, {.hoops = true});
}

}  // namespace

TEST_CASE("hoops family runs only when asked") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" Loop="3" RLoop="1">
    <Timeline>0 [10]</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    const hsfanim::test::LintRun plain = hsfanim::test::lint(xml);
    CHECK(plain.text == "");
    CHECK(plain.warnings == 0);
    const hsfanim::test::LintRun asked = hsfanim::test::lint(xml, {.hoops = true});
    CHECK(asked.warnings == 3);
    CHECK(asked.errors == 0);
    CHECK(asked.text ==
          "t.xml:2:52: warning: HOOPS plays this differently: Loop=\"3\": HOOPS repeats forever "
          "for any Loop > 0 [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:2:62: warning: HOOPS ignores RLoop=\"1\" (it has no ping-pong loop and always "
          "plays forwards) [HOOPS_IGNORED]\n"
          "t.xml:3:17: warning: HOOPS cannot read this: the bracketed tick '[10]': HOOPS reads "
          "only bare ticks and takes it as tick 0 [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops I1 SubTarget") {
    const std::string xml = R"x(<Animdef>
  <TargetObject Name="box" Path="SPATH:MODEL/box">
    <SubTarget Name="top" Type="FACES" Indices="0 1"/>
  </TargetObject>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:3:5: warning: HOOPS ignores SubTarget 'top' (it skips the element and animates "
          "the whole target) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I2 I3 File Delay") {
    const std::string xml = R"x(<Animdef File="stage.hsf" Delay="5">
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:1:16: warning: HOOPS ignores File=\"stage.hsf\" (it loads no stage) "
          "[HOOPS_IGNORED]\n"
          "t.xml:1:34: warning: HOOPS ignores the Animdef's Delay=\"5\" (it starts the "
          "animations without that delay) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I3 Delay zero") {
    const std::string xml = R"x(<Animdef Delay="0">
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") == "");
}

TEST_CASE("hoops I4 HKEY") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="HKEY:-42">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:2:31: warning: HOOPS ignores the target 'HKEY:-42' (HKEY: is documented but "
          "not implemented there) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I5-I7 playback") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" RLoop="1" Loop="1"
      CurrentTick="5" AccelTime="2" DecelTime="3">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:2:53: warning: HOOPS ignores RLoop=\"1\" (it has no ping-pong loop and always "
          "plays forwards) [HOOPS_IGNORED]\n"
          "t.xml:3:20: warning: HOOPS ignores CurrentTick=\"5\" (it starts every animation at "
          "its beginning) [HOOPS_IGNORED]\n"
          "t.xml:3:34: warning: HOOPS ignores AccelTime=\"2\" (it does not ease the start of "
          "the animation) [HOOPS_IGNORED]\n"
          "t.xml:3:48: warning: HOOPS ignores DecelTime=\"3\" (it does not ease the end of the "
          "animation) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I5-I7 zero") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" RLoop="0" CurrentTick="0" AccelTime="0" DecelTime="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") == "");
}

TEST_CASE("hoops I8 IdleOnly") {
    const std::string xml = R"x(<Animdef>
  <Sensor Name="s">
    <Condition Target="SPATH:MODEL/a" Event="ONLCLICK" IdleOnly="1"/>
    <Action Type="DOACTION" Value="x"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:3:66: warning: HOOPS ignores IdleOnly=\"1\" (the event counts even while the "
          "target is animated) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I9 Rotation Scale") {
    const std::string xml = R"x(<Animdef>
  <TargetObject Name="a" Path="SPATH:MODEL/a" Rotation="0 0 0.7071 0.7071" Scale="2 2 2"/>
  <TargetObject Name="b" Path="SPATH:MODEL/b" Rotation="0 0 0 1" Scale="1 1 1"/>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:2:57: warning: HOOPS ignores Rotation=\"0 0 0.7071 0.7071\" (it keeps the "
          "segment's own rotation) [HOOPS_IGNORED]\n"
          "t.xml:2:83: warning: HOOPS ignores Scale=\"2 2 2\" (it keeps the segment's own "
          "scale) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I10 actions") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Sensor Name="s">
    <Condition Target="SPATH:MODEL/a" Event="ONLCLICK"/>
    <Action Target="ANIM:a" Type="RESET"/>
    <Action Target="ANIM:a" Type="RESTART"/>
    <Action Type="INFOTEXT" Value="hello"/>
    <Action Type="LOADURL" Value="http://example.com/"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:8:35: warning: HOOPS ignores the action RESET (it implements only ACTIVATE, "
          "CONTINUE, DEACTIVATE, DOACTION and LOADFILE) [HOOPS_IGNORED]\n"
          "t.xml:9:35: warning: HOOPS ignores the action RESTART (it implements only ACTIVATE, "
          "CONTINUE, DEACTIVATE, DOACTION and LOADFILE) [HOOPS_IGNORED]\n"
          "t.xml:10:19: warning: HOOPS ignores the action INFOTEXT (it implements only "
          "ACTIVATE, CONTINUE, DEACTIVATE, DOACTION and LOADFILE) [HOOPS_IGNORED]\n"
          "t.xml:11:19: warning: HOOPS ignores the action LOADURL (it implements only ACTIVATE, "
          "CONTINUE, DEACTIVATE, DOACTION and LOADFILE) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I11 InstanceOf") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="copy" Target="SPATH:MODEL/b" InstanceOf="a"/>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:6:61: warning: HOOPS ignores animation 'copy' with InstanceOf=\"a\" (it skips "
          "the element and its children) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I11 subtree skipped") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="copy" Target="SPATH:MODEL/b" InstanceOf="a" Loop="3"/>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") == "");
}

TEST_CASE("hoops I12 camera") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:SCENE/CAMERAPOS">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:SCENE/POSITION">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:2:43: warning: HOOPS ignores the camera word CAMERAPOS in "
          "'SPATH:SCENE/CAMERAPOS' (it knows POSITION and TARGET, and reads CAMERAPOS as a "
          "segment name) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I13 Timeline Modifiers") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline Modifiers="ea">0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:3:26: warning: HOOPS ignores the Timeline's Modifiers=\"ea\" (it has no "
          "velocity curves) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I14 TCB") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator Name="p">[t 0 0 0] [[t 0.5 0 0] 1 1 1] [2 2 2]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:4:32: warning: HOOPS ignores the modifier 't' on PosInterpolator 'p' keys (it "
          "has no Kochanek-Bartels spline and plays the key linear) [HOOPS_IGNORED]\n"
          "t.xml:4:42: warning: HOOPS ignores the modifier '[t 0.5 0 0]' on PosInterpolator 'p' "
          "keys (it has no Kochanek-Bartels spline and plays the key linear) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I14 others") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator>[b 0] 90</AxisRotInterpolator>
    <ScaleInterpolator>[d 1 1 1] [l 2 2 2]</ScaleInterpolator>
    <QuatRotInterpolator>[ea l 0 0 0 1] [0 0 0 1]</QuatRotInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:4:27: warning: HOOPS ignores the modifier 'b' on AxisRotInterpolator keys (it "
          "reads no modifiers on AxisRotInterpolator keys and turns linearly) [HOOPS_IGNORED]\n"
          "t.xml:5:25: warning: HOOPS ignores the modifier 'd' on ScaleInterpolator keys (it "
          "tolerates one letter there but always interpolates linearly) [HOOPS_IGNORED]\n"
          "t.xml:6:27: warning: HOOPS ignores the modifier 'ea' on QuatRotInterpolator keys (it "
          "eases only position keys) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I15 delayed ACTIVATE") {
    const std::string xml = R"x(<Animdef>
  <Sensor Name="s" Active="0">
    <Condition Target="SPATH:MODEL/a" Event="ONLCLICK"/>
    <Action Type="DOACTION" Value="x"/>
  </Sensor>
  <Sensor Name="t">
    <Condition Target="SPATH:MODEL/b" Event="ONLCLICK"/>
    <Action Target="SSR:s" Type="ACTIVATE" Value="5"/>
    <Action Target="SSR:s" Type="ACTIVATE"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:8:51: warning: HOOPS ignores ACTIVATE of 'SSR:s' with Value=\"5\" (it fires a "
          "delayed activation only for a sensor active by default, and 's' has Active=\"0\") "
          "[HOOPS_IGNORED]\n"
          "t.xml:2:28: note: Active=\"0\" is here\n");
}

TEST_CASE("hoops I16 Modifiers") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator Name="p" Modifiers="b">[0 0 0] [1 1 1]</PosInterpolator>
    <AxisRotInterpolator Modifiers="[v 0 1 0]">0 90</AxisRotInterpolator>
    <AxisRotInterpolator Modifiers="[v 0 1 0] ea">0 90</AxisRotInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:4:42: warning: HOOPS ignores Modifiers=\"b\" on PosInterpolator 'p' (it reads "
          "modifiers only from each key) [HOOPS_IGNORED]\n"
          "t.xml:6:37: warning: HOOPS ignores Modifiers=\"[v 0 1 0] ea\" on AxisRotInterpolator "
          "(it reads only the axis [v x y z] there) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I17 FollowPath") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator FollowPath="1" Direction="1 0 0">[0 0 0] [1 1 1]</PosInterpolator>
    <PosInterpolator Direction="0 1 0">[f 0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:4:34: warning: HOOPS ignores FollowPath=\"1\" (it follows the path only on "
          "keys marked f or fl) [HOOPS_IGNORED]\n"
          "t.xml:4:48: warning: HOOPS ignores Direction=\"1 0 0\" (it always turns the local y "
          "axis along the path) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I18 Delays") {
    const std::string xml = R"x(<Animdef>
  <Sensor Name="s" Delay="4">
    <Condition Target="SPATH:MODEL/a" Event="ONLCLICK"/>
    <Action Type="DOACTION" Value="x" Delay="2"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:2:27: warning: HOOPS ignores the Sensor's Delay=\"4\" (it arms the sensor "
          "without delay) [HOOPS_IGNORED]\n"
          "t.xml:4:46: warning: HOOPS ignores the Action's Delay=\"2\" (it runs the action "
          "without delay) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops I19 events") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Sensor Name="s">
    <Condition Target="SPATH:MODEL/a" Event="ONCLICK"/>
    <Condition Target="ANIM:a" Event="ONANINIMRUNNING"/>
    <Action Type="DOACTION" Value="x"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") ==
          "t.xml:7:46: warning: HOOPS ignores the condition with Event=\"ONCLICK\" (its reader "
          "knows only ONLCLICK and drops the condition) [HOOPS_IGNORED]\n"
          "t.xml:8:39: warning: HOOPS ignores the condition with Event=\"ONANINIMRUNNING\" (its "
          "reader knows only ONANIMRUNNING and drops the condition) [HOOPS_IGNORED]\n");
}

TEST_CASE("hoops P1 Loop") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" Loop="3">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:MODEL/b" Loop="1">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:2:52: warning: HOOPS plays this differently: Loop=\"3\": HOOPS repeats forever "
          "for any Loop > 0 [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P2 squad") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator Name="q">[l 0 0 0 1] [0 0 0.7071 0.7071] [0 0 1 0]</QuatRotInterpolator>
    <QuatRotInterpolator Name="ok">[l 0 0 0 1] [b 0 0 0.7071 0.7071] [0 0 1 0]</QuatRotInterpolator>
    <QuatRotInterpolator Name="h">[d 0 0 0 1] [l 0 0 0.7071 0.7071] [0 0 1 0]</QuatRotInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:4:47: warning: HOOPS plays this differently: QuatRotInterpolator 'q': HOOPS "
          "interpolates keys without 'l' with squad, this toolchain with SLERP; write 'l' for "
          "SLERP or 'b' for squad in both [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:6:35: warning: HOOPS plays this differently: QuatRotInterpolator 'h': 'd' "
          "holds the key here, but HOOPS has no discrete quaternion keys and interpolates it "
          "with squad [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P3 ACTIVATE") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:MODEL/b" Active="0">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Sensor Name="s">
    <Condition Target="SPATH:MODEL/a" Event="ONLCLICK"/>
    <Action Target="ANIM:a" Type="ACTIVATE"/>
    <Action Target="ANIM:b" Type="ACTIVATE"/>
    <Action Target="ANIM:a" Type="CONTINUE"/>
    <Action Target="ANIM:b" Type="CONTINUE"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:12:35: warning: HOOPS plays this differently: ACTIVATE of 'ANIM:a' restarts "
          "the animation in HOOPS but continues it here; HOOPS cannot continue an animation "
          "that is active by default, and ignores RESTART [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:13:35: warning: HOOPS plays this differently: ACTIVATE of 'ANIM:b' restarts "
          "the animation in HOOPS but continues it here; write CONTINUE to continue it in both "
          "[HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:14:35: warning: HOOPS plays this differently: CONTINUE of 'ANIM:a' continues "
          "the animation here, but HOOPS restarts an animation that is active by default "
          "[HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P4 inherit") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" Loop="1">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    <Animation Name="b">
      <Timeline>0 10</Timeline>
      <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    </Animation>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:5:5: warning: HOOPS plays this differently: nested animation 'a/b' has no "
          "Target of its own, and HOOPS does not inherit 'SPATH:MODEL/a' from animation 'a', so "
          "it animates nothing there; write Target=\"SPATH:MODEL/a\" [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:5:5: warning: HOOPS plays this differently: nested animation 'a/b' inherits "
          "Loop=\"1\" from animation 'a', but HOOPS inherits no Loop and plays it once "
          "[HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P5 nested delay active") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    <Animation Name="b" Target="SPATH:MODEL/b" Delay="5" Active="0">
      <Timeline>0 5</Timeline>
      <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    </Animation>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:5:55: warning: HOOPS plays this differently: Delay=\"5\" on nested animation "
          "'a/b': HOOPS ignores Delay on nested animations and starts it with its parent "
          "[HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:5:66: warning: HOOPS plays this differently: Active=\"0\" on nested animation "
          "'a/b': HOOPS ignores Active on nested animations and plays it with its parent "
          "[HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P6 nested curves") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    <Animation Name="b" Target="SPATH:MODEL/b">
      <Timeline>0 5 10</Timeline>
      <PosInterpolator Name="p">[0 0 0] [b 1 1 1] [2 2 2]</PosInterpolator>
      <QuatRotInterpolator>[l 0 0 0 1] [l 0 0 -0.7071 -0.7071] [0 0 1 0]</QuatRotInterpolator>
    </Animation>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:7:41: warning: HOOPS plays this differently: PosInterpolator 'p' of nested "
          "animation 'a/b' has spline keys ('b'), whose tangents HOOPS computes only in "
          "top-level animations, so it plays them unpredictably [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:8:40: warning: HOOPS plays this differently: key 1 and key 2 of "
          "QuatRotInterpolator in nested animation 'a/b' lie in opposite hemispheres: HOOPS "
          "fixes signs only in top-level animations and turns the long way "
          "[HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P7 nested past") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    <Animation Name="b" Target="SPATH:MODEL/b">
      <Timeline>0 20</Timeline>
      <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    </Animation>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:6:19: warning: HOOPS plays this differently: nested animation 'a/b' ends at "
          "tick 20, after animation 'a' at tick 10: HOOPS stops updating nested animations when "
          "their top-level animation finishes [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:3:17: note: the top-level animation ends here\n");
}

TEST_CASE("hoops P8 dead time") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a" Loop="1">
    <Timeline>10 30</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:3:15: warning: HOOPS plays this differently: a looping Timeline that starts at "
          "tick 10: HOOPS repeats the span from tick 0 to 30, so each cycle begins with 10 "
          "ticks in which nothing moves; here every cycle after the first starts at tick 10 "
          "[HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P9 hold") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator>* [1 1 1] [* ]</PosInterpolator>
    <QuatRotInterpolator>[0 0 0 1] *  [0 0 0 1]</QuatRotInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:4:32: warning: HOOPS plays this differently: '*' on key 3 of PosInterpolator "
          "keeps the previous value here, but HOOPS honours '*' only on the first key and reads "
          "(0, 0, 0) [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:5:26: warning: HOOPS plays this differently: QuatRotInterpolator: HOOPS "
          "interpolates keys without 'l' with squad, this toolchain with SLERP; write 'l' for "
          "SLERP or 'b' for squad in both [HOOPS_PLAYS_DIFFERENTLY]\n"
          "t.xml:5:36: warning: HOOPS plays this differently: '*' on key 2 of "
          "QuatRotInterpolator keeps the previous value here, but HOOPS honours '*' only on the "
          "first key and reads the zero quaternion [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P10 enclosed") {
    const std::string xml = R"x(<Animdef>
  <TargetObject Name="lid" Path="SPATH:MODEL/lid">
    <Animation Name="a">
      <Timeline>0 10</Timeline>
      <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    </Animation>
  </TargetObject>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:3:5: warning: HOOPS plays this differently: animation 'a' has no Target of its "
          "own, and HOOPS does not apply the enclosing TargetObject 'lid', so it animates "
          "nothing there; write Target=\"TOB:lid\" [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P11 Pivot") {
    const std::string xml = R"x(<Animdef>
  <TargetObject Name="lid" Path="SPATH:MODEL/lid" Pivot="0 1.5 0"/>
  <TargetObject Name="box" Path="SPATH:MODEL/box" Pivot="1 0 0"/>
  <Animation Name="a" Target="TOB:lid">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator>0 90</AxisRotInterpolator>
  </Animation>
  <Animation Name="b" Target="TOB:box">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:2:58: warning: HOOPS plays this differently: Pivot=\"0 1.5 0\" is the centre "
          "of rotation and scaling here, but HOOPS rotates and scales about its negation (0, "
          "-1.5, 0) [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P12 m=kn") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Name="r">0 20 40 60 80 100</AxisRotInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:4:5: warning: HOOPS plays this differently: AxisRotInterpolator 'r' has 6 keys "
          "for 3 ticks: HOOPS pairs key i with tick i and never reaches keys 4 to 6 in time; "
          "here key j sits at timeline position j/2 [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P13 sign fix") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10 20</Timeline>
    <QuatRotInterpolator>[l 0 0 0 1] [l 0 0 -0.7071 -0.7071] [l 0 0 1 0]</QuatRotInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:4:38: warning: HOOPS plays this differently: key 2 of QuatRotInterpolator lies "
          "in the opposite hemisphere of key 1: HOOPS negates it by replacing the key, which "
          "loses its 'l' [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P14 playback end") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 20</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:MODEL/b" Delay="10">
    <Timeline>0 20</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="c" Target="SPATH:MODEL/c" Delay="5">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:6:53: warning: HOOPS plays this differently: animation 'b' ends at tick 30 "
          "(Delay 10 included), but HOOPS stops playing at tick 20, the end of the longest "
          "Timeline, without counting delays [HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops P15 trail") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <TrailInterpolator Type="full">[0 0 0] [1 1 1]</TrailInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") ==
          "t.xml:4:30: warning: HOOPS plays this differently: TrailInterpolator Type=\"full\": "
          "HOOPS draws every trail forward, from the first key to the current position "
          "[HOOPS_PLAYS_DIFFERENTLY]\n");
}

TEST_CASE("hoops U1 ANIM nested") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    <Animation Name="b" Target="SPATH:MODEL/b">
      <Timeline>0 5</Timeline>
      <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
    </Animation>
  </Animation>
  <Animation Name="copy" Target="SPATH:MODEL/c" InstanceOf="a"/>
  <Sensor Name="s">
    <Condition Target="ANIM:a/b" Event="ONANIMFINISHED"/>
    <Action Target="ANIM:copy" Type="DEACTIVATE"/>
  </Sensor>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:12:24: warning: HOOPS cannot read this: 'ANIM:a/b' names a nested animation, "
          "and HOOPS finds only top-level animations by name [HOOPS_UNREADABLE]\n"
          "t.xml:13:21: warning: HOOPS cannot read this: 'ANIM:copy' names an animation with "
          "InstanceOf, which HOOPS skips, so the name does not resolve there "
          "[HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U2 U3 TOB order") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="TOB:lid">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:MODEL/box">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <TargetObject Name="lid" Path="SPATH:MODEL/lid"/>
  <TargetObject Name="box" Path="SPATH:MODEL/box"/>
  <Animation Name="c" Target="TOB:box">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:2:31: warning: HOOPS cannot read this: 'TOB:lid' comes before TargetObject "
          "'lid', and HOOPS resolves TOB: as it reads, to a dead object; define the "
          "TargetObject first [HOOPS_UNREADABLE]\n"
          "t.xml:10:3: note: the TargetObject is defined here\n"
          "t.xml:11:34: warning: HOOPS cannot read this: TargetObject 'box' comes after "
          "animation 'b', which targets the same path; HOOPS keeps the unnamed object it made "
          "then, so 'TOB:box' does not resolve there [HOOPS_UNREADABLE]\n"
          "t.xml:6:31: note: the earlier target is here\n");
}

TEST_CASE("hoops U4 MODELS") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODELS/x">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:SCENE_2">
    <Timeline>0 10</Timeline>
    <SegSwitchInterpolator>"SPATH:MODEL/f1" "SPATH:MODEL2/f2"</SegSwitchInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:2:37: warning: HOOPS cannot read this: 'SPATH:MODELS/x': HOOPS expands any "
          "path that begins with the letters MODEL, reading 'MODELS/x' as the model segment "
          "followed by 'S/x' [HOOPS_UNREADABLE]\n"
          "t.xml:6:37: warning: HOOPS cannot read this: 'SPATH:SCENE_2': HOOPS expands any path "
          "that begins with the letters SCENE, reading 'SCENE_2' as the scene segment followed "
          "by '_2' [HOOPS_UNREADABLE]\n"
          "t.xml:8:52: warning: HOOPS cannot read this: 'SPATH:MODEL2/f2': HOOPS expands any "
          "path that begins with the letters MODEL, reading 'MODEL2/f2' as the model segment "
          "followed by '2/f2' [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U5 bracketed ticks") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 [d 10] [20]</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1] [2 2 2]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:3:17: warning: HOOPS cannot read this: the bracketed tick '[d 10]': HOOPS "
          "reads only bare ticks and takes it as tick 0 [HOOPS_UNREADABLE]\n"
          "t.xml:3:24: warning: HOOPS cannot read this: the bracketed tick '[20]': HOOPS reads "
          "only bare ticks and takes it as tick 0 [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U6-U8 string keys") {
    const std::string xml = "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"TID:7\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <SegSwitchInterpolator>[\"SPATH:MODEL/f\"] \"SPATH:MODEL/g\"</SegSwitchInterpolator>\n"
        "    <VertexMorphInterpolator>[d SPATH:3] [d \"SPATH:4\"]</VertexMorphInterpolator>\n"
        "    <AttSwitchInterpolator>SPATH:MODEL/s1\r\n"
        "SPATH:MODEL/s2</AttSwitchInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:4:28: warning: HOOPS cannot read this: the bracketed key '[\"SPATH:MODEL/f\"]' "
          "of SegSwitchInterpolator: HOOPS strips only surrounding quotes and reads the "
          "brackets into the path [HOOPS_UNREADABLE]\n"
          "t.xml:5:33: warning: HOOPS cannot read this: the unquoted id in '[d SPATH:3]': HOOPS "
          "reads a morph id in brackets only when it is quoted, and takes this one as 0 "
          "[HOOPS_UNREADABLE]\n"
          "t.xml:6:28: warning: HOOPS cannot read this: the bare key 'SPATH:MODEL/s1' ends at a "
          "carriage return, which HOOPS reads as part of it; quote the key [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U9 colormorph") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="TID:7">
    <Timeline>0 10</Timeline>
    <ColorMorphInterpolator Name="c">[d "SPATH:1"] "SPATH:2"</ColorMorphInterpolator>
    <ColorMorphInterpolator Name="i" UseFIndex="1">[d "SPATH:1"] "SPATH:2"</ColorMorphInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:4:38: warning: HOOPS cannot read this: a discrete key of "
          "ColorMorphInterpolator 'c' without UseFIndex=\"1\": HOOPS crashes on it "
          "[HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U10 grouping") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="g">
    <Animation Name="c" Target="SPATH:MODEL/c">
    <Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:2:3: warning: HOOPS cannot read this: animation 'g' has no Timeline, and HOOPS "
          "crashes when it plays an animation without one; give it the Timeline of its longest "
          "child [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U11 U12 numbers") {
    const std::string xml = "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 .5 0] [1 +.25\t1]</PosInterpolator>\n"
        "    <AxisRotInterpolator>.5 90</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:4:25: warning: HOOPS cannot read this: the number '.5': HOOPS skips a leading "
          "'.' and reads 5; write 0.5 [HOOPS_UNREADABLE]\n"
          "t.xml:4:34: warning: HOOPS cannot read this: the number '+.25': HOOPS skips a "
          "leading '.' and reads 25; write 0.25 [HOOPS_UNREADABLE]\n"
          "t.xml:4:38: warning: HOOPS cannot read this: a tab between two numbers of the key "
          "'[1 +.25 1]': HOOPS separates numbers in brackets only at spaces and reads the two "
          "as one [HOOPS_UNREADABLE]\n"
          "t.xml:5:26: warning: HOOPS cannot read this: the number '.5': HOOPS skips a leading "
          "'.' and reads 5; write 0.5 [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U13 long name") {
    const std::string xml = "<Animdef>\n"
        "  <Animation Name=\"" + std::string(256, 'n') + "\" Target=\"SPATH:MODEL/a\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:2:20: warning: HOOPS cannot read this: a Name of 256 bytes: HOOPS keeps names "
          "in buffers of 256 bytes (255 and the terminator) [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U14 comment") {
    const std::string xml = R"x(<?xml version="1.0"?>
<!-- a -> b -->
<!-- <balanced> -->
<Animdef>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:2:9: warning: HOOPS cannot read this: a '>' inside a comment: HOOPS ends it "
          "there and reads the rest as markup [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U15 lexical") {
    const std::string xml = "<Animdef>\n"
        "  <Animation\tName='a' Target=\"SPATH:MODEL/a&amp;b\">\n"
        "    <Timeline>0 <!-- x --> 10</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [1 1 &#49;]</PosInterpolator>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:2:13: warning: HOOPS cannot read this: a tab after the tag name 'Animation': "
          "HOOPS separates a tag name only with a space and skips the element "
          "[HOOPS_UNREADABLE]\n"
          "t.xml:2:19: warning: HOOPS cannot read this: the single-quoted value of Name: HOOPS "
          "knows only double quotes and reads the value up to the next space "
          "[HOOPS_UNREADABLE]\n"
          "t.xml:2:44: warning: HOOPS cannot read this: '&amp;' in the value of Target: HOOPS "
          "does not decode references and reads it as written [HOOPS_UNREADABLE]\n"
          "t.xml:3:17: warning: HOOPS cannot read this: a comment inside Timeline: HOOPS stops "
          "reading the items at its '<' [HOOPS_UNREADABLE]\n"
          "t.xml:4:35: warning: HOOPS cannot read this: '&#49;' in the content of "
          "PosInterpolator: HOOPS does not decode references and reads it as written "
          "[HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops U16 scale letters") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10</Timeline>
    <ScaleInterpolator>[ea 1 1 1] [l 2 2 2]</ScaleInterpolator>
    <ColorInterpolator>[[ea] 0 0 0] [c 1 1 1]</ColorInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:4:25: warning: HOOPS cannot read this: the modifiers of '[ea 1 1 1]': HOOPS "
          "tolerates one single-letter modifier on ScaleInterpolator keys and reads further "
          "letters as 0 [HOOPS_UNREADABLE]\n"
          "t.xml:5:25: warning: HOOPS cannot read this: the modifiers of '[[ea] 0 0 0]': HOOPS "
          "tolerates one single-letter modifier on ColorInterpolator keys and reads further "
          "letters as 0 [HOOPS_UNREADABLE]\n");
}

TEST_CASE("hoops I13 I16 defaults that HOOPS plays anyway") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline Modifiers="l">0 10</Timeline>
    <ScaleInterpolator Modifiers="l">[1 1 1] [2 2 2]</ScaleInterpolator>
    <QuatRotInterpolator Modifiers="b">[0 0 0 1] [0 0 1 0]</QuatRotInterpolator>
    <SegSwitchInterpolator Modifiers="d">"SPATH:MODEL/f" "SPATH:MODEL/g"</SegSwitchInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_IGNORED") == "");
    CHECK(hoops(xml, "HOOPS_PLAYS_DIFFERENTLY") == "");
}

TEST_CASE("hoops U15 CDATA and processing instruction in list content") {
    const std::string xml = R"x(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 <![CDATA[10]]></Timeline>
    <PosInterpolator><?note keys?>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>
)x";
    CHECK(hoops(xml, "HOOPS_UNREADABLE") ==
          "t.xml:3:17: warning: HOOPS cannot read this: a CDATA section inside Timeline: HOOPS "
          "stops reading the items at its '<' [HOOPS_UNREADABLE]\n"
          "t.xml:4:22: warning: HOOPS cannot read this: a processing instruction inside "
          "PosInterpolator: HOOPS stops reading the items at its '<' [HOOPS_UNREADABLE]\n");
}
