// Lowering (compiler/src/lower/): small documents in, the compiled buffer
// checked field by field through the generated accessors.
#include "hsfanim/lower/lower.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/model/load.h"

namespace {

namespace fb = hsfanim::fb;
using hsfanim::diag::Code;
using hsfanim::diag::DiagnosticSink;
using hsfanim::diag::SinkOptions;

struct Compiled {
    std::optional<std::vector<std::uint8_t>> bytes;
    std::size_t errors = 0;
    std::vector<Code> codes;  // every diagnostic reported

    [[nodiscard]] const fb::Document& doc() const {
        REQUIRE(bytes.has_value());
        return *fb::GetDocument(bytes->data());
    }
};

// Loads, checks and lowers `xml` as the compile command does (lowering only
// when the checks leave no error).
Compiled compile(std::string_view xml, const SinkOptions& options = {}) {
    DiagnosticSink sink(options);
    Compiled out;
    if (auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink)) {
        (void)hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink);
        if (!sink.has_errors()) {
            const hsfanim::check::Resolved resolved = hsfanim::check::resolve(*doc);
            out.bytes = hsfanim::lower::lower(*doc, resolved, hsfanim::lower::LowerOptions{}, sink);
        }
    }
    out.errors = sink.errors();
    for (const auto& d : sink.diagnostics()) out.codes.push_back(d.code);
    return out;
}

// Compiles a document that must compile.
Compiled ok(std::string_view xml) {
    Compiled c = compile(xml);
    REQUIRE(c.errors == 0);
    REQUIRE(c.bytes.has_value());
    flatbuffers::Verifier verifier(c.bytes->data(), c.bytes->size());
    REQUIRE(fb::VerifyDocumentBuffer(verifier));
    return c;
}

std::string str(const flatbuffers::String* s) {
    return s == nullptr ? std::string() : s->str();
}

std::vector<float> floats(const flatbuffers::Vector<float>* v) {
    return v == nullptr ? std::vector<float>{} : std::vector<float>(v->begin(), v->end());
}

std::vector<std::uint32_t> u32s(const flatbuffers::Vector<std::uint32_t>* v) {
    return v == nullptr ? std::vector<std::uint32_t>{} : std::vector<std::uint32_t>(v->begin(), v->end());
}

std::vector<std::string> table_strings(const fb::Document& d) {
    std::vector<std::string> out;
    if (d.strings() != nullptr) {
        for (const auto* s : *d.strings()) out.push_back(s->str());
    }
    return out;
}

}  // namespace

TEST_CASE("lower: the root carries identifier, format version and the Animdef's attributes") {
    const Compiled c = ok(R"(<Animdef Name="show" Version="1.0" Vendor="ACME" TicksPerSecond="25" Delay="5"
                                     File="stage.hsf"/>)");
    CHECK(fb::DocumentBufferHasIdentifier(c.bytes->data()));
    const fb::Document& d = c.doc();
    CHECK(d.format_version()->major() == hsfanim::lower::format_major);
    CHECK(d.format_version()->minor() == hsfanim::lower::format_minor);
    CHECK(str(d.name()) == "show");
    CHECK(str(d.version()) == "1.0");
    CHECK(str(d.vendor()) == "ACME");
    CHECK(d.ticks_per_second() == 25);
    CHECK(d.delay() == 5);
    CHECK(str(d.file()) == "stage.hsf");
    CHECK(d.targets() == nullptr);  // empty vectors are not written
    CHECK(d.animations() == nullptr);
}

TEST_CASE("lower: defaults are the format's, and are not written") {
    const Compiled c = ok("<Animdef/>");
    CHECK(c.doc().ticks_per_second() == 10);
    CHECK(c.doc().delay() == 0);
    CHECK(c.doc().name() == nullptr);
}

