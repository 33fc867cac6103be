// runtime-min playback (runtime-min/include/hsfanim/rt/player.h): documents
// compiled in memory, expected values worked out by hand.
#include "hsfanim/rt/player.h"

#include <doctest/doctest.h>

#include <cmath>
#include <cstring>
#include <initializer_list>
#include <string>

#include "rt_compile.h"

namespace rt = hsfanim::rt;
using doctest::Approx;
using rt_test::Played;
using rt_test::z_degrees;

namespace {

std::string doc(const std::string& body, const std::string& root = "TicksPerSecond=\"10\"") {
    return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef " + root + ">\n" + body + "</Animdef>\n";
}

std::string pos_anim(const std::string& attrs, const std::string& timeline, const std::string& keys) {
    return "<Animation Name=\"a\" Target=\"SPATH:MODEL/box\" " + attrs + "><Timeline>" + timeline +
           "</Timeline><PosInterpolator Name=\"p\">" + keys + "</PosInterpolator></Animation>\n";
}

// pos_anim with the Timeline's Modifiers.
std::string timed_anim(const std::string& modifiers, const std::string& timeline, const std::string& keys) {
    return "<Animation Name=\"a\" Target=\"SPATH:MODEL/box\"><Timeline Modifiers=\"" + modifiers + "\">" + timeline +
           "</Timeline><PosInterpolator Name=\"p\">" + keys + "</PosInterpolator></Animation>\n";
}

double x_at(Played& p, double tick) {
    p->seek(tick);
    return p->target(0).translation.x;
}

}  // namespace

TEST_CASE("rt: the specification's example, 3 angles on 4 ticks: 180 degrees at tick 8 and after") {
    Played p(doc("<Animation Name=\"a\" Target=\"SPATH:MODEL/door\"><Timeline>0 2 8 12</Timeline>"
                 "<AxisRotInterpolator Name=\"r\">0 90 180</AxisRotInterpolator></Animation>\n"));
    p->seek(2);
    CHECK(z_degrees(p->target(0).rotation) == Approx(90).epsilon(1e-4));
    p->seek(5);  // halfway from 90 to 180
    CHECK(z_degrees(p->target(0).rotation) == Approx(135).epsilon(1e-4));
    for (double t : {8.0, 10.0, 12.0, 30.0}) {
        p->seek(t);
        CHECK(rt::angle_degrees(p->target(0).rotation) == Approx(180).epsilon(1e-4));
    }
}

TEST_CASE("rt: the specification's example, 8 angles on 4 ticks: 40 degrees at tick 2, 20 at tick 1") {
    Played p(doc("<Animation Name=\"a\" Target=\"SPATH:MODEL/door\"><Timeline>0 2 8 12</Timeline>"
                 "<AxisRotInterpolator Name=\"r\">0 20 40 60 80 100 120 140</AxisRotInterpolator></Animation>\n"));
    p->seek(1);
    CHECK(z_degrees(p->target(0).rotation) == Approx(20).epsilon(1e-4));
    p->seek(2);
    CHECK(z_degrees(p->target(0).rotation) == Approx(40).epsilon(1e-4));
    p->seek(5);  // key 3 (60) sits at position 1.5, tick 5
    CHECK(z_degrees(p->target(0).rotation) == Approx(60).epsilon(1e-4));
    p->seek(14);  // key 7 at position 3.5: 12 + 0.5 * 4
    CHECK(z_degrees(p->target(0).rotation) == Approx(140).epsilon(1e-4));
    CHECK(p->animation(0).finished);
}

TEST_CASE("rt: advance in seconds equals seek in ticks") {
    Played p(doc(pos_anim("", "0 10", "[0 0 0] [10 0 0]")));
    for (int i = 0; i < 30; ++i) p->advance(0.01);  // 0.3 s = 3 ticks
    CHECK(p->target(0).translation.x == Approx(3));
    CHECK(p->tick() == Approx(3));
    CHECK((p->target(0).changed & rt::changed_translation) != 0);
}

