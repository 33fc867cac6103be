// Instancing rules I1-I2 (validator/src/check/rules_instancing.cpp).
#include <doctest/doctest.h>

#include <string>

#include "lint_string.h"

namespace {

using hsfanim::test::lint;
using hsfanim::test::lint_code;

// A source animation "swing" on line 2, whose body ends on line 5.
const std::string kSwing =
    "<Animdef>\n"
    "  <Animation Name=\"swing\" Target=\"SPATH:MODEL/gate1\">\n"
    "    <Timeline>0 10 20</Timeline>\n"
    "    <AxisRotInterpolator>0 60 0</AxisRotInterpolator>\n"
    "  </Animation>\n";

}  // namespace

// ---- I1 resolution, chains, cycles -----------------------------------------------------------

TEST_CASE("instancing: a well-formed instance gives no diagnostic") {
    const std::string xml = kSwing +
                            "  <Animation Name=\"swing2\" Target=\"SPATH:MODEL/gate2\" "
                            "InstanceOf=\"swing\" Delay=\"5\" Active=\"0\" CurrentTick=\"3\"/>\n"
                            "  <Animation Name=\"swing3\" Target=\"SPATH:MODEL/gate3\" "
                            "InstanceOf=\"ANIM:swing\"/>\n"
                            "</Animdef>\n";
    CHECK(lint(xml).text == "");
}

TEST_CASE("instancing: InstanceOf must name an animation") {
    const std::string xml =
        kSwing +
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" InstanceOf=\"swnig\"/>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" "
        "InstanceOf=\"ANIM:swign\"/>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" InstanceOf=\"door\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:6:58: error: InstanceOf names no animation 'swnig'; did you mean 'swing'? "
          "[INSTANCE_UNRESOLVED]\n"
          "t.xml:7:58: error: InstanceOf names no animation 'ANIM:swign'; did you mean 'swing'? "
          "[INSTANCE_UNRESOLVED]\n"
          "t.xml:8:58: error: InstanceOf names no animation 'door' [INSTANCE_UNRESOLVED]\n");
}

TEST_CASE("instancing: names resolve relative to the instance's scope, suggestions too") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"car\" Target=\"SPATH:MODEL/car\">\n"
        "    <Timeline>0 50</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [5 0 0]</PosInterpolator>\n"
        "    <Animation Name=\"front_wheel\" Target=\"SPATH:MODEL/car/wf\">\n"
        "      <Timeline>0 50</Timeline>\n"
        "      <AxisRotInterpolator>0 -720</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "    <Animation Name=\"rear_wheel\" Target=\"SPATH:MODEL/car/wr\" "
        "InstanceOf=\"front_wheel\"/>\n"
        "    <Animation Name=\"spare\" Target=\"SPATH:MODEL/car/ws\" InstanceOf=\"front_whel\"/>\n"
        "  </Animation>\n"
        "  <Animation Name=\"trailer\" Target=\"SPATH:MODEL/t/w\" "
        "InstanceOf=\"car/front_wheel\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:10:69: error: InstanceOf names no animation 'front_whel'; did you mean "
          "'front_wheel'? [INSTANCE_UNRESOLVED]\n");
}

TEST_CASE("instancing: an instance cannot be instanced; the chain is named") {
    const std::string xml =
        kSwing +
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"swing\"/>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" InstanceOf=\"b\"/>\n"
        "  <Animation Name=\"d\" Target=\"SPATH:MODEL/d\" InstanceOf=\"c\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:7:58: error: 'c' is an instance of an instance: c -> b -> swing "
          "[INSTANCE_CHAIN]\n"
          "t.xml:6:58: note: 'b' is an instance here\n"
          "t.xml:8:58: error: 'd' is an instance of an instance: d -> c -> b -> swing "
          "[INSTANCE_CHAIN]\n"
          "t.xml:7:58: note: 'c' is an instance here\n");
}

TEST_CASE("instancing: a chain that ends in an unresolved name names it as written") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"gone\"/>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" InstanceOf=\"b\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:58: error: InstanceOf names no animation 'gone' [INSTANCE_UNRESOLVED]\n"
          "t.xml:3:58: error: 'c' is an instance of an instance: c -> b -> gone "
          "[INSTANCE_CHAIN]\n"
          "t.xml:2:58: note: 'b' is an instance here\n");
}

TEST_CASE("instancing: a cycle is reported once, at its first member") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" InstanceOf=\"c\"/>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"a\"/>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" InstanceOf=\"b\"/>\n"
        "  <Animation Name=\"d\" Target=\"SPATH:MODEL/d\" InstanceOf=\"c\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:58: error: InstanceOf forms a cycle: a -> c -> b -> a [INSTANCE_CYCLE]\n"
          "t.xml:5:58: error: 'd' is an instance of an instance: d -> c -> b -> a -> c "
          "[INSTANCE_CHAIN]\n"
          "t.xml:4:58: note: 'c' is an instance here\n");
}

