// Resolution (validator/src/check/resolve.cpp): hierarchical names,
// inheritance, find_animation's scoping and InstanceOf.
#include "hsfanim/check/resolve.h"

#include <doctest/doctest.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/sink.h"
#include "hsfanim/model/load.h"

namespace {

using hsfanim::check::resolve;
using hsfanim::check::Resolved;
using hsfanim::check::ResolvedAnimation;
using hsfanim::model::Document;

struct Loaded {
    std::optional<Document> doc;
    Resolved r;
};

// Resolution of a well-formed, schema-valid document (asserted).
Loaded load(std::string_view xml) {
    hsfanim::diag::DiagnosticSink sink;
    Loaded out;
    out.doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink);
    REQUIRE(out.doc.has_value());
    REQUIRE(sink.errors() == 0);
    out.r = resolve(*out.doc);
    return out;
}

std::vector<std::string> names(const Resolved& r) {
    std::vector<std::string> out;
    for (const ResolvedAnimation& a : r.animations) out.push_back(a.name);
    return out;
}

hsfanim::model::Offset offset_of(std::string_view xml, std::string_view needle) {
    const std::size_t at = xml.find(needle);
    REQUIRE(at != std::string_view::npos);
    return static_cast<hsfanim::model::Offset>(at);
}

constexpr std::string_view kRobot =
    "<Animdef>\n"
    "  <TargetObject Name=\"base\" Path=\"SPATH:MODEL/robot\">\n"
    "    <Animation Name=\"idle\" Loop=\"1\">\n"
    "      <Timeline>0 10</Timeline>\n"
    "      <AxisRotInterpolator>0 5</AxisRotInterpolator>\n"
    "    </Animation>\n"
    "  </TargetObject>\n"
    "  <Animation Name=\"robot\" Target=\"SPATH:MODEL/robot/shoulder\" Active=\"0\" Loop=\"2\">\n"
    "    <Timeline>0 10</Timeline>\n"
    "    <Animation Name=\"arm\" Delay=\"3\">\n"
    "      <Timeline>0 10</Timeline>\n"
    "      <Animation Name=\"gripper\" Target=\"SPATH:MODEL/robot/gripper\" Loop=\"0\">\n"
    "        <Timeline>0 10</Timeline>\n"
    "      </Animation>\n"
    "    </Animation>\n"
    "    <Animation>\n"
    "      <Animation Name=\"wrist\">\n"
    "        <Timeline>0 10</Timeline>\n"
    "      </Animation>\n"
    "    </Animation>\n"
    "  </Animation>\n"
    "  <TargetObject Path=\"SPATH:MODEL/plain\">\n"
    "    <Animation Name=\"plain\">\n"
    "      <Timeline>0 10</Timeline>\n"
    "    </Animation>\n"
    "  </TargetObject>\n"
    "  <Animation Name=\"arm\" Target=\"SPATH:MODEL/other_arm\">\n"
    "    <Timeline>0 10</Timeline>\n"
    "  </Animation>\n"
    "</Animdef>\n";

}  // namespace

TEST_CASE("resolve: animations in document order with hierarchical names") {
    const Loaded l = load(kRobot);
    const Resolved& r = l.r;
    // TargetObject-enclosed animations take their place among the top-level
    // ones by position; an unnamed animation adds no level to the names.
    CHECK(names(r) == std::vector<std::string>{"idle", "robot", "robot/arm", "robot/arm/gripper",
                                               "", "robot/wrist", "plain", "arm"});
    REQUIRE(r.animations.size() == 8);
    CHECK(r.animations[0].parent == -1);
    CHECK(r.animations[0].enclosing == &l.doc->animdef.target_objects[0]);
    CHECK(r.animations[1].parent == -1);
    CHECK(r.animations[1].children == std::vector<int>{2, 4});
    CHECK(r.animations[2].parent == 1);
    CHECK(r.animations[2].depth == 1);
    CHECK(r.animations[3].parent == 2);
    CHECK(r.animations[3].depth == 2);
    CHECK(r.animations[5].parent == 4);
    CHECK(r.animations[5].depth == 2);
    CHECK(r.animations[6].enclosing == &l.doc->animdef.target_objects[1]);
    CHECK(r.animation_names() == std::vector<std::string>{"arm", "idle", "plain", "robot",
                                                          "robot/arm", "robot/arm/gripper",
                                                          "robot/wrist"});
}

TEST_CASE("resolve: nested animations inherit what they do not set, Target included") {
    const Loaded l = load(kRobot);
    const Resolved& r = l.r;
    const ResolvedAnimation& robot = r.animations[1];
    const ResolvedAnimation& arm = r.animations[2];
    const ResolvedAnimation& gripper = r.animations[3];
    const ResolvedAnimation& wrist = r.animations[5];

    CHECK(robot.target.value == "SPATH:MODEL/robot/shoulder");
    CHECK(robot.target.from == 1);
    CHECK(robot.target.at == offset_of(kRobot, "SPATH:MODEL/robot/shoulder"));
    CHECK(arm.target.value == "SPATH:MODEL/robot/shoulder");
    CHECK(arm.target.from == 1);
    CHECK(gripper.target.value == "SPATH:MODEL/robot/gripper");
    CHECK(gripper.target.from == 3);
    CHECK(wrist.target.value == "SPATH:MODEL/robot/shoulder");  // through the unnamed level
    CHECK(wrist.target.from == 1);

    CHECK(arm.active.value == 0);
    CHECK(arm.active.from == 1);
    CHECK(arm.loop.value == 2);
    CHECK(gripper.loop.value == 0);  // its own, although 0 is also the default
    CHECK(gripper.loop.from == 3);
    CHECK(gripper.delay.value == 3);
    CHECK(gripper.delay.from == 2);
    CHECK(gripper.delay.at == offset_of(kRobot, "3\">"));
    CHECK(robot.delay.value == 0);  // the defaults: from nowhere
    CHECK(robot.delay.from == -1);
    CHECK(r.animations[0].active.value == 1);
    CHECK(r.animations[0].active.from == -1);
}

