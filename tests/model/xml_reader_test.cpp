// The reader: model contents, source locations, and untrusted-input handling.
#include <doctest/doctest.h>

#include <string>

#include "hsfanim/diag/render.h"
#include "hsfanim/model/load.h"
#include "hsfanim/model/vocabulary.h"
#include "lint_string.h"

namespace hsfanim {
namespace {

using model::Document;

std::optional<Document> read(std::string_view xml, diag::DiagnosticSink& sink,
                             model::LoadOptions options = {}) {
    return model::load(xml, "t.xml", options, sink);
}

std::string line_col(const Document& doc, model::Offset at) {
    const auto lc = doc.source->line_col(at);
    return std::to_string(lc.line) + ":" + std::to_string(lc.col);
}

TEST_CASE("reader: builds the model with exact locations") {
    diag::DiagnosticSink sink;
    const auto doc = read(
        "<Animdef Name=\"demo\" TicksPerSecond=\"24\">\n"
        "  <TargetObject Name=\"lid\" Path=\"SPATH:MODEL/box/lid\" Pivot=\"[0 -1 0]\"/>\n"
        "  <Animation Name=\"open\" Target=\"TOB:lid\" Loop=\"2\">\n"
        "    <Timeline>0 20 40</Timeline>\n"
        "    <PosInterpolator Modifiers=\"b\">[0 0 0] [b 0 2 0]\n"
        "      [0 2 1]</PosInterpolator>\n"
        "    <Animation Name=\"hinge\"><Timeline>0 5</Timeline></Animation>\n"
        "  </Animation>\n"
        "  <Sensor Name=\"s\"><Condition Target=\"SPATH:MODEL/b\" Event=\"ONLCLICK\"/>"
        "<Action Target=\"ANIM:open\" Type=\"RESTART\"/></Sensor>\n"
        "</Animdef>\n",
        sink);
    REQUIRE(doc);
    CHECK(sink.diagnostics().empty());
    const model::Animdef& a = doc->animdef;
    CHECK(a.name.present);
    CHECK(a.name.text == "demo");
    CHECK(a.ticks_per_second.value == std::optional<std::int64_t>(24));
    CHECK(line_col(*doc, a.ticks_per_second.value_at) == "1:38");

    REQUIRE(a.target_objects.size() == 1);
    const model::TargetObject& t = a.target_objects[0];
    CHECK(t.path_attr.text == "SPATH:MODEL/box/lid");
    REQUIRE(t.pivot.value);
    CHECK((*t.pivot.value)[1] == -1.0);
    CHECK(line_col(*doc, t.at) == "2:3");
    CHECK(line_col(*doc, t.pivot.name_at) == "2:55");
    CHECK(t.path == "/Animdef/TargetObject[1]");

    REQUIRE(a.animations.size() == 1);
    const model::Animation& open = a.animations[0];
    CHECK(open.loop.value == std::optional<std::int64_t>(2));
    REQUIRE(open.timelines.size() == 1);
    CHECK(open.timelines[0].entries.size() == 3);
    CHECK(line_col(*doc, open.timelines[0].entries[1].at) == "4:17");
    REQUIRE(open.interpolators.size() == 1);
    const model::Interpolator& ip = open.interpolators[0];
    CHECK(ip.kind == model::InterpKind::pos);
    CHECK(ip.modifiers.curve == model::Curve::hermite);
    REQUIRE(ip.keys.size() == 3);
    CHECK(line_col(*doc, ip.keys[2].at) == "6:7");
    CHECK(ip.modifiers_of(ip.keys[1]).curve == model::Curve::hermite);
    CHECK(ip.numbers.size() == 9);
    CHECK(ip.path == "/Animdef/Animation[1]/PosInterpolator[1]");
    REQUIRE(open.children.size() == 1);
    CHECK(open.children[0].path == "/Animdef/Animation[1]/Animation[1]");

    REQUIRE(a.sensors.size() == 1);
    CHECK(a.sensors[0].conditions.size() == 1);
    CHECK(a.sensors[0].actions[0].type.text == "RESTART");
}

TEST_CASE("reader: every vocabulary attribute binds to the model") {
    // The vocabulary table drives "did you mean"; it must list exactly what
    // the reader understands, so every listed attribute must bind.
    for (std::string_view element : model::element_names()) {
        std::string attrs;
        for (std::string_view a : model::attribute_names(element)) {
            attrs += " " + std::string(a) + "=\"0\"";
        }
        std::string xml;
        if (element == "Animdef" || element == "BehaviorManager") {
            xml = "<" + std::string(element) + attrs + "/>";
        } else if (element == "TargetObject" || element == "Sensor") {
            xml = "<Animdef><" + std::string(element) + attrs + "/></Animdef>";
        } else if (element == "SubTarget") {
            xml = "<Animdef><TargetObject><SubTarget" + attrs + "/></TargetObject></Animdef>";
        } else if (element == "Condition" || element == "Action") {
            xml = "<Animdef><Sensor><" + std::string(element) + attrs + "/></Sensor></Animdef>";
        } else if (element == "Animation") {
            xml = "<Animdef><Animation" + attrs + "/></Animdef>";
        } else {
            xml = "<Animdef><Animation><" + std::string(element) + attrs + "/></Animation></Animdef>";
        }
        diag::DiagnosticSink sink;
        model::LoadOptions options;
        options.validate_schema = false;  // "0" is not valid everywhere; binding is what counts
        const auto doc = read(xml, sink, options);
        REQUIRE_MESSAGE(doc, xml);
        INFO(xml);
        CHECK(doc->strays.empty());
    }
}

TEST_CASE("reader: unknown, foreign and misplaced elements become strays") {
    diag::DiagnosticSink sink;
    const auto doc = read(
        "<Animdef><Animation Name=\"a\" Colour=\"red\" xsi:x=\"1\" "
        "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\">"
        "<Frobnicator><Timeline>0</Timeline></Frobnicator><VisibleInterpolator/>"
        "<Action/></Animation></Animdef>",
        sink);
    REQUIRE(doc);
    REQUIRE(doc->strays.size() == 4);
    CHECK(doc->strays[0].what == model::Stray::What::unknown_attribute);
    CHECK(doc->strays[0].name == "Colour");
    CHECK(doc->strays[1].what == model::Stray::What::unknown_element);
    CHECK(doc->strays[1].path == "/Animdef/Animation[1]/Frobnicator[1]");
    CHECK(doc->strays[2].what == model::Stray::What::foreign_element);
    CHECK(doc->strays[3].what == model::Stray::What::misplaced_element);
    // Nothing inside a skipped element reaches the model.
    CHECK(doc->animdef.animations[0].timelines.empty());
}

TEST_CASE("reader: diagnostics render with exact positions") {
    CHECK(test::lint("<Animdef>\n  <Animation Name=\"a\">\n</Animdef>\n").text ==
          "t.xml:3:11: error: Opening and ending tag mismatch: Animation line 2 and Animdef [XML_MALFORMED]\n");
    CHECK(test::lint("<Animdef TicksPerSecond=\"ten\"/>").text ==
          "t.xml:1:26: error: Element 'Animdef', attribute 'TicksPerSecond': 'ten' is not a valid value of "
          "the atomic type 'xs:integer'. [SCHEMA_INVALID]\n");
    CHECK(test::lint("<Animdef TicksPerSecond=\"99999999999999999999\"/>").text ==
          "t.xml:1:26: error: '99999999999999999999' is not a valid number (out of range) [NUMBER_INVALID]\n");
}

TEST_CASE("reader: refuses DOCTYPE, binary data, other encodings, deep nesting") {
    CHECK(test::lint("<?xml version=\"1.0\"?>\n<!DOCTYPE a [<!ENTITY e SYSTEM \"file:///etc/passwd\">]>\n"
                     "<Animdef Name=\"&e;\"/>")
              .text == "t.xml:2:1: error: DOCTYPE declarations are not allowed [XML_DOCTYPE]\n");
    CHECK(test::lint(std::string("\x1f\x8b\x08\x00", 4)).text ==
          "t.xml: error: input is not XML text (gzip-compressed data) [IO_NOT_TEXT]\n");
    CHECK(test::lint(std::string("\xff\xfe<\0A\0", 6)).text ==
          "t.xml:1:1: error: unsupported encoding 'UTF-16'; hsfanim reads UTF-8 [XML_ENCODING]\n");
    std::string deep = "<Animdef>";
    for (int i = 0; i < 100000; ++i) deep += "<Animation>";
    const test::LintRun run = test::lint(deep);
    CHECK(!run.loaded);
    CHECK(run.text == "t.xml:1:703: error: elements nested 65 deep; the limit is 64 [LIMIT_DEPTH]\n");
}

TEST_CASE("reader: a stopped parse is never accepted") {
    // libxml2 reports a stopped parse as well-formed (errNo 111): the reader
    // must judge by its own flags.
    diag::DiagnosticSink sink;
    CHECK_FALSE(read("<!DOCTYPE Animdef><Animdef/>", sink));
    CHECK(sink.has_errors());
}

TEST_CASE("reader: line numbers past 65535 are right") {
    std::string xml = "<Animdef>";
    xml.append(70002, '\n');
    xml += "<Bogus/></Animdef>";
    CHECK(test::lint(xml).text ==
          "t.xml:70003:1: warning: unknown element 'Bogus' [UNKNOWN_ELEMENT]\n");
}

TEST_CASE("reader: a schema that does not compile is an internal error, never valid") {
    diag::DiagnosticSink sink;
    model::LoadOptions options;
    options.schema_override = "<xs:schema xmlns:xs=\"http://www.w3.org/2001/XMLSchema\"><xs:element/></xs:schema>";
    CHECK_FALSE(model::initialize(options, sink));
    CHECK_FALSE(read("<Animdef/>", sink, options));
    REQUIRE(!sink.diagnostics().empty());
    CHECK(sink.diagnostics().back().code == diag::Code::INTERNAL_ERROR);
}

TEST_CASE("reader: entities and character references in attributes and keys") {
    diag::DiagnosticSink sink;
    const auto doc = read(
        "<Animdef Name=\"a &amp; b\"><Animation Name=\"x\" Target=\"SPATH:MODEL/a\">"
        "<Timeline>0 &#49;0</Timeline>"
        "<SegSwitchInterpolator>\"SPATH:MODEL/f&amp;1\" \"SPATH:MODEL/f2\"</SegSwitchInterpolator>"
        "</Animation></Animdef>",
        sink);
    REQUIRE(doc);
    CHECK(doc->animdef.name.text == "a & b");
    const model::Animation& a = doc->animdef.animations[0];
    REQUIRE(a.timelines[0].entries.size() == 2);
    CHECK(a.timelines[0].entries[1].tick == 10);
    CHECK(a.interpolators[0].text_of(a.interpolators[0].keys[0]) == "SPATH:MODEL/f&1");
}

}  // namespace
}  // namespace hsfanim

namespace hsfanim {
namespace {

TEST_CASE("reader: inputs above libxml2's 10 MB look-ahead limit are read") {
    // Given to the push parser in one piece, more than XML_MAX_LOOKUP_LIMIT
    // bytes failed with "Huge input lookup"; the reader feeds it in chunks.
    std::string xml = "<Animdef>";
    xml.append(std::size_t{11} << 20, ' ');
    xml += "<Bogus/></Animdef>";
    CHECK(test::lint(xml).text == "t.xml:1:11534346: warning: unknown element 'Bogus' [UNKNOWN_ELEMENT]\n");
}

}  // namespace
}  // namespace hsfanim