TEST_CASE("instancing: instancing itself or an ancestor is a cycle") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"me\" Target=\"SPATH:MODEL/me\" InstanceOf=\"me\"/>\n"
        "  <Animation Name=\"door\" Target=\"SPATH:MODEL/door\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "    <Animation Name=\"hinge\">\n"
        "      <Animation Name=\"pin\" InstanceOf=\"door\"/>\n"
        "    </Animation>\n"
        "    <Animation Name=\"latch\" InstanceOf=\"latch\"/>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "INSTANCE_CYCLE") ==
          "t.xml:2:60: error: InstanceOf forms a cycle: me -> me [INSTANCE_CYCLE]\n"
          "t.xml:7:41: error: InstanceOf forms a cycle: door/hinge/pin -> door, which encloses "
          "door/hinge/pin [INSTANCE_CYCLE]\n"
          "t.xml:9:41: error: InstanceOf forms a cycle: door/latch -> door/latch "
          "[INSTANCE_CYCLE]\n");
}

// ---- I2 what instancing ignores --------------------------------------------------------------

TEST_CASE("instancing: an instance's own Timeline and interpolators are unused") {
    const std::string xml =
        kSwing +
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"swing\">\n"
        "    <Timeline>0 5</Timeline>\n"
        "    <PosInterpolator Name=\"p\">[0 0 0] [1 0 0]</PosInterpolator>\n"
        "    <AxisRotInterpolator>0 90</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" InstanceOf=\"nope\">\n"
        "    <Timeline>0 5</Timeline>\n"
        "  </Animation>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "INSTANCE_NO_EFFECT") ==
          "t.xml:7:5: note: Timeline of 'b' has no effect: an instance uses the Timeline of "
          "'swing' [INSTANCE_NO_EFFECT]\n"
          "t.xml:8:5: note: PosInterpolator 'p' of 'b' has no effect: an instance uses the "
          "interpolators of 'swing' [INSTANCE_NO_EFFECT]\n"
          "t.xml:9:5: note: AxisRotInterpolator of 'b' has no effect: an instance uses the "
          "interpolators of 'swing' [INSTANCE_NO_EFFECT]\n"
          "t.xml:12:5: note: Timeline of 'c' has no effect: an instance uses the Timeline of "
          "'nope' [INSTANCE_NO_EFFECT]\n");
}

TEST_CASE("instancing: a source's CurrentTick and Active do not carry over to its instances") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"swing\" Target=\"SPATH:MODEL/g1\" CurrentTick=\"5\" Active=\"0\">\n"
        "    <Timeline>0 10 20</Timeline>\n"
        "    <AxisRotInterpolator>0 60 0</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"swing\"/>\n"
        "  <Animation Name=\"c\" Target=\"SPATH:MODEL/c\" InstanceOf=\"swing\"/>\n"
        "  <Animation Name=\"d\" Target=\"SPATH:MODEL/d\" InstanceOf=\"swing\"/>\n"
        "  <Animation Name=\"solo\" Target=\"SPATH:MODEL/g1\" Active=\"0\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <AxisRotInterpolator>0 60</AxisRotInterpolator>\n"
        "  </Animation>\n"
        "  <Animation Name=\"e\" Target=\"SPATH:MODEL/e\" InstanceOf=\"solo\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text ==
          "t.xml:2:64: note: CurrentTick of 'swing' has no effect: instances 'b', 'c' and 'd' "
          "have their own [INSTANCE_NO_EFFECT]\n"
          "t.xml:2:75: note: Active of 'swing' has no effect: instances 'b', 'c' and 'd' have "
          "their own [INSTANCE_NO_EFFECT]\n"
          "t.xml:9:58: note: Active of 'solo' has no effect: instance 'e' has its own "
          "[INSTANCE_NO_EFFECT]\n");
}

TEST_CASE("instancing: attributes a source inherits, or that nobody instances, are not noted") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"car\" Target=\"SPATH:MODEL/car\" Active=\"0\" CurrentTick=\"2\">\n"
        "    <Timeline>0 50</Timeline>\n"
        "    <PosInterpolator>[0 0 0] [5 0 0]</PosInterpolator>\n"
        "    <Animation Name=\"wheel\" Target=\"SPATH:MODEL/car/w\">\n"
        "      <Timeline>0 50</Timeline>\n"
        "      <AxisRotInterpolator>0 -720</AxisRotInterpolator>\n"
        "    </Animation>\n"
        "  </Animation>\n"
        "  <Animation Name=\"w2\" Target=\"SPATH:MODEL/w2\" InstanceOf=\"car/wheel\"/>\n"
        "</Animdef>\n";
    CHECK(lint(xml).text == "");
}

TEST_CASE("instancing: a broken instance does not make its source's attributes noted") {
    const std::string xml =
        "<Animdef>\n"
        "  <Animation Name=\"a\" Target=\"SPATH:MODEL/a\" InstanceOf=\"b\" Active=\"0\"/>\n"
        "  <Animation Name=\"b\" Target=\"SPATH:MODEL/b\" InstanceOf=\"a\" Active=\"0\"/>\n"
        "</Animdef>\n";
    CHECK(lint_code(xml, "INSTANCE_NO_EFFECT") == "");
}