TEST_CASE("resolve: an Animation inside a TargetObject targets the alias, or its Path") {
    const Loaded l = load(kRobot);
    const ResolvedAnimation& idle = l.r.animations[0];
    CHECK(idle.target.value == "TOB:base");
    CHECK(idle.target.from == -1);
    CHECK(idle.target.at == offset_of(kRobot, "base\""));
    const ResolvedAnimation& plain = l.r.animations[6];
    CHECK(plain.target.value == "SPATH:MODEL/plain");
    CHECK(plain.target.from == -1);
    CHECK(plain.target.at == offset_of(kRobot, "SPATH:MODEL/plain"));
}

TEST_CASE("resolve: find_animation looks in the scope first, then outwards") {
    const Loaded l = load(kRobot);
    const Resolved& r = l.r;
    CHECK(r.find_animation("robot/arm") == 2);
    CHECK(r.find_animation("ANIM:robot/arm/gripper") == 3);
    CHECK(r.find_animation("arm") == 7);     // top level: the other arm
    CHECK(r.find_animation("arm", 1) == 2);  // inside robot: its child
    CHECK(r.find_animation("arm", 3) == 2);  // from the gripper: robot's child, outwards
    CHECK(r.find_animation("gripper", 2) == 3);
    CHECK(r.find_animation("gripper", 1) == -1);  // only children of each scope, not grandchildren
    CHECK(r.find_animation("wrist", 4) == 5);     // the unnamed scope is transparent
    CHECK(r.find_animation("arm/gripper", 1) == 3);
    CHECK(r.find_animation("idle", 3) == 0);
    CHECK(r.find_animation("Robot") == -1);  // case-sensitive
    CHECK(r.find_animation("") == -1);
    CHECK(r.find_animation("nothing", 3) == -1);
    CHECK(r.target_objects.size() == 1);
    CHECK(r.target_objects.count("base") == 1);
}

TEST_CASE("resolve: InstanceOf is resolved relative to the instance's scope") {
    constexpr std::string_view xml =
        "<Animdef>\n"
        "  <Animation Name=\"wheel\" Target=\"SPATH:MODEL/spare\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "  </Animation>\n"
        "  <Animation Name=\"car\" Target=\"SPATH:MODEL/car\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "    <Animation Name=\"wheel\">\n"
        "      <Timeline>0 10</Timeline>\n"
        "    </Animation>\n"
        "    <Animation Name=\"rear\" InstanceOf=\"wheel\"/>\n"
        "    <Animation Name=\"spare\" InstanceOf=\"ANIM:car/wheel\"/>\n"
        "    <Animation Name=\"lost\" InstanceOf=\"tyre\"/>\n"
        "    <Animation Name=\"empty\" InstanceOf=\"\"/>\n"
        "  </Animation>\n"
        "  <Animation Name=\"trailer\" InstanceOf=\"wheel\"/>\n"
        "  <Animation Name=\"me\" InstanceOf=\"me\"/>\n"
        "</Animdef>\n";
    const Loaded l = load(xml);
    const Resolved& r = l.r;
    REQUIRE(names(r) == std::vector<std::string>{"wheel", "car", "car/wheel", "car/rear",
                                                 "car/spare", "car/lost", "car/empty", "trailer",
                                                 "me"});
    CHECK_FALSE(r.animations[0].is_instance());
    CHECK(r.animations[0].instance_of == -1);
    CHECK(r.animations[3].is_instance());
    CHECK(r.animations[3].instance_of == 2);  // the sibling, not the top-level wheel
    CHECK(r.animations[4].instance_of == 2);
    CHECK(r.animations[5].is_instance());
    CHECK(r.animations[5].instance_of == -1);
    CHECK_FALSE(r.animations[6].is_instance());  // an empty InstanceOf is none
    CHECK(r.animations[7].instance_of == 0);
    CHECK(r.animations[8].instance_of == 8);  // itself: the checker calls it a cycle
}

TEST_CASE("resolve: the first of two equal names wins every look-up") {
    constexpr std::string_view xml =
        "<Animdef>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/a\"/>\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/b\"/>\n"
        "  <TargetObject Path=\"SPATH:MODEL/c\"/>\n"
        "  <Animation Name=\"x\" Target=\"TOB:lid\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "  </Animation>\n"
        "  <Animation Name=\"x\" Target=\"TOB:lid\">\n"
        "    <Timeline>0 10</Timeline>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\"><Condition Target=\"TOB:lid\" Event=\"ONLCLICK\"/></Sensor>\n"
        "  <Sensor Name=\"s\"><Condition Target=\"TOB:lid\" Event=\"ONLCLICK\"/></Sensor>\n"
        "  <Sensor><Condition Target=\"TOB:lid\" Event=\"ONLCLICK\"/></Sensor>\n"
        "</Animdef>\n";
    const Loaded l = load(xml);
    const Resolved& r = l.r;
    CHECK(r.find_animation("x") == 0);
    CHECK(r.animation_names() == std::vector<std::string>{"x"});
    REQUIRE(r.target_objects.size() == 1);
    CHECK(r.target_objects.at("lid") == &l.doc->animdef.target_objects[0]);
    REQUIRE(r.sensors.size() == 1);
    CHECK(r.sensors.at("s") == &l.doc->animdef.sensors[0]);
}