TEST_CASE("lower: targets are deduplicated by resolved descriptor") {
    const Compiled c = ok(R"(<Animdef>
  <TargetObject Name="lid" Path="SPATH:MODEL/box/lid" Pivot="0 -1 0" Collision="1"
                Rotation="0 0 0.382683 0.923880" Scale="1 1 2">
    <SubTarget Name="edge" Type="EDGES" Indices="3 4"/>
  </TargetObject>
  <Animation Name="a" Target="SPATH:MODEL/box/lid"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
  <Animation Name="b" Target="TOB:lid"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
  <Animation Name="c" Target="SPATH: MODEL/other"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
  <Animation Name="d" Target="SPATH:MODEL/other"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
  <Animation Name="e" Target="TID:17"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
  <Animation Name="f" Target="SPATH:SCENE/POSITION"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
</Animdef>)");
    const fb::Document& d = c.doc();
    REQUIRE(d.targets()->size() == 4);
    const fb::Target* lid = d.targets()->Get(0);
    CHECK(lid->kind() == fb::TargetKind::Spath);
    CHECK(str(lid->descriptor()) == "MODEL/box/lid");
    CHECK(str(lid->name()) == "lid");
    CHECK(lid->pivot()->y() == -1.0F);
    CHECK(lid->collision());
    CHECK(lid->scale()->z() == 2.0F);
    const fb::Quat* q = lid->rotation();
    CHECK(std::fabs(std::sqrt(q->x() * q->x() + q->y() * q->y() + q->z() * q->z() + q->w() * q->w()) - 1) <
          1e-6);
    REQUIRE(lid->sub_targets()->size() == 1);
    CHECK(lid->sub_targets()->Get(0)->type() == fb::SubTargetType::Edges);
    CHECK(u32s(lid->sub_targets()->Get(0)->indices()) == std::vector<std::uint32_t>{3, 4});

    CHECK(str(d.targets()->Get(1)->descriptor()) == "MODEL/other");
    CHECK(d.targets()->Get(1)->name() == nullptr);
    CHECK(d.targets()->Get(2)->kind() == fb::TargetKind::Tid);
    CHECK(d.targets()->Get(2)->id() == 17);
    CHECK(d.targets()->Get(3)->camera() == fb::CameraRole::Position);
    CHECK(str(d.targets()->Get(3)->descriptor()) == "SCENE");

    const auto target = [&](unsigned i) { return d.animations()->Get(i)->target(); };
    CHECK(target(0) == 0);  // SPATH of the TargetObject's path
    CHECK(target(1) == 0);  // TOB:lid
    CHECK(target(2) == 1);  // "SPATH: MODEL/other"
    CHECK(target(3) == 1);  // "SPATH:MODEL/other"
    CHECK(target(4) == 2);
    CHECK(target(5) == 3);
}

TEST_CASE("lower: instances share their source's timeline and interpolators, on their own target") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="early" Target="SPATH:MODEL/g0" InstanceOf="swing" Delay="2"/>
  <Animation Name="swing" Target="SPATH:MODEL/g1" Active="0"><Timeline>0 10 20</Timeline>
    <AxisRotInterpolator Modifiers="[v 0 2 0]">0 60 0</AxisRotInterpolator>
    <ScaleInterpolator>[1 1 1] [2 2 2] [1 1 1]</ScaleInterpolator></Animation>
  <Animation Name="late" Target="SPATH:MODEL/g2" InstanceOf="swing"/>
</Animdef>)");
    const fb::Document& d = c.doc();
    REQUIRE(d.animations()->size() == 3);
    CHECK(d.timelines()->size() == 1);      // stored once
    CHECK(d.interpolators()->size() == 2);  // stored once
    const fb::Animation* early = d.animations()->Get(0);
    const fb::Animation* swing = d.animations()->Get(1);
    const fb::Animation* late = d.animations()->Get(2);
    CHECK(swing->instance_of() == -1);
    CHECK(swing->active() == false);
    for (const fb::Animation* i : {early, late}) {
        CHECK(i->instance_of() == 1);
        CHECK(i->timeline() == swing->timeline());
        CHECK(i->first_interpolator() == swing->first_interpolator());
        CHECK(i->interpolator_count() == 2);
        CHECK(i->active());  // Active does not carry over
    }
    CHECK(early->delay() == 2);
    CHECK(early->target() != swing->target());
    CHECK(late->target() != swing->target());
    CHECK(late->target() != early->target());
    // The axis is normalised.
    const fb::Vec3* axis = d.interpolators()->Get(0)->axis();
    CHECK(axis->x() == 0.0F);
    CHECK(axis->y() == 1.0F);
}

