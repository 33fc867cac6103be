// hsfanim::raise (compiler/include/hsfanim/raise/raise.h): documents compiled,
// raised back to XML and compiled again to the same bytes; hostile strings
// escaped, or refused where XML cannot carry them; binaries that no document
// compiles to refused with their reason.
#include "hsfanim/raise/raise.h"

#include <doctest/doctest.h>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "../runtime/rt_compile.h"
#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "lint_string.h"
#include "sealed.h"

namespace {

namespace fb = hsfanim::fb;
namespace fbs = flatbuffers;

struct Result {
    std::optional<std::string> xml;
    std::size_t decoded = 0;
    std::string why;
};

Result raise(const std::vector<std::uint8_t>& bytes) {
    hsfanim::rt::Error e;
    const auto program = hsfanim::rt::Program::open(bytes.data(), bytes.size(), &e);
    REQUIRE_MESSAGE(program.has_value(), e.message);
    Result r;
    if (auto raised = hsfanim::raise::raise_xml(*program, &r.why)) {
        r.xml = raised->xml;
        r.decoded = raised->decoded_tracks;
    }
    return r;
}

// Compiles `xml`, raises it, and checks that the XML lints with no error or
// warning and compiles to the same bytes; returns the raised XML.
std::string round_trip(std::string_view xml) {
    const std::vector<std::uint8_t> bytes = rt_test::compile(xml);
    const Result r = raise(bytes);
    REQUIRE_MESSAGE(r.xml.has_value(), r.why);
    const hsfanim::test::LintRun lint = hsfanim::test::lint(*r.xml);
    CHECK_MESSAGE(lint.errors + lint.warnings == 0, lint.text, "\n", *r.xml);
    CHECK_MESSAGE((rt_test::compile(*r.xml) == bytes), *r.xml);
    return *r.xml;
}

// A finished buffer with its integrity trailer: an .hsfa file.
std::vector<std::uint8_t> seal(fbs::FlatBufferBuilder& fbb, fbs::Offset<fb::Document> doc) {
    fb::FinishDocumentBuffer(fbb, doc);
    return test_support::sealed(fbb);
}

// Made by hand, as another tool could: a document named `name` whose one
// animation switches to the segment `key` (SegSwitch needs no target), with
// `animations` copies of that animation sharing nothing, and format 1.`minor`.
std::vector<std::uint8_t> hand_made(std::string_view name, std::string_view key, int animations = 1,
                                    std::uint16_t minor = 0) {
    fbs::FlatBufferBuilder fbb;
    const auto doc_name = fbb.CreateString(name.data(), name.size());
    const auto strings = fbb.CreateVector(std::vector{fbb.CreateString(key.data(), key.size())});
    std::vector<fbs::Offset<fb::Timeline>> timelines;
    std::vector<fbs::Offset<fb::Interpolator>> interpolators;
    std::vector<fbs::Offset<fb::Animation>> all;
    for (int i = 0; i < animations; ++i) {
        timelines.push_back(fb::CreateTimeline(fbb, fbb.CreateVector(std::vector<std::uint32_t>{0, 10})));
        interpolators.push_back(fb::CreateInterpolator(fbb, fb::InterpolatorKind::SegSwitch, 0, 1, 1, 0,
                                                       fbb.CreateVector(std::vector<std::uint32_t>{0})));
        all.push_back(fb::CreateAnimation(fbb, fbb.CreateString("a" + std::to_string(i)), -1, 0, 0, -1, i,
                                          static_cast<std::uint32_t>(i), 1));
    }
    const fb::FormatVersion version(1, minor);
    const auto doc =
        fb::CreateDocument(fbb, &version, doc_name, 0, 0, 10, 0, 0, strings, 0, fbb.CreateVector(timelines),
                           fbb.CreateVector(interpolators), fbb.CreateVector(all));
    return seal(fbb, doc);
}

std::string refused(const std::vector<std::uint8_t>& bytes) {
    const Result r = raise(bytes);
    CHECK_FALSE(r.xml.has_value());
    return r.why;
}

// `xml` compiled with every eligible track quantized (compile --quantize).
std::vector<std::uint8_t> compile_quantized(std::string_view xml) {
    hsfanim::diag::DiagnosticSink sink;
    hsfanim::lower::LowerOptions options;
    options.quantize.enabled = true;
    options.quantize.bits = 8;
    options.quantize.even_if_larger = true;
    auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink);
    REQUIRE(doc.has_value());
    REQUIRE(hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink));
    auto bytes = hsfanim::lower::lower(*doc, hsfanim::check::resolve(*doc), options, sink);
    REQUIRE(bytes.has_value());
    return *bytes;
}