TEST_CASE("rt: Hermite b through two keys is linear, through three has the 6.6 tangents") {
    Played two(doc(pos_anim("", "0 10", "[b 0 0 0] [b 10 0 0]")));
    CHECK(x_at(two, 3) == Approx(3));
    CHECK(x_at(two, 7) == Approx(7));
    // Keys 0, 10, 30 at ticks 0, 10, 20: 4.375 at tick 5 (maths_test).
    Played three(doc(pos_anim("", "0 10 20", "[b 0 0 0] [b 10 0 0] [b 30 0 0]")));
    CHECK(x_at(three, 5) == Approx(4.375));
    // t with 0 0 0 is the same curve.
    Played tcb(doc(pos_anim("", "0 10 20", "[t 0 0 0] [t 10 0 0] [t 30 0 0]")));
    CHECK(x_at(tcb, 5) == Approx(4.375));
    // Tension 1 everywhere: smoothstep on each segment, 1.5625 at tick 2.5.
    Played tight(doc(pos_anim("", "0 10 20", "[[t 1 0 0] 0 0 0] [[t 1 0 0] 10 0 0] [[t 1 0 0] 30 0 0]")));
    CHECK(x_at(tight, 2.5) == Approx(1.5625));
}

TEST_CASE("rt: discrete switches exactly at the next key; ease eases") {
    Played d(doc(pos_anim("", "0 10", "[d 0 0 0] [10 0 0]")));
    CHECK(x_at(d, 9.9) == Approx(0));
    CHECK(x_at(d, 10) == Approx(10));
    Played e(doc(pos_anim("", "0 10", "[ea 0 0 0] [10 0 0]")));
    CHECK(x_at(e, 5) == Approx(5));
    CHECK(x_at(e, 2.5) == Approx(1.2505).epsilon(1e-4));  // 10 E(0.25)
}

TEST_CASE("rt: hold keys") {
    // * keeps the previous key's value: 0 -> 10 over 0..10, held 10..20, then to 20 at 30.
    Played p(doc(pos_anim("", "0 10 20 30", "[0 0 0] [10 0 0] * [20 0 0]")));
    CHECK(x_at(p, 15) == Approx(10));
    CHECK(x_at(p, 25) == Approx(15));
}

TEST_CASE("rt: delay, the document's delay and current tick") {
    Played p(doc(pos_anim("Delay=\"5\"", "0 10", "[0 0 0] [10 0 0]")));
    CHECK(x_at(p, 5) == Approx(0));
    CHECK(x_at(p, 10) == Approx(5));
    CHECK(x_at(p, 15) == Approx(10));
    Played q(doc(pos_anim("Delay=\"5\"", "0 10", "[0 0 0] [10 0 0]"), "TicksPerSecond=\"10\" Delay=\"2\""));
    CHECK(x_at(q, 12) == Approx(5));
    Played c(doc(pos_anim("CurrentTick=\"4\"", "0 10", "[0 0 0] [10 0 0]")));
    CHECK(x_at(c, 0) == Approx(4));
    CHECK(x_at(c, 3) == Approx(7));
}

TEST_CASE("rt: loop forever, N times, ping-pong") {
    Played l(doc(pos_anim("Loop=\"1\"", "0 10", "[0 0 0] [10 0 0]")));
    CHECK(x_at(l, 15) == Approx(5));
    CHECK(x_at(l, 1003) == Approx(3));
    Played n(doc(pos_anim("Loop=\"3\"", "0 10", "[0 0 0] [10 0 0]")));
    CHECK(x_at(n, 24) == Approx(4));
    CHECK(x_at(n, 35) == Approx(10));
    CHECK(n->animation(0).finished);
    Played r(doc(pos_anim("RLoop=\"1\"", "0 10", "[0 0 0] [10 0 0]")));
    CHECK(x_at(r, 4) == Approx(4));
    CHECK(x_at(r, 13) == Approx(7));  // on the way back
    CHECK(x_at(r, 25) == Approx(0));
    CHECK(r->animation(0).finished);
}

TEST_CASE("rt: quaternion keys slerp; Active 0 waits") {
    Played q(doc("<Animation Name=\"a\" Target=\"SPATH:MODEL/box\"><Timeline>0 10</Timeline>"
                 "<QuatRotInterpolator Name=\"q\">[0 0 0 1] [0 0 0.7071068 0.7071068]</QuatRotInterpolator>"
                 "</Animation>\n"));
    q->seek(5);
    CHECK(q->target(0).rotation.z == Approx(0.3826834));
    CHECK(q->target(0).rotation.w == Approx(0.9238795));
    Played w(doc(pos_anim("Active=\"0\"", "0 10", "[0 0 0] [10 0 0]")));
    CHECK(x_at(w, 5) == Approx(0));
    CHECK(!w->animation(0).running);
    w->activate(0);
    w->advance_ticks(4);
    CHECK(w->target(0).translation.x == Approx(4));
    w->deactivate(0);
    w->advance_ticks(4);
    CHECK(w->target(0).translation.x == Approx(4));
    w->activate(0);
    w->advance_ticks(1);
    CHECK(w->target(0).translation.x == Approx(5));
    w->restart(0);
    w->advance_ticks(2);
    CHECK(w->target(0).translation.x == Approx(2));
    w->reset(0);
    CHECK(w->target(0).translation.x == Approx(0));
}