TEST_CASE("lower: string keys share one table, each distinct string once") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/w"><Timeline>0 1 2</Timeline>
    <SegSwitchInterpolator>"SPATH:MODEL/f1" "SPATH:MODEL/f2" "SPATH:MODEL/f1"</SegSwitchInterpolator>
    <AttSwitchInterpolator>"SPATH:MODEL/f2" "" "SPATH:MODEL/f1"</AttSwitchInterpolator>
    <InstanceCreateInterpolator>"SPATH:MODEL/c$$SPATH:MODEL/f1$$faces = red"</InstanceCreateInterpolator>
  </Animation>
</Animdef>)");
    const fb::Document& d = c.doc();
    CHECK(table_strings(d) ==
          std::vector<std::string>{"SPATH:MODEL/f1", "SPATH:MODEL/f2", "", "SPATH:MODEL/c", "faces = red"});
    CHECK(u32s(d.interpolators()->Get(0)->strings()) == std::vector<std::uint32_t>{0, 1, 0});
    CHECK(u32s(d.interpolators()->Get(1)->strings()) == std::vector<std::uint32_t>{1, 2, 0});
    const fb::Interpolator* create = d.interpolators()->Get(2);
    CHECK(create->kind() == fb::InterpolatorKind::InstanceCreate);
    CHECK(create->key_count() == 1);
    CHECK(u32s(create->strings()) == std::vector<std::uint32_t>{3, 0, 4});
    CHECK(create->values() == nullptr);
}

TEST_CASE("lower: values are flat floats with the kind's stride; quaternions are unit") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/x"><Timeline>0 10</Timeline>
    <PosInterpolator>* [1 2 3]</PosInterpolator>
    <QuatRotInterpolator>* [0 0 0 2]</QuatRotInterpolator>
    <MatrixInterpolator>[1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1]
                        [1 0 0 0 0 1 0 0 0 0 1 0 5 0 0 1]</MatrixInterpolator>
  </Animation>
</Animdef>)");
    const fb::Document& d = c.doc();
    const fb::Interpolator* pos = d.interpolators()->Get(0);
    CHECK(pos->key_count() == 2);
    CHECK(floats(pos->values()) == std::vector<float>{0, 0, 0, 1, 2, 3});
    REQUIRE(pos->modifiers() != nullptr);
    CHECK(pos->modifiers()->Get(0)->flags() == fb::KeyFlags::Hold);
    CHECK(pos->modifiers()->Get(1)->flags() == fb::KeyFlags::NONE);
    CHECK(pos->direction() == nullptr);  // the default direction (0 1 0) is not written
    CHECK(pos->axis() == nullptr);
    // A hold key without numbers stores the identity; [0 0 0 2] is normalised.
    CHECK(floats(d.interpolators()->Get(1)->values()) == std::vector<float>{0, 0, 0, 1, 0, 0, 0, 1});
    CHECK(d.interpolators()->Get(2)->values()->size() == 32);
    CHECK(d.interpolators()->Get(2)->values()->Get(28) == 5.0F);
}

TEST_CASE("lower: modifiers resolve key over interpolator, and vectors exist only where used") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/x"><Timeline Modifiers="b">0 10 [l 20] [[t 0.5 0 0] 30]</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0] [2 0 0] [3 0 0]</PosInterpolator>
    <PosInterpolator Modifiers="[ea] b">[0 0 0] [d 1 0 0] [[t 0 -0.25 0.5] 2 0 0] [3 0 0]</PosInterpolator>
    <QuatRotInterpolator Modifiers="[es 2]">
      [0 0 0 1] [l 1 0 0 0] [[es 1] 0 0 0 1] [0 0 0 1]
    </QuatRotInterpolator>
  </Animation>