bool has_raw_control(std::string_view xml) {
    for (std::size_t i = 0; i < xml.size(); ++i) {
        const auto c = static_cast<unsigned char>(xml[i]);
        const auto next = i + 1 < xml.size() ? static_cast<unsigned char>(xml[i + 1]) : 0U;
        if ((c < 0x20 && c != '\n') || c == 0x7F || (c == 0xC2 && next >= 0x80 && next <= 0x9F)) return true;
        if (c == 0xE2 && next == 0x80 && i + 2 < xml.size() &&
            (static_cast<unsigned char>(xml[i + 2]) == 0xA8 ||
             static_cast<unsigned char>(xml[i + 2]) == 0xA9)) {
            return true;
        }
    }
    return false;
}

}  // namespace

TEST_CASE("raise: hostile strings are escaped, never raw, and come back the same") {
    const std::string xml = round_trip(
        R"(<Animdef Name="a&amp;b &lt;c&gt; &quot;d&quot; 'e'&#9;f&#10;g&#13;h&#x7F;i&#x85;j&#x2028;k"
         Vendor="ünïcødé ✓" File="]]&gt; &lt;!-- --&gt;">
  <Animation Name="x&amp;y" Target="SPATH:MODEL/a&lt;b&gt;">
    <Timeline>0 10</Timeline>
    <SegSwitchInterpolator>"SPATH:MODEL/&amp;&lt;&gt;' ]]&gt;" "SPATH:tab&#9;nl&#10;cr&#13;del&#x7F;c1&#x9F;"</SegSwitchInterpolator>
  </Animation>
  <Sensor Name="s">
    <Condition Target="SPATH:MODEL/b" Event="ONLCLICK"/>
    <Action Type="INFOTEXT" Value="&lt;b&gt;bold&lt;/b&gt; &amp; &quot;quoted&quot;&#10;line 2"/>
  </Sensor>
</Animdef>)");
    CHECK_FALSE(has_raw_control(xml));
    CHECK(
        xml.find(R"(Name="a&amp;b &lt;c&gt; &quot;d&quot; 'e'&#x9;f&#xA;g&#xD;h&#x7F;i&#x85;j&#x2028;k")") !=
        std::string::npos);
    CHECK(xml.find(R"("SPATH:tab&#x9;nl&#xA;cr&#xD;del&#x7F;c1&#x9F;")") != std::string::npos);
    CHECK(xml.find("]]&gt;") != std::string::npos);
    CHECK(xml.find("ünïcødé ✓") != std::string::npos);
}

TEST_CASE("raise: text that XML cannot carry is refused with the reason") {
    CHECK(raise(hand_made("plain", "SPATH:MODEL/a"))
              .xml.value_or("")
              .find(R"(<SegSwitchInterpolator>"SPATH:MODEL/a"<)") != std::string::npos);
    CHECK(refused(hand_made("a\x01"
                            "b",
                            "k")) ==
          "the document's name cannot be written: it holds a control character that XML cannot carry");
    CHECK(refused(hand_made(std::string_view("nul\0here", 8), "k")).find("control character") !=
          std::string::npos);
    CHECK(refused(hand_made("\xff\xfe", "k")).find("not valid UTF-8") != std::string::npos);
    CHECK(refused(hand_made("\xed\xa0\x80", "k")).find("not valid UTF-8") !=
          std::string::npos);                                                                 // a surrogate
    CHECK(refused(hand_made("\xc0\xaf", "k")).find("not valid UTF-8") != std::string::npos);  // overlong '/'
    CHECK(refused(hand_made("x\xef\xbf\xbf", "k")).find("U+FFFF") != std::string::npos);
    CHECK(refused(hand_made("ok", "say \"hi\"")) ==
          "interpolator 0 key 0 cannot be written: a string key cannot hold '\"'");
    CHECK(refused(hand_made("ok", "bell\a")).find("key 0 cannot be written") != std::string::npos);
}

TEST_CASE("raise: binaries that no document compiles to are refused") {
    CHECK(refused(hand_made("two", "k", 2)) == "timeline 1 equals an earlier one, which the compiler shares");
    CHECK(refused(hand_made("new", "k", 1, 9)).find("format version 1.9, newer than") != std::string::npos);
}

TEST_CASE("raise: sensors that SSR: names are named after their index, the others unnamed") {
    // Sensor names are not stored (schema: Sensor.name is deprecated); the
    // references are indices, which the generated names resolve back to.
    const std::string xml = round_trip(R"(<Animdef>
  <Sensor Name="arm">
    <Condition Target="SPATH:MODEL/b" Event="ONLCLICK"/>
    <Action Target="SSR:fire" Type="ACTIVATE"/>
  </Sensor>
  <Sensor Name="unused">
    <Condition Target="SSR:arm" Event="ONSENSORACTIVE"/>
    <Action Type="INFOTEXT" Value="armed"/>
  </Sensor>
  <Sensor Name="fire" Active="0">
    <Condition Target="SPATH:MODEL/c" Event="ONLCLICK"/>
    <Action Type="DOACTION" Value="go"/>
  </Sensor>
</Animdef>)");
    CHECK(xml.find(R"(<Sensor Name="s0">)") != std::string::npos);
    CHECK(xml.find(R"(Target="SSR:s2")") != std::string::npos);
    CHECK(xml.find(R"(Target="SSR:s0")") != std::string::npos);
    CHECK(xml.find(R"(<Sensor Name="s2" Active="0">)") != std::string::npos);
    CHECK(xml.find("<Sensor>") != std::string::npos);  // the second: nothing names it
    CHECK(xml.find(R"(Name="arm")") == std::string::npos);
    CHECK(xml.find("SSR:arm") == std::string::npos);
    CHECK(xml.find("unused") == std::string::npos);
}

TEST_CASE("raise: modifiers all keys share become the Modifiers attribute") {
    const std::string xml = round_trip(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>[b 0] [b 10] [d 20] [b 30]</Timeline>
    <PosInterpolator>[b 0 0 0] [b ea 1 1 1] [d ea 2 2 2] [b 3 3 3]</PosInterpolator>
    <QuatRotInterpolator>[[es 2] r 0 0 0 1] [r [es 2] b 0 0 1 0] [r [es 5] 0 1 0 0] [* r [es 2]]</QuatRotInterpolator>
    <ScaleInterpolator>[t 1 1 1] [[t 0.5 0 0] 2 2 2] [[t 0.5 0 0] 3 3 3] [l 4 4 4]</ScaleInterpolator>
  </Animation>
</Animdef>)");
    CHECK(xml.find(R"(<Timeline Modifiers="b">0 10 [d 20] 30</Timeline>)") != std::string::npos);
    CHECK(
        xml.find(
            R"(<PosInterpolator Modifiers="b">[0 0 0] [ea 1 1 1] [d ea 2 2 2] [3 3 3]</PosInterpolator>)") !=
        std::string::npos);
    CHECK(xml.find(R"(<QuatRotInterpolator Modifiers="r [es 2]">)") != std::string::npos);
    CHECK(xml.find("[0 0 0 1] [b 0 0 1 0] [[es 5] 0 1 0 0] [* 0 0 0 1]") != std::string::npos);
    CHECK(xml.find(R"(Modifiers="[t 0.5 0 0]">[t 1 1 1] [2 2 2] [3 3 3] [l 4 4 4])") != std::string::npos);
}

TEST_CASE("raise: what the corpus lacks comes back the same") {
    // Every root attribute; a TargetObject without a name that still needs
    // one (its pivot) and a camera role without a path; an unnamed level and
    // parameters that differ from the inherited ones; a relative InstanceOf;
    // a trail with empty Color and Style; colour types, float extremes,
    // InstanceCreate colours with '$' at their edges, several keys per tick
    // (wrapped), and targets first named by a sensor and a user action.
    const std::string xml = round_trip(
        R"(<Animdef Name="kitchen sink" Version="2" Vendor="v" TicksPerSecond="30" Delay="3" File="stage.hsf">
  <TargetObject Path="SPATH:MODEL/plain" Pivot="1 2 3"/>
  <TargetObject Name="cam" Path="SPATH:POSITION"/>
  <Animation Name="door" Target="TOB:cam" Loop="2" RLoop="1" Delay="4" CurrentTick="1" AccelTime="2" DecelTime="3">
    <Timeline Modifiers="b">[l 0] 10 [[t 0.5 -0.25 1] 20] 30</Timeline>
    <PosInterpolator FollowPath="1" Direction="0 0 1">[0 0 0] [f 1 0 0] * [fl 3 0 0]</PosInterpolator>
    <Animation>
      <Animation Name="hinge" Target="SPATH:MODEL/plain" Loop="0" RLoop="0">
        <Timeline>0 5</Timeline>
        <AxisRotInterpolator>0 90</AxisRotInterpolator>
      </Animation>
    </Animation>
    <Animation Name="copy" InstanceOf="hinge" Target="HKEY:-12"/>
  </Animation>
  <Animation Name="parts" Target="TID:7">
    <Timeline>0 1 2</Timeline>
    <TrailInterpolator Color="" Style="" Weight="-2" Type="full">[0 0 0] [t 1 1 1] [[t 0.5 0 0] 2 2 2]</TrailInterpolator>
    <ColorInterpolator Type="specular" GeomType="faces, edges">[0 0 0] [1 1 1] [0.5 0.5 0.5]</ColorInterpolator>
    <ScaleInterpolator>[1e-45 -0 1e10] [7.038530691851209e-26 0.2 0.3] [1 1 1]</ScaleInterpolator>
    <InstanceCreateInterpolator>"SPATH:a$$SPATH:b$$$red" "SPATH:x$$SPATH:y$$" "SPATH:p$$SPATH:q$$r$"</InstanceCreateInterpolator>
  </Animation>
  <Animation Name="many" Target="SPATH:MODEL/many">
    <Timeline>0 10</Timeline>
    <AxisRotInterpolator Modifiers="[v 1 1 0]">0 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39</AxisRotInterpolator>
  </Animation>
  <Sensor Name="only">
    <Condition Target="SPATH:MODEL/first/named/by/a/sensor" Event="ONLCLICK"/>
    <Condition Target="ANIM:door/hinge" Event="ONANIMRUNNING" Invert="1"/>
    <Action Target="ANIM:door" Type="ACTIVATE" Value=" 7 "/>
    <Action Target="SPATH:MODEL/host" Type="$custom" Value="v"/>
    <Action Type="LOADURL" Value="http://x/?a=1&amp;b=2" Delay="5"/>
  </Sensor>
</Animdef>)");
    CHECK(xml.find(R"(<TargetObject Path="SPATH:MODEL/plain" Pivot="1 2 3"/>)") != std::string::npos);
    CHECK(xml.find(R"(<Animation Name="copy" Target="HKEY:-12" InstanceOf="door/hinge"/>)") !=
          std::string::npos);
    CHECK(xml.find(R"(<Animation Name="hinge" Target="SPATH:MODEL/plain" Loop="0" RLoop="0">)") !=
          std::string::npos);
    CHECK(xml.find(R"(<TrailInterpolator Type="full" Color="" Weight="-2" Style="">)") != std::string::npos);
    // FLT_MAX's shortest form, 3.4028235e+38, is above FLT_MAX as a double,
    // which the reader refuses; 0x15AE43FD's, 7.038531e-26, reads as a double
    // that rounds to the next float (the only positive float where the
    // shortest form double-rounds): both are written as their exact doubles.
    CHECK(xml.find("[1e-45 -0 1e+10]") != std::string::npos);  // the largest key value (limits.h)
    CHECK(xml.find("[7.038530691851209e-26 0.2 0.3]") != std::string::npos);
    // Keys wrap within 110 columns (start tags stay whole, however long).
    CHECK(xml.find("\n      0 1 2 3 4 ") != std::string::npos);
    for (std::size_t at = 0, end = 0; at < xml.size(); at = end + 1) {
        end = xml.find('\n', at);
        const std::string line = xml.substr(at, end - at);
        if (line.find('<') == std::string::npos) CHECK_MESSAGE(line.size() <= 110, line);
    }
}

TEST_CASE("raise: quantized tracks are written with the values they decode to") {
    const auto bytes = compile_quantized(R"(<Animdef>
  <Animation Name="a" Target="SPATH:MODEL/a">
    <Timeline>0 10 20</Timeline>
    <PosInterpolator>[0 0 0] [b 1.23456 2 3] [4 5 6]</PosInterpolator>
    <QuatRotInterpolator>[0 0 0 1] [0.2 0.3 0.1 0.9273618] [0 1 0 0]</QuatRotInterpolator>
    <SegSwitchInterpolator>"SPATH:MODEL/x" "SPATH:MODEL/y" "SPATH:MODEL/z"</SegSwitchInterpolator>
  </Animation>
</Animdef>)");
    const Result quantized = raise(bytes);
    REQUIRE_MESSAGE(quantized.xml.has_value(), quantized.why);
    CHECK(quantized.decoded == 2);
    CHECK(quantized.xml->find("1.23456") == std::string::npos);  // 8 bits cannot hold it
    const hsfanim::test::LintRun lint = hsfanim::test::lint(*quantized.xml);
    CHECK_MESSAGE(lint.errors + lint.warnings == 0, lint.text);
    // The XML compiles to exact tracks holding those values, which raise to the same XML.
    const auto exact = rt_test::compile(*quantized.xml);
    CHECK(exact != bytes);
    const Result again = raise(exact);
    CHECK(again.decoded == 0);
    CHECK(again.xml == quantized.xml);
}

TEST_CASE("raise: TargetObjects, aliases of aliases and host targets come back the same") {
    // An unreferenced TargetObject, one aliasing a later one (two targets of
    // one path), one enclosing its animation, a top-level name holding '/',
    // an untrimmed descriptor, user actions whose Target is the host's text.
    const std::string xml = round_trip(R"(<Animdef>
  <TargetObject Path="SPATH:MODEL/x"/>
  <TargetObject Path="SPATH:MODEL/unused"/>
  <TargetObject Name="alias" Path="TOB:named"/>
  <TargetObject Name="named" Path="SPATH:MODEL/n"/>
  <TargetObject Path="SPATH:MODEL/encl">
    <Animation Name="inside"><Timeline>0 1</Timeline><PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator></Animation>
  </TargetObject>
  <Animation Name="a/b" Target="SPATH:MODEL/x">
    <Timeline>0 1</Timeline><PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="src" Target="SPATH: MODEL/y " Loop="3">
    <Timeline>0 2</Timeline><PosInterpolator>[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
  <Animation Name="inst" InstanceOf="ANIM:src" Target="TOB:alias"/>
  <Sensor Name="s">
    <Condition Target="TOB:named" Event="ONLCLICK"/>
    <Action Type="$x" Target="TOB:named"/>
    <Action Type="$y" Target="whatever text"/>
    <Action Type="UNKNOWNTYPE"/>
  </Sensor>
  <Sensor Name="t">
    <Condition Event="ONSENSORACTION" Value="v" Target="SPATH:MODEL/z"/>
    <Action Type="ACTIVATE" Target="SSR:s" Value="12"/>
  </Sensor>
</Animdef>)");
    CHECK(xml.find(R"(<TargetObject Name="alias" Path="SPATH:MODEL/n"/>)") != std::string::npos);
    CHECK(xml.find(R"(<TargetObject Name="named" Path="TOB:alias"/>)") != std::string::npos);
    CHECK(xml.find(R"(<Animation Name="inside" Target="SPATH:MODEL/encl">)") != std::string::npos);
    CHECK(xml.find(R"(<Action Target="whatever text" Type="$y"/>)") != std::string::npos);
}

TEST_CASE("raise: unit vectors lowering kept as written are written so that it keeps them again") {
    // Lowering keeps a vector within 2^-22 of unit length as written. These
    // keep their floats, whose shortest decimals have a length just past the
    // tolerance (1 + 2.75e-7, 1 + 2.54e-7): written so, they would be
    // normalised and move by an ulp.
    const std::string xml = round_trip(R"(<Animdef>
  <TargetObject Name="t" Path="SPATH:MODEL/t"
                Rotation="0.67381814576871091 0.28561489755130981 -0.37154115946144012 -0.57127126644993587"/>
  <Animation Name="a" Target="TOB:t">
    <Timeline>0 10</Timeline>
    <QuatRotInterpolator>[0 0 0 1] [0.15776007892039398 -0.38141790166819556 -0.84169635999162051 0.34810896701739402]</QuatRotInterpolator>
    <AxisRotInterpolator Modifiers="[v 0.6 0.8 0]">0 90</AxisRotInterpolator>
    <PosInterpolator FollowPath="1" Direction="0 0.6 0.8">[0 0 0] [1 1 1]</PosInterpolator>
  </Animation>
</Animdef>)");
    CHECK(xml.find("[0.1577600762397051 -0.38141788545250893 -0.841696351826191 0.3481089622080326]") !=
          std::string::npos);
}