TEST_CASE("rt: a sensor click starts an animation") {
    Played p(doc("<TargetObject Name=\"door\" Path=\"SPATH:MODEL/door\"/>\n" +
                 std::string("<Animation Name=\"open\" Target=\"TOB:door\" Active=\"0\"><Timeline>0 10</Timeline>"
                             "<PosInterpolator Name=\"p\">[0 0 0] [10 0 0]</PosInterpolator></Animation>\n"
                             "<Sensor Name=\"s\"><Condition Target=\"TOB:door\" Event=\"ONLCLICK\"/>"
                             "<Action Target=\"ANIM:open\" Type=\"ACTIVATE\"/>"
                             "<Action Type=\"INFOTEXT\" Value=\"opening\"/></Sensor>\n")));
    p->advance_ticks(5);
    CHECK(p->target(0).translation.x == Approx(0));
    p->post(rt::InputEvent::click, 0);
    REQUIRE(p->actions().size() == 1);
    CHECK(std::strcmp(p->actions()[0].type_name, "INFOTEXT") == 0);
    CHECK(std::strcmp(p->actions()[0].value, "opening") == 0);
    CHECK(p->actions()[0].tick == Approx(5));
    p->advance_ticks(3);
    CHECK(p->target(0).translation.x == Approx(3));
    // A mouse enter is not a click.
    p->post(rt::InputEvent::mouse_enter, 0);
    CHECK(p->actions().size() == 1);
}

TEST_CASE("rt: ONANIMFINISHED chains animations; action delays") {
    Played p(doc(pos_anim("", "0 10", "[0 0 0] [10 0 0]") +
                 "<Animation Name=\"b\" Target=\"SPATH:MODEL/lid\" Active=\"0\"><Timeline>0 10</Timeline>"
                 "<PosInterpolator Name=\"p\">[0 0 0] [0 10 0]</PosInterpolator></Animation>\n"
                 "<Sensor Name=\"chain\"><Condition Target=\"ANIM:a\" Event=\"ONANIMFINISHED\"/>"
                 "<Action Target=\"ANIM:b\" Type=\"ACTIVATE\"/>"
                 "<Action Type=\"DOACTION\" Value=\"done\" Delay=\"3\"/></Sensor>\n"));
    p->seek(15);
    CHECK(p->animation(0).finished);
    CHECK(p->target(1).translation.y == Approx(5));  // b started at tick 10
    REQUIRE(p->actions().size() == 1);
    CHECK(std::strcmp(p->actions()[0].type_name, "DOACTION") == 0);
    CHECK(p->actions()[0].tick == Approx(13));
    p->seek(25);
    CHECK(p->target(1).translation.y == Approx(10));
    CHECK(p->animation(1).finished);
}

TEST_CASE("rt: level conditions and Invert") {
    Played p(doc(pos_anim("Loop=\"1\"", "0 10", "[0 0 0] [10 0 0]") +
                 "<Sensor Name=\"stop\"><Condition Target=\"SPATH:MODEL/box\" Event=\"ONLCLICK\"/>"
                 "<Condition Target=\"ANIM:a\" Event=\"ONANIMRUNNING\"/>"
                 "<Action Target=\"ANIM:a\" Type=\"DEACTIVATE\"/></Sensor>\n"
                 "<Sensor Name=\"go\"><Condition Target=\"SPATH:MODEL/box\" Event=\"ONLCLICK\"/>"
                 "<Condition Target=\"ANIM:a\" Event=\"ONANIMRUNNING\" Invert=\"1\"/>"
                 "<Action Target=\"ANIM:a\" Type=\"CONTINUE\"/></Sensor>\n"));
    p->advance_ticks(3);
    p->post(rt::InputEvent::click, 0);  // stops (the "go" sensor sees it stopped only on the next click)
    p->advance_ticks(4);
    CHECK(p->target(0).translation.x == Approx(3));
    p->post(rt::InputEvent::click, 0);  // continues
    p->advance_ticks(2);
    CHECK(p->target(0).translation.x == Approx(5));
}