</Animdef>)");
    const fb::Document& d = c.doc();
    const fb::Timeline* t = d.timelines()->Get(0);
    REQUIRE(t->modifiers() != nullptr);
    CHECK(t->modifiers()->Get(0)->curve() == fb::Curve::Hermite);  // the Timeline's Modifiers
    CHECK(t->modifiers()->Get(2)->curve() == fb::Curve::Linear);   // the entry's own
    CHECK(t->modifiers()->Get(3)->curve() == fb::Curve::Tcb);
    REQUIRE(t->tcb() != nullptr);
    CHECK(t->tcb()->Get(3)->tension() == 0.5F);
    CHECK(t->tcb()->Get(0)->tension() == 0.0F);

    const fb::Interpolator* plain = d.interpolators()->Get(0);
    CHECK(plain->modifiers() == nullptr);
    CHECK(plain->tcb() == nullptr);
    CHECK(plain->spins() == nullptr);

    const fb::Interpolator* eased = d.interpolators()->Get(1);
    REQUIRE(eased->modifiers() != nullptr);
    CHECK(eased->modifiers()->Get(0)->curve() == fb::Curve::Hermite);
    CHECK(eased->modifiers()->Get(1)->curve() == fb::Curve::Discrete);
    CHECK(eased->modifiers()->Get(2)->curve() == fb::Curve::Tcb);
    for (unsigned i = 0; i < 4; ++i) CHECK(eased->modifiers()->Get(i)->flags() == fb::KeyFlags::Ease);
    REQUIRE(eased->tcb() != nullptr);
    CHECK(eased->tcb()->Get(2)->continuity() == -0.25F);
    CHECK(eased->tcb()->Get(2)->bias() == 0.5F);
    CHECK(eased->spins() == nullptr);

    const fb::Interpolator* quat = d.interpolators()->Get(2);
    REQUIRE(quat->spins() != nullptr);
    CHECK(quat->spins()->Get(0) == 2);  // the default's
    CHECK(quat->spins()->Get(2) == 1);  // the key's own
    CHECK(quat->modifiers()->Get(1)->curve() == fb::Curve::Linear);
    CHECK(quat->modifiers()->Get(1)->flags() == fb::KeyFlags::Spins);
}

TEST_CASE("lower: m = k*n keys give keys_per_tick k; fewer keys than ticks give 1") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/x"><Timeline>0 2 8 12</Timeline>
    <AxisRotInterpolator>0 20 40 60 80 100 120 140</AxisRotInterpolator>
    <AxisRotInterpolator>0 90 180</AxisRotInterpolator>
  </Animation>
</Animdef>)");
    CHECK(c.doc().interpolators()->Get(0)->keys_per_tick() == 2);
    CHECK(c.doc().interpolators()->Get(0)->key_count() == 8);
    CHECK(c.doc().interpolators()->Get(1)->keys_per_tick() == 1);
    CHECK(c.doc().interpolators()->Get(1)->key_count() == 3);
}