TEST_CASE("rt: step interpolators hold key k on [t_k, t_k+1]") {
    Played p(doc("<Animation Name=\"sw\"><Timeline>0 10 20</Timeline>"
                 "<SegSwitchInterpolator Name=\"s\">\"SPATH:MODEL/a\" \"SPATH:MODEL/b\" \"SPATH:MODEL/c\"</SegSwitchInterpolator>"
                 "</Animation>\n"));
    auto shown = [&](double t) {
        p->seek(t);
        return std::string(p.program->string(p->animation(0).seg_switch));
    };
    CHECK(shown(0) == "SPATH:MODEL/a");
    CHECK(shown(10) == "SPATH:MODEL/a");
    CHECK(shown(10.5) == "SPATH:MODEL/b");
    CHECK(shown(19.5) == "SPATH:MODEL/b");
    CHECK(shown(20) == "SPATH:MODEL/c");  // finished at its end: the last key (player.cpp)
    CHECK(shown(21) == "SPATH:MODEL/c");
}

TEST_CASE("rt: colour, scale and morph") {
    Played p(doc("<Animation Name=\"a\" Target=\"SPATH:MODEL/box\"><Timeline>0 10</Timeline>"
                 "<ColorInterpolator Name=\"c\" GeomType=\"faces\">[0 0 0] [1 0.5 0]</ColorInterpolator>"
                 "<ScaleInterpolator Name=\"s\">[1 1 1] [3 1 1]</ScaleInterpolator>"
                 "<VertexMorphInterpolator Name=\"m\">\"SPATH:0\" \"SPATH:1\"</VertexMorphInterpolator>"
                 "</Animation>\n"));
    p->seek(5);
    const rt::TargetState& t = p->target(0);
    REQUIRE(p->colors(t).size() == 1);
    CHECK(p->colors(t)[0].rgb.x == Approx(0.5));
    CHECK(p->colors(t)[0].rgb.y == Approx(0.25));
    CHECK(t.scale.x == Approx(2));
    CHECK(std::string(p.program->string(t.vertex_morph.from)) == "SPATH:0");
    CHECK(std::string(p.program->string(t.vertex_morph.to)) == "SPATH:1");
    CHECK(t.vertex_morph.weight == Approx(0.5));
}

TEST_CASE("rt: trail points per integer tick, minus the pivot") {
    Played p(doc("<TargetObject Name=\"b\" Path=\"SPATH:MODEL/box\" Pivot=\"1 0 0\"/>\n"
                 "<Animation Name=\"a\" Target=\"TOB:b\"><Timeline>0 4</Timeline>"
                 "<TrailInterpolator Name=\"t\" Type=\"full\">[0 0 0] [4 0 0]</TrailInterpolator></Animation>\n"));
    p->seek(2);
    const rt::TargetState& t = p->target(0);
    REQUIRE(p->trails(t).size() == 1);
    const rt::TrailState& tr = p->trails(t)[0];
    CHECK(tr.first == 0);
    CHECK(tr.last == 5);  // ticks 0..4
    CHECK(p->trail_point(tr, 3).x == Approx(2));  // 3 - pivot 1
    CHECK(t.translation.x == Approx(0));          // a trail does not move its target
}

TEST_CASE("rt: axis rotation about the pivot, composed matrix") {
    Played p(doc("<TargetObject Name=\"d\" Path=\"SPATH:MODEL/door\" Pivot=\"1 0 0\"/>\n"
                 "<Animation Name=\"a\" Target=\"TOB:d\"><Timeline>0 10</Timeline>"
                 "<AxisRotInterpolator Name=\"r\">0 90</AxisRotInterpolator></Animation>\n"));
    p->seek(10);
    const rt::Vec3 v = rt::transform(p->target(0).matrix, {2, 0, 0});
    CHECK(v.x == Approx(1));
    CHECK(v.y == Approx(1));
}

TEST_CASE("rt: a nested Delay counts from the parent's start, the same at start and on RESTART") {
    // Parent Delay 10; child a Delay 3 (below its parent's: starts with it), child b Delay 14 (4 after it).
    Played p(doc("<Animation Name=\"g\" Delay=\"10\">"
                 "<Animation Name=\"a\" Target=\"SPATH:MODEL/a\" Delay=\"3\"><Timeline>0 10</Timeline>"
                 "<PosInterpolator Name=\"p\">[0 0 0] [10 0 0]</PosInterpolator></Animation>"
                 "<Animation Name=\"b\" Target=\"SPATH:MODEL/b\" Delay=\"14\"><Timeline>0 10</Timeline>"
                 "<PosInterpolator Name=\"p\">[0 0 0] [10 0 0]</PosInterpolator></Animation>"
                 "</Animation>\n"));
    p->seek(8);  // the parent waits until 10: nothing runs (the old clock started a at 3)
    CHECK(p->target(0).translation.x == Approx(0));
    CHECK(!p->animation(1).running);
    p->seek(15);
    CHECK(p->target(0).translation.x == Approx(5));  // a from 10
    CHECK(p->target(1).translation.x == Approx(1));  // b from 14
    p->restart(0);  // at 15: the same offsets, from now (RESTART does not repeat the parent's own Delay)
    p->advance_ticks(6);
    CHECK(p->target(0).translation.x == Approx(6));
    CHECK(p->target(1).translation.x == Approx(2));
}

TEST_CASE("rt: running from the first tick, not before (reference 6.1)") {
    Played p(doc(pos_anim("", "5 15", "[0 0 0] [10 0 0]") +
                 "<Sensor Name=\"s\"><Condition Target=\"ANIM:a\" Event=\"ONANIMRUNNING\"/>"
                 "<Action Type=\"INFOTEXT\" Value=\"on\"/></Sensor>\n"));
    p->seek(4);
    CHECK(!p->animation(0).running);
    CHECK(p->actions().empty());
    p->seek(6);
    CHECK(p->animation(0).running);
    REQUIRE(p->actions().size() == 1);
    CHECK(p->actions()[0].tick == Approx(5));  // the level sensor fires exactly at t_0
    CHECK(p->target(0).translation.x == Approx(1));
}

TEST_CASE("rt: a looping timeline that starts late has no dead stretch") {
    Played p(doc(pos_anim("Loop=\"1\"", "5 15", "[0 0 0] [10 0 0]")));
    CHECK(x_at(p, 12) == Approx(7));
    CHECK(x_at(p, 17) == Approx(2));  // second cycle 2 ticks in (HOOPS: tick 2 of 0..15, nothing applied)
    CHECK(x_at(p, 25) == Approx(0));  // a new cycle starts at its first tick
}

TEST_CASE("rt: AccelTime eases the first interval only") {
    // Ticks 0 10 20, AccelTime 4: first interval v = 10 / 8 = 1.25, tick 2 -> 0.625; the second is linear.
    Played p(doc(pos_anim("AccelTime=\"4\"", "0 10 20", "[0 0 0] [10 0 0] [20 0 0]")));
    CHECK(x_at(p, 2) == Approx(0.625));
    CHECK(x_at(p, 6) == Approx(5));
    CHECK(x_at(p, 15) == Approx(15));
}

TEST_CASE("rt: timeline b and t are velocity curves; the Timeline's curve is the keys' fallback") {
    // Keys with their own l: the timeline's b maps time to position by the 6.6 spline through
    // p_j = j at ticks 0 10 30: on 0..10 tangents 1 and 2/3 (0.5 and 1 times the timing
    // corrections 2 and 2/3), so at f = 0.5: 0.5 + 0.125 - 0.125 * 2/3 = 0.541667.
    Played v(doc(timed_anim("b", "0 10 30", "[l 0 0 0] [l 1 0 0] [l 2 0 0]")));
    CHECK(x_at(v, 5) == Approx(0.541667).epsilon(1e-5));
    CHECK(x_at(v, 10) == Approx(1));
    // On 10..30 (f = 0.5 at 20): tangents 4/3 and 1: 1 + 0.5 + (4/3) * 0.125 - 0.125 = 1.541667.
    CHECK(x_at(v, 20) == Approx(1.541667).epsilon(1e-5));
    // t with 0 0 0 is the same curve.
    Played t(doc(timed_anim("t", "0 10 30", "[l 0 0 0] [l 1 0 0] [l 2 0 0]")));
    CHECK(x_at(t, 5) == Approx(0.541667).epsilon(1e-5));
    // Keys without a curve take the timeline's as their space curve (and time stays linear):
    // keys 0 10 30 at ticks 0 10 20 with b: 4.375 at tick 5, as "[b ...]" keys give.
    Played f(doc(timed_anim("b", "0 10 20", "[0 0 0] [10 0 0] [30 0 0]")));
    CHECK(x_at(f, 5) == Approx(4.375));
}