TEST_CASE("lower: animations in pre-order with parents, subtrees and inherited parameters") {
    const Compiled c = ok(R"(<Animdef>
  <TargetObject Name="door" Path="SPATH:MODEL/door">
    <Animation Name="open" Loop="3" Delay="4">
      <Timeline>0 10</Timeline>
      <Animation Name="latch" Target="SPATH:MODEL/door/latch">
        <Timeline>0 5</Timeline><AxisRotInterpolator>0 30</AxisRotInterpolator>
        <Animation Name="spring"><Timeline>0 5</Timeline>
          <ScaleInterpolator>[1 1 1] [1 2 1]</ScaleInterpolator></Animation>
      </Animation>
      <Animation Name="hinge" RLoop="1"><Timeline>0 10</Timeline>
        <AxisRotInterpolator>0 90</AxisRotInterpolator></Animation>
    </Animation>
  </TargetObject>
</Animdef>)");
    const fb::Document& d = c.doc();
    REQUIRE(d.animations()->size() == 4);
    const auto a = [&](unsigned i) { return d.animations()->Get(i); };
    CHECK(str(a(0)->name()) == "open");
    CHECK(str(a(1)->name()) == "open/latch");
    CHECK(str(a(2)->name()) == "open/latch/spring");
    CHECK(str(a(3)->name()) == "open/hinge");
    CHECK(a(0)->parent() == -1);
    CHECK(a(1)->parent() == 0);
    CHECK(a(2)->parent() == 1);
    CHECK(a(3)->parent() == 0);
    CHECK(a(0)->child_count() == 2);
    CHECK(a(0)->descendant_count() == 3);
    CHECK(a(1)->child_count() == 1);
    CHECK(a(1)->descendant_count() == 1);
    CHECK(a(3)->descendant_count() == 0);
    // Inheritance: the enclosing TargetObject, then the parent's Target and parameters.
    CHECK(a(0)->target() == 0);
    CHECK(a(3)->target() == 0);
    CHECK(a(2)->target() == a(1)->target());
    CHECK(a(1)->target() == 1);
    for (unsigned i = 0; i < 4; ++i) {
        CHECK(a(i)->loop() == 3);
        CHECK(a(i)->delay() == 4);
    }
    CHECK(a(3)->rloop());
    CHECK_FALSE(a(0)->rloop());
    // "open" has a Timeline but no interpolators; equal Timelines are stored once.
    CHECK(a(0)->timeline() == 0);
    CHECK(a(3)->timeline() == 0);
    CHECK(a(1)->timeline() == 1);
    CHECK(a(2)->timeline() == 1);
    CHECK(d.timelines()->size() == 2);
    CHECK(a(0)->interpolator_count() == 0);
    CHECK(a(2)->first_interpolator() == 1);
    CHECK(a(2)->interpolator_count() == 1);
}

TEST_CASE("lower: sensors keep known events and actions, resolve references, drop unknown types and names") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="door" Target="SPATH:MODEL/door" Active="0"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator>
    <Animation Name="hinge"><Timeline>0 10</Timeline>
      <AxisRotInterpolator>0 90</AxisRotInterpolator></Animation>
  </Animation>
  <Sensor Name="first" Active="0" Delay="3">
    <Condition Target="SPATH:MODEL/button" Event="ONCLICK" IdleOnly="1"/>
    <Condition Target="ANIM:door" Event="ONANINIMRUNNING" Invert="1"/>
    <Action Target="ANIM:door/hinge" Type="ACTIVATE" Value="5" Delay="2"/>
    <Action Type="$beep" Target="whatever" Value="x"/>
    <Action Type="FROBNICATE"/>
    <Action Target="SSR:second" Type="DEACTIVATE"/>
  </Sensor>
  <Sensor Name="second">
    <Condition Target="SSR:first" Event="ONSENSORACTIVATED"/>
    <Action Type="INFOTEXT" Value="hello"/>
  </Sensor>
</Animdef>)");
    const fb::Document& d = c.doc();
    REQUIRE(d.sensors()->size() == 2);
    const fb::Sensor* s = d.sensors()->Get(0);
    // Sensor.name (field 0, deprecated) is not written: SSR:second and SSR:first are indices.
    for (flatbuffers::uoffset_t k = 0; k < 2; ++k) {
        const auto* table = reinterpret_cast<const flatbuffers::Table*>(d.sensors()->Get(k));
        CHECK(table->GetOptionalFieldOffset(flatbuffers::FieldIndexToOffset(0)) == 0);
    }
    CHECK_FALSE(s->active());
    CHECK(s->delay() == 3);
    REQUIRE(s->conditions()->size() == 2);
    CHECK(s->conditions()->Get(0)->event() == fb::Event::OnLClick);
    CHECK(s->conditions()->Get(0)->target_kind() == fb::RefKind::Target);
    CHECK(str(d.targets()->Get(static_cast<unsigned>(s->conditions()->Get(0)->target()))->descriptor()) ==
          "MODEL/button");
    CHECK(s->conditions()->Get(0)->idle_only());
    CHECK(s->conditions()->Get(1)->event() == fb::Event::OnAnimRunning);
    CHECK(s->conditions()->Get(1)->target_kind() == fb::RefKind::Animation);
    CHECK(s->conditions()->Get(1)->target() == 0);
    CHECK(s->conditions()->Get(1)->invert());

    REQUIRE(s->actions()->size() == 3);  // FROBNICATE is dropped
    const fb::Action* activate = s->actions()->Get(0);
    CHECK(activate->type() == fb::ActionType::Activate);
    CHECK(activate->target_kind() == fb::RefKind::Animation);
    CHECK(activate->target() == 1);  // door/hinge
    CHECK(activate->value_delay() == 5);
    CHECK(activate->delay() == 2);
    const fb::Action* user = s->actions()->Get(1);
    CHECK(user->type() == fb::ActionType::User);
    CHECK(str(user->type_name()) == "$beep");
    CHECK(str(user->target_text()) == "whatever");
    CHECK(user->target_kind() == fb::RefKind::None);
    CHECK(str(user->value()) == "x");
    CHECK(s->actions()->Get(2)->target_kind() == fb::RefKind::Sensor);
    CHECK(s->actions()->Get(2)->target() == 1);

    const fb::Sensor* second = d.sensors()->Get(1);
    CHECK(second->conditions()->Get(0)->target_kind() == fb::RefKind::Sensor);
    CHECK(second->conditions()->Get(0)->target() == 0);
    CHECK(second->actions()->Get(0)->type() == fb::ActionType::InfoText);
    CHECK(second->actions()->Get(0)->target() == -1);
}

TEST_CASE("lower: kind-specific parameters are resolved") {
    const Compiled c = ok(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/x"><Timeline>0 10</Timeline>
    <PosInterpolator FollowPath="1" Direction="[2 0 0]">[0 0 0] [1 0 0]</PosInterpolator>
    <ColorInterpolator Type="specular" GeomType="faces, edges">[0 0 0] [1 1 1]</ColorInterpolator>
    <ColorInterpolator>[0 0 0] [1 1 1]</ColorInterpolator>
    <TrailInterpolator Type="full" Weight="3">[0 0 0] [1 0 0]</TrailInterpolator>
    <ColorMorphInterpolator Name="heat" UseFIndex="1">"SPATH:0" "SPATH:1"</ColorMorphInterpolator>
  </Animation>
</Animdef>)");
    const fb::Document& d = c.doc();
    const fb::Interpolator* pos = d.interpolators()->Get(0);
    CHECK(pos->follow_path());
    CHECK(pos->direction()->x() == 1.0F);
    const fb::Interpolator* color = d.interpolators()->Get(1);
    CHECK(color->color_component() == fb::ColorComponent::Specular);
    REQUIRE(color->geom_types()->size() == 2);
    CHECK(color->geom_types()->Get(1)->str() == "edges");
    CHECK(d.interpolators()->Get(2)->geom_types()->Get(0)->str() == "everything");
    const fb::Interpolator* trail = d.interpolators()->Get(3);
    CHECK(trail->trail_type() == fb::TrailType::Full);
    CHECK(trail->trail_weight() == 3);
    CHECK(str(trail->trail_color()) == "lines = white");
    CHECK(str(trail->trail_style()) == "----");
    const fb::Interpolator* morph = d.interpolators()->Get(4);
    CHECK(morph->use_findex());
    CHECK(str(morph->name()) == "heat");
    CHECK(table_strings(d) == std::vector<std::string>{"SPATH:0", "SPATH:1"});
}