TEST_CASE("rt: camera roles drive the scene camera (reference 6.11)") {
    // POSITION: the position moves to the key, the target by the same amount.
    Played p(doc("<Animation Name=\"a\" Target=\"SPATH:SCENE/POSITION\"><Timeline>0 10</Timeline>"
                 "<PosInterpolator Name=\"p\">[0 0 -5] [2 0 -5]</PosInterpolator></Animation>\n"
                 "<Animation Name=\"r\" Target=\"SPATH:SCENE/TARGET\" Active=\"0\"><Timeline>0 10</Timeline>"
                 "<QuatRotInterpolator Name=\"q\">[0 0.7071068 0 0.7071068] [0 0.7071068 0 0.7071068]</QuatRotInterpolator>"
                 "</Animation>\n"
                 "<Animation Name=\"s\" Target=\"SPATH:SCENE/POSITION\" Active=\"0\"><Timeline>0 10</Timeline>"
                 "<ScaleInterpolator Name=\"s\">[8 3 0] [8 3 0]</ScaleInterpolator></Animation>\n"));
    p->seek(5);
    const rt::CameraState& c = p->camera();
    CHECK(c.position.x == Approx(1));
    CHECK(c.target.x == Approx(1));  // default target (0 0 0) moved by +1 in x
    CHECK(c.target.z == Approx(0));
    CHECK(c.changed);
    // TARGET with a quarter turn about y: local z (0 0 1) -> (1 0 0); distance 5 kept:
    // position := target - 5 * (1 0 0).
    p->seek(10);  // position (2 0 -5), target (2 0 0)
    p->activate(1);
    CHECK(c.position.x == Approx(-3));
    CHECK(c.position.z == Approx(0).epsilon(1e-5));
    CHECK(c.up.y == Approx(1));
    // POSITION scale: distance 8 along the view direction (1 0 0), field 8 x 3.
    p->activate(2);
    CHECK(c.target.x == Approx(5));
    CHECK(c.field[0] == Approx(8));
    CHECK(c.field[1] == Approx(3));
}

TEST_CASE("rt: sub-targets, attribute and segment switches, trail changes are read back") {
    Played p(doc("<TargetObject Name=\"b\" Path=\"SPATH:MODEL/box\">"
                 "<SubTarget Name=\"top\" Type=\"FACES\" Indices=\"2 5\"/></TargetObject>\n"
                 "<Animation Name=\"a\" Target=\"TOB:b\"><Timeline>0 10</Timeline>"
                 "<AttSwitchInterpolator Name=\"s\">\"SPATH:MODEL/styles/red\" \"SPATH:MODEL/styles/blue\"</AttSwitchInterpolator>"
                 "<SegMoveInterpolator Name=\"m\">\"SPATH:MODEL/left/box\" \"SPATH:MODEL/right/box\"</SegMoveInterpolator>"
                 "<TrailInterpolator Name=\"t\">[0 0 0] [10 0 0]</TrailInterpolator></Animation>\n"));
    const rt::TargetState& t = p->target(0);
    REQUIRE(p->sub_targets(t).size() == 1);
    const rt::SubTargetState& st = p->sub_targets(t)[0];
    CHECK(std::string(st.name) == "top");
    CHECK(st.type == 1);  // FACES
    REQUIRE(st.indices.size() == 2);
    CHECK(st.indices[1] == 5);
    p->seek(5);
    CHECK(std::string(p.program->string(t.attribute)) == "SPATH:MODEL/styles/red");
    CHECK(std::string(p.program->string(t.segment)) == "SPATH:MODEL/left/box");
    p->advance_ticks(5.5);  // past the end: the last keys
    CHECK(std::string(p.program->string(t.attribute)) == "SPATH:MODEL/styles/blue");
    CHECK(std::string(p.program->string(t.segment)) == "SPATH:MODEL/right/box");
    CHECK((t.changed & rt::changed_attribute) != 0);
    CHECK((t.changed & rt::changed_segment) != 0);
    // A forward trail shows [current tick, end]: it shrank from [5, 11) to [10, 11).
    CHECK((t.changed & rt::changed_trail) != 0);
    CHECK(p->trails(t)[0].first == 10);
    p->advance_ticks(1);
    CHECK((t.changed & (rt::changed_attribute | rt::changed_segment | rt::changed_trail)) == 0);
}