TEST_CASE("lower: the same document gives the same bytes") {
    constexpr std::string_view xml = R"(<Animdef Name="d">
  <TargetObject Name="t" Path="SPATH:MODEL/t"/>
  <Animation Name="a" Target="TOB:t" Loop="1"><Timeline>0 [d 5] 10</Timeline>
    <PosInterpolator Modifiers="b">[0 0 0] [1 1 0] [ea 2 0 0]</PosInterpolator>
    <QuatRotInterpolator>[0 0 0 1] [0 0.707107 0 0.707107] [0 1 0 0]</QuatRotInterpolator>
    <SegSwitchInterpolator>"SPATH:MODEL/a" "SPATH:MODEL/b" "SPATH:MODEL/a"</SegSwitchInterpolator>
  </Animation>
  <Animation Name="b" Target="SPATH:MODEL/u" InstanceOf="a"/>
  <Sensor Name="s"><Condition Target="TOB:t" Event="ONLCLICK"/>
    <Action Target="ANIM:b" Type="RESTART"/></Sensor>
</Animdef>)";
    const Compiled first = ok(xml);
    const Compiled second = ok(xml);
    CHECK(*first.bytes == *second.bytes);
}

TEST_CASE("lower: a normalised quaternion written back as floats is kept exactly") {
    // What decompile will rely on: unit input to float precision is not divided again.
    const Compiled c = ok(R"(<Animdef><Animation Name="a" Target="SPATH:MODEL/x"><Timeline>0 10</Timeline>
    <QuatRotInterpolator>[0 0.70710677 0 0.70710677] [0 0 0 1]</QuatRotInterpolator></Animation></Animdef>)");
    CHECK(c.doc().interpolators()->Get(0)->values()->Get(1) == 0.70710677F);
}

TEST_CASE("lower: a downgraded error that breaks the format is refused, not compiled") {
    SinkOptions options;
    options.overrides.emplace_back(Code::KEYS_NOT_MULTIPLE, hsfanim::diag::Severity::warning);
    const Compiled c =
        compile(R"(<Animdef><Animation Name="a" Target="SPATH:MODEL/x"><Timeline>0 10</Timeline>
    <AxisRotInterpolator>0 1 2</AxisRotInterpolator></Animation></Animdef>)",
                options);
    CHECK(c.errors == 0);
    CHECK_FALSE(c.bytes.has_value());
    // The checker's warning, then lowering's refusal under the same code.
    CHECK(std::count(c.codes.begin(), c.codes.end(), Code::KEYS_NOT_MULTIPLE) == 2);
}

TEST_CASE("lower: unresolved references fall back to none when their errors are downgraded") {
    SinkOptions options;
    options.ignore.push_back(Code::TOB_UNRESOLVED);
    options.ignore.push_back(Code::ANIM_UNRESOLVED);
    options.ignore.push_back(Code::EVENT_UNKNOWN);
    const Compiled c = compile(R"(<Animdef><Animation Name="a" Target="TOB:nope"><Timeline>0 10</Timeline>
    <PosInterpolator>[0 0 0] [1 0 0]</PosInterpolator></Animation>
    <Sensor Name="s"><Condition Target="ANIM:zz" Event="ONANIMFINISHED"/><Condition Event="ONFROB"/>
      <Action Target="ANIM:zz" Type="RESET"/></Sensor></Animdef>)",
                               options);
    REQUIRE(c.bytes.has_value());
    const fb::Document& d = c.doc();
    CHECK(d.animations()->Get(0)->target() == -1);
    REQUIRE(d.sensors()->Get(0)->conditions()->size() == 1);
    CHECK(d.sensors()->Get(0)->conditions()->Get(0)->target_kind() == fb::RefKind::None);
    CHECK(d.sensors()->Get(0)->actions()->Get(0)->target() == -1);
}