TEST_CASE("rt: forward playback of linear and slerped channels is exactly a seek to the same tick") {
    // The common channels read each key segment once (state.h Path): moving
    // on by one segment, skipping segments, looping back and seeking back
    // must all give what a fresh seek gives, to the bit.
    Played p(doc("<Animation Name=\"a\" Target=\"SPATH:MODEL/box\" Loop=\"1\"><Timeline>0 2 3 7 8 12</Timeline>"
                 "<PosInterpolator Name=\"p\">[0 0 0] [1 2 3] [4 -1 0.5] [2 2 2] [0 1 0] [3 3 3]</PosInterpolator>"
                 "<QuatRotInterpolator Name=\"q\">[0 0 0 1] [0 0 0.7071068 0.7071068] [0 0 -0.7071068 -0.7071068] "
                 "[0.5 0.5 0.5 0.5] [0.5 0.5 0.5000001 0.4999999] [0 1 0 0]</QuatRotInterpolator>"
                 "<ScaleInterpolator Name=\"s\">[1 1 1] [2 2 2] [1 3 1] [0.5 0.5 0.5] [1 1 1] [2 1 2]</ScaleInterpolator>"
                 "</Animation>\n"));
    const auto same = [](const rt::TargetState& a, const rt::TargetState& b) {
        return std::memcmp(&a.translation, &b.translation, sizeof a.translation) == 0 &&
               std::memcmp(&a.rotation, &b.rotation, sizeof a.rotation) == 0 &&
               std::memcmp(&a.scale, &b.scale, sizeof a.scale) == 0 &&
               std::memcmp(a.matrix.m, b.matrix.m, sizeof a.matrix.m) == 0;
    };
    auto q = rt::Player::create(*p.program);
    REQUIRE(q.has_value());
    for (const double step : {0.25, 1.0, 3.0, 0.5}) {
        p->seek(0);
        for (double t = step; t < 40; t += step) {
            p->advance_ticks(step);
            q->seek(t);
            CHECK_MESSAGE(same(p->target(0), q->target(0)), "step " << step << " tick " << t);
        }
    }
    for (const double t : {30.0, 5.0, 4.5, 17.0, 0.0, 11.9}) {  // backwards and forwards on one player
        q->seek(t);
        auto r = rt::Player::create(*p.program);
        REQUIRE(r.has_value());
        r->seek(t);
        CHECK_MESSAGE(same(q->target(0), r->target(0)), "tick " << t);
    }
}

// A call's events (reliability.md §7 B.7): each found through the clock's
// queues, so a call with thousands of them costs thousands of queue steps,
// not thousands of passes over every animation; they still happen at their
// own ticks and in order.
TEST_CASE("rt: thousands of animations that end at different ticks finish in one call, each at its tick") {
    constexpr int n = 3000;
    std::string body;
    for (int i = 1; i <= n; ++i) {
        const std::string k = std::to_string(i);
        body += "<Animation Name=\"a" + k + "\" Target=\"SPATH:MODEL/p" + k + "\"><Timeline>0 " + k +
                "</Timeline><PosInterpolator>[0 0 0] [" + k + " 0 0]</PosInterpolator></Animation>\n";
        body += "<Sensor><Condition Target=\"ANIM:a" + k + "\" Event=\"ONANIMFINISHED\"/><Action Type=\"DOACTION\" Value=\"" +
                k + "\"/></Sensor>\n";
    }
    Played p(doc(body));
    p->advance_ticks(n + 1);
    REQUIRE(p->actions().size() == n);
    for (int i = 1; i <= n; ++i) {
        const rt::HostAction& h = p->actions()[static_cast<std::size_t>(i - 1)];
        CHECK(h.tick == i);
        CHECK(std::string(h.value) == std::to_string(i));
        CHECK(p->animation(static_cast<std::uint32_t>(i - 1)).finished);
        CHECK(p->target(static_cast<std::uint32_t>(i - 1)).translation.x == i);
    }
    // The same from a seek, and each animation's end shown a tick before it.
    p->clear_actions();
    p->seek(n / 2 + 0.5);
    CHECK(p->actions().size() == n / 2);
    CHECK_FALSE(p->animation(n / 2).finished);
    CHECK(p->target(n / 2).translation.x == Approx(n / 2 + 0.5));
}

// The same in a large program: thousands of chains of restarts spend the
// call's bound in events, each found in O(log n). When every event passed
// over every animation (the runtime of a77a6d4), one such call of this
// program took 26.6 s (release; 24 ms at the clock of 6af7157): ctest's
// TIMEOUT for the unit tests (tests/cmake) is the guard, not a time measured here.
TEST_CASE("rt: thousands of animations restarted by their own ends stop each call at the bound") {
    constexpr int n = 4000;
    std::string body;
    for (int i = 0; i < n; ++i) {
        const std::string k = std::to_string(i);
        body += "<Animation Name=\"a" + k + "\" Target=\"SPATH:MODEL/p" + k +
                "\"><Timeline>0</Timeline><PosInterpolator>[1 0 0]</PosInterpolator></Animation>\n";
        body += "<Sensor><Condition Target=\"ANIM:a" + k + "\" Event=\"ONANIMFINISHED\"/><Action Target=\"ANIM:a" + k +
                "\" Type=\"RESTART\"/></Sensor>\n";
    }
    Played p(doc(body));
    for (int call = 0; call < 3; ++call) {
        p->advance_ticks(10);
        CHECK(p->tick() == 0);  // every event is at tick 0: the clock cannot move
    }
    for (std::uint32_t i = 0; i < n; i += 999) CHECK(p->target(i).translation.x == 1);
}

TEST_CASE("rt: a level-only sensor fires on each rise of its conditions, whoever changed them") {
    // b waits 5 ticks and runs 10; "up" fires when it starts running, "down"
    // when it is not running (at tick 0, and once it finished); "armed" when
    // sensor "late" (armed by its own delay of 7) is active.
    Played p(doc(pos_anim("", "0 10", "[0 0 0] [10 0 0]") +
                 "<Animation Name=\"b\" Target=\"SPATH:MODEL/lid\" Delay=\"5\"><Timeline>0 10</Timeline>"
                 "<PosInterpolator>[0 0 0] [0 10 0]</PosInterpolator></Animation>\n"
                 "<Sensor Name=\"up\"><Condition Target=\"ANIM:b\" Event=\"ONANIMRUNNING\"/>"
                 "<Action Type=\"DOACTION\" Value=\"up\"/></Sensor>\n"
                 "<Sensor Name=\"down\"><Condition Target=\"ANIM:b\" Event=\"ONANIMRUNNING\" Invert=\"1\"/>"
                 "<Action Type=\"DOACTION\" Value=\"down\"/></Sensor>\n"
                 "<Sensor Name=\"late\" Delay=\"7\"><Condition Target=\"SPATH:MODEL/box\" Event=\"ONLCLICK\"/>"
                 "<Action Target=\"ANIM:b\" Type=\"RESTART\"/></Sensor>\n"
                 "<Sensor Name=\"armed\"><Condition Target=\"SSR:late\" Event=\"ONSENSORACTIVE\"/>"
                 "<Action Type=\"DOACTION\" Value=\"armed\"/></Sensor>\n"));
    p->seek(20);
    const auto seen = [&] {
        std::string out;
        for (const rt::HostAction& h : p->actions()) out += std::string(h.value) + "@" + std::to_string(static_cast<int>(h.tick)) + " ";
        return out;
    };
    CHECK(seen() == "down@0 up@5 armed@7 down@15 ");
    // A click restarts b (through "late"): it runs again at once, and ends 10 ticks later.
    p->clear_actions();
    p->post(rt::InputEvent::click, 0);
    p->advance_ticks(12);
    CHECK(seen() == "up@20 down@30 ");
}

// A call's bound on events (player.h): a chain of events that feed each
// other stops the call, which returns; the events still due wait for the next.
TEST_CASE("rt: an animation restarted by its own end stops a call at the bound, and the next call goes on") {
    const std::string restart_on_end =
        "<Sensor><Condition Target=\"ANIM:a\" Event=\"ONANIMFINISHED\"/><Action Target=\"ANIM:a\" Type=\"RESTART\"/></Sensor>\n";
    SUBCASE("of length 0: every event is at tick 0, so the clock cannot move") {
        Played p(doc(pos_anim("", "0", "[1 0 0]") + restart_on_end));
        p->advance_ticks(10);
        CHECK(p->tick() == 0);
        CHECK(p->target(0).translation.x == 1);
        p->seek(5);
        CHECK(p->tick() == 0);
    }
    SUBCASE("of length 2: each call stops after as many restarts as the bound allows, then the next continues") {
        Played p(doc(pos_anim("", "0 2", "[0 0 0] [2 0 0]") + restart_on_end));
        p->advance_ticks(1e7);
        const double first = p->tick();
        CHECK(first > 1000);
        CHECK(first < 1e7);
        CHECK(std::fmod(first, 2) == 0);  // it stopped at a restart
        p->advance_ticks(1.5);
        CHECK(p->tick() == first + 1.5);
        CHECK(p->target(0).translation.x == Approx(1.5));
    }
}
