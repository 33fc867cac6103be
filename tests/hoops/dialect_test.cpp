// The HOOPS dialect tokenizer, the HSF block search and the migration on
// string literals: HOOPS's quirks (hoops-mvo-reference.md §1), the inputs that
// hang HOOPS itself (§4: keys with modifiers and no number), and the limits.
#include <doctest/doctest.h>

#include <memory>
#include <string>

#include "hsfanim/hoops/dialect.h"
#include "hsfanim/hoops/hsf.h"
#include "hsfanim/hoops/migrate.h"
#include "hsfanim/model/load.h"

namespace {

using namespace hsfanim;

struct Parsed {
    std::optional<hoops::DialectDocument> doc;
    diag::DiagnosticSink sink;
};

std::unique_ptr<Parsed> parse(const std::string& text, hoops::DialectOptions options = {}) {
    auto p = std::make_unique<Parsed>();
    auto src = std::make_shared<const diag::SourceFile>("t.hoops", text);
    p->doc = hoops::parse_dialect(src, options, p->sink);
    p->sink.finish();
    return p;
}

// "line:col CODE message" of the first diagnostic.
std::string first(const diag::DiagnosticSink& sink) {
    if (sink.diagnostics().empty()) return "";
    const diag::Diagnostic& d = sink.diagnostics().front();
    const auto lc = d.location.source ? d.location.source->line_col(d.location.offset) : diag::LineCol{};
    return std::to_string(lc.line) + ":" + std::to_string(lc.col) + " " + std::string(d.id()) + " " + d.message;
}

std::string migrated(const std::string& text, diag::DiagnosticSink& sink) {
    auto m = hoops::migrate(text, "t.hoops", {}, sink);
    sink.finish();
    return m ? m->xml : std::string("<failed>");
}

}  // namespace

TEST_CASE("dialect: writer attributes, unquoted integers and spaces around '='") {
    auto p = parse("<?xml version=\"1.0\" encoding = \"UTF-8\"?>\n<Animdef Name = \"d\" TicksPerSecond = 10 >\n</Animdef>\n");
    REQUIRE(p->doc);
    const hoops::Element& root = p->doc->roots.at(0);
    CHECK(root.name == "Animdef");
    REQUIRE(root.attributes.size() == 2);
    CHECK(root.attributes[0].value == "d");
    CHECK(root.attributes[0].quoted);
    CHECK(root.attributes[1].value == "10");
    CHECK(!root.attributes[1].quoted);
}

TEST_CASE("dialect: an unquoted value ends at '/', which closes the tag") {
    auto p = parse("<Animdef><Animation Loop=1/></Animdef>");
    REQUIRE(p->doc);
    const hoops::Element& a = p->doc->roots.at(0).children.at(0);
    CHECK(a.self_closing);
    CHECK(a.attribute("Loop")->value == "1");
}

TEST_CASE("dialect: list items keep quotes and nested brackets; CR is dropped from bare tokens") {
    auto p = parse("<Timeline>\r\n0 10\r\n</Timeline>");
    REQUIRE(p->doc);
    CHECK(p->doc->roots.at(0).items.at(1).text == "10");
    auto q = parse("<PosInterpolator>[[ea] 1 2 3] \"SPATH:a b\" 7\r\n</PosInterpolator>");
    REQUIRE(q->doc);
    const auto& items = q->doc->roots.at(0).items;
    REQUIRE(items.size() == 3);
    CHECK(items[0].text == "[[ea] 1 2 3]");
    CHECK(items[1].text == "\"SPATH:a b\"");
    CHECK(items[2].text == "7");
}

TEST_CASE("dialect: end tags are not name-checked") {
    auto p = parse("<Animdef><Sensor></></Whatever>");
    REQUIRE(p->doc);
    CHECK(p->doc->roots.at(0).end_name == "Whatever");
    CHECK(p->doc->roots.at(0).children.at(0).end_name.empty());
}

TEST_CASE("dialect: declarations and comments are skipped to the balancing '>'") {
    auto p = parse("<!DOCTYPE a [<!ENTITY x \"y\">]><!-- <b> --><Animdef/>");
    REQUIRE(p->doc);
    CHECK(p->doc->roots.at(0).name == "Animdef");
    auto q = parse("<Animdef>\n<!-- a > b -->\n</Animdef>");
    CHECK(!q->doc);
    CHECK(first(q->sink).starts_with("2:8 HOOPS_SYNTAX HOOPS ends this comment here"));
}

TEST_CASE("dialect: malformed input gets a position") {
    CHECK(first(parse("<Animdef Name = \"x >\n")->sink) == "1:17 HOOPS_SYNTAX unterminated quoted value of 'Name'");
    CHECK(first(parse("<Animdef\tName = \"x\"/>")->sink).starts_with("1:9 HOOPS_SYNTAX a tab or line break after the tag name"));
    CHECK(first(parse("<Animdef>\n  <A>\n")->sink) == "3:1 HOOPS_SYNTAX end of input inside '<A>'");
    CHECK(first(parse("</Animdef>")->sink) == "1:1 HOOPS_SYNTAX end tag '</Animdef>' closes no element");
    CHECK(first(parse("<P>[1 2 3</P>")->sink).starts_with("1:4 HOOPS_SYNTAX bracketed item without its ']' before the next '<'"));
    CHECK(first(parse("<P>[1 2 [3]")->sink).starts_with("1:4 HOOPS_SYNTAX unterminated bracketed item"));
    CHECK(first(parse("<A>x<B/></A>")->sink).starts_with("1:5 HOOPS_SYNTAX '<A>' holds list items and markup"));
    CHECK(first(parse("<A B=1\tC=2/>")->sink).starts_with("1:7 HOOPS_SYNTAX the unquoted value of 'B' runs on"));
    CHECK(first(parse("<A B/>")->sink) == "1:5 HOOPS_SYNTAX attribute 'B' has no '=' and value");
    CHECK(first(parse("<A B= />")->sink) == "1:7 HOOPS_SYNTAX attribute 'B' has no value");
    CHECK(first(parse("<A>\x01</A>")->sink).starts_with("1:4 HOOPS_SYNTAX control character 1"));
    CHECK(first(parse("<A N=\"\xff\"/>")->sink).starts_with("1:7 XML_ENCODING"));
    CHECK(first(parse("")->sink) == "1:1 HOOPS_SYNTAX no element in the input");
    CHECK(first(parse("<")->sink) == "1:1 HOOPS_SYNTAX '<' without a tag name");
    CHECK(first(parse("<1a/>")->sink).starts_with("1:2 HOOPS_SYNTAX '1a' is not a name that XML can hold"));
    CHECK(first(parse("<!-- never closed")->sink).starts_with("1:1 HOOPS_SYNTAX unterminated comment"));
}

TEST_CASE("dialect: a trailing line break after an unquoted value is white space") {
    auto p = parse("<A B=1\n/>");
    REQUIRE(p->doc);
    CHECK(p->doc->roots.at(0).attribute("B")->value == "1");
}

TEST_CASE("dialect: limits on depth and tokens") {
    std::string deep;
    for (int i = 0; i < 100; ++i) deep += "<A>";
    hoops::DialectOptions o;
    o.max_depth = 10;
    CHECK(first(parse(deep, o)->sink) == "1:31 LIMIT_DEPTH elements nested 11 deep; the limit is 10");
    o.max_depth = 64;
    o.max_tokens = 5;
    CHECK(first(parse("<T>1 2 3 4 5 6</T>", o)->sink).starts_with("1:12 LIMIT_TOKENS"));
}

TEST_CASE("migrate: keys with modifiers and no number, on which HOOPS hangs, are refused") {
    for (const char* key : {"[b]", "[l]", "[[ea]]", "[ ]"}) {
        diag::DiagnosticSink sink;
        const std::string text = std::string("<Animdef><Animation Target=\"SPATH:a\"><Timeline>0</Timeline>"
                                             "<PosInterpolator>") + key + "</PosInterpolator></Animation></Animdef>";
        CHECK(migrated(text, sink) == "<failed>");
        CHECK(first(sink).find("has modifiers but no number: HOOPS's reader loops forever") != std::string::npos);
    }
}

TEST_CASE("migrate: integers are read as atoi reads them, flags as 0 or 1") {
    diag::DiagnosticSink sink;
    const std::string xml = migrated("<Animdef TicksPerSecond=\" 20x\"><Animation Active=true Loop=\"-1\" Delay=1.9/></Animdef>", sink);
    CHECK(xml.find("TicksPerSecond=\"20\"") != std::string::npos);
    CHECK(xml.find("Active=\"0\"") != std::string::npos);
    CHECK(xml.find("Loop=\"1\"") != std::string::npos);  // -1 is non-zero: forever
    CHECK(xml.find("Delay=\"1\"") != std::string::npos);
}

TEST_CASE("migrate: text is escaped to mean the characters HOOPS reads") {
    diag::DiagnosticSink sink;
    const std::string xml = migrated("<Animdef Vendor=\"a&quot;b<c\" Name=x\"y/>", sink);
    CHECK(xml == "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef Vendor=\"a&amp;quot;b&lt;c\" Name=\"x&quot;y\"/>\n");
}

TEST_CASE("migrate: quaternion keys get 'b' except the last and those marked") {
    diag::DiagnosticSink sink;
    const std::string xml = migrated("<Animdef><Animation Target=\"SPATH:a\"><Timeline>0 1 2 3 4</Timeline>"
                                     "<QuatRotInterpolator>[ 0 0 0 1] [l 0 0 0 1] [[es 2] 0 0 0 1] [r 0 0 0 1] [0 0 0 1]"
                                     "</QuatRotInterpolator></Animation></Animdef>", sink);
    CHECK(xml.find(">[b 0 0 0 1] [l 0 0 0 1] [[es 2] 0 0 0 1] [b r 0 0 0 1] [0 0 0 1]<") != std::string::npos);
}

// Whether `xml` loads as the loader reads it (libxml2 with namespaces, no schema).
bool loads(const std::string& xml) {
    model::LoadOptions o;
    o.validate_schema = false;
    diag::DiagnosticSink sink;
    return model::load(xml, "migrated.xml", o, sink).has_value();
}

TEST_CASE("dialect: names are XML names, with at most one ':' (fuzz_migrate: output-not-xml)") {
    // HOOPS skips unknown attributes; XML with namespaces refuses these names.
    CHECK(first(parse("<A In::dices=\"0 1\"/>")->sink)
              .starts_with("1:4 HOOPS_SYNTAX 'In::dices' is not a name that XML can hold: more than one ':'"));
    CHECK(first(parse("<A :b=\"1\"/>")->sink).find("a ':' at the start") != std::string::npos);
    CHECK(first(parse("<A b:=\"1\"/>")->sink).find("a ':' at the end") != std::string::npos);
    CHECK(first(parse("<a:b:c/>")->sink).starts_with("1:2 HOOPS_SYNTAX 'a:b:c' is not a name"));
    // Non-ASCII names follow XML 1.0's name characters: U+00D7 (multiplication sign) is not one.
    CHECK(first(parse("<A a\xC3\x97=\"1\"/>")->sink).find("a character that a name cannot hold") != std::string::npos);
    CHECK(parse("<A \xC3\xA9t\xC3\xA9=\"1\" a\xC2\xB7" "b=\"2\"/>")->doc.has_value());
    CHECK(first(parse("<A N=\"\xEF\xBF\xBF\"/>")->sink) == "1:7 HOOPS_SYNTAX the non-character U+FFFF (XML cannot hold it)");
    CHECK(first(parse("<A " + std::string(50001, 'n') + "=\"1\"/>")->sink).find("at most 50000") != std::string::npos);
}

TEST_CASE("migrate: namespace prefixes must be declared, and declarations be ones XML allows") {
    // The first error ("line:col CODE message"); notes may come before it.
    const auto refused = [](const std::string& text) {
        diag::DiagnosticSink sink;
        CHECK(migrated(text, sink) == "<failed>");
        for (const diag::Diagnostic& d : sink.diagnostics()) {
            if (d.severity != diag::Severity::error) continue;
            const auto lc = d.location.source ? d.location.source->line_col(d.location.offset) : diag::LineCol{};
            return std::to_string(lc.line) + ":" + std::to_string(lc.col) + " " + std::string(d.id()) + " " +
                   d.message;
        }
        return std::string();
    };
    // What MVO writes migrates, and loads.
    diag::DiagnosticSink ok;
    const std::string xml = migrated(
        "<Animdef xmlns:xsi = \"http://www.w3.org/2001/XMLSchema-instance\" xsi:noNamespaceSchemaLocation = \"x.xsd\" "
        "xml:lang=\"en\"><Animation xmlns:a=\"urn:a\" a:b=\"1\"/></Animdef>",
        ok);
    CHECK(loads(xml));
    CHECK(refused("<Animdef xsi:x=\"1\"/>") ==
          "1:10 HOOPS_SYNTAX the namespace prefix 'xsi' of attribute 'xsi:x' is not declared (by an xmlns:xsi "
          "attribute here or on an enclosing element)");
    CHECK(refused("<Animdef><A xmlns:a=\"urn:a\"/><B a:x=\"1\"/></Animdef>").starts_with("1:33 HOOPS_SYNTAX the namespace prefix 'a'"));
    CHECK(refused("<a:Animdef/>").starts_with("1:2 HOOPS_SYNTAX the namespace prefix 'a' of '<a:Animdef>'"));
    CHECK(refused("<xmlns:Animdef/>").find("the prefix xmlns") != std::string::npos);
    CHECK(refused("<Animdef xmlns:a=\"\"/>").find("declares an empty namespace") != std::string::npos);
    CHECK(refused("<Animdef xmlns:a=\"a b\"/>").starts_with("1:19 HOOPS_SYNTAX the namespace name 'a b'"));
    CHECK(refused("<Animdef xmlns=\"http://x:/\"/>").find("is not a URI reference") != std::string::npos);
    // HOOPS keeps "&#10;" as written; libxml2 sees its '&' as "&#38;", and a second '#' (fuzz_migrate:
    // namespace-uri-with-reference).
    CHECK(refused("<Animdef xmlns:xsi=\"http://www.w3.org/20&#10;LSchema-instance\"/>").find("is not a URI reference") !=
          std::string::npos);
    CHECK(refused("<Animdef xmlns:a=\"http://x/a&b#c\"/>").find("is not a URI reference") != std::string::npos);
    CHECK(refused("<Animdef xmlns:xml=\"urn:a\"/>").find("the prefix xml can only be bound") != std::string::npos);
    CHECK(refused("<Animdef xmlns:xmlns=\"urn:a\"/>").find("reserved prefix xmlns") != std::string::npos);
    CHECK(refused("<Animdef xmlns=\"http://www.w3.org/2000/xmlns/\"/>").find("is reserved") != std::string::npos);
    CHECK(refused("<Animdef xmlns:a=\"urn:x\" xmlns:b=\"urn:x\" a:c=\"1\" b:c=\"2\"/>")
              .starts_with("1:50 HOOPS_SYNTAX attribute 'b:c' has the namespace and local name of another"));
}

TEST_CASE("migrate: whatever migrates loads as XML") {
    // Each of these migrates; the writer's output must be well-formed with namespaces.
    for (const char* text : {
             "<Animdef Name=\"a&b<c>\\\" Vendor='x'><Animation Target=\"SPATH:a\"><Timeline>0 1</Timeline>"
             "<PosInterpolator>[0 0 0] \"]]>&amp;\" [b 1 2 3]</PosInterpolator></Animation></Animdef>",
             "<Animdef xmlns=\"http://example.com/a?b#c\" xmlns:p=\"urn:p\"><p:Animation p:Name=\"x\" Name=\"y\"/></Animdef>",
             "<Animdef xmlns:a=\"http://x/a&b\" a:b=\"1\"/>",
             "<Animdef \xC3\xA9=\"\xC2\x85\x7F\"/>",
         }) {
        diag::DiagnosticSink sink;
        const std::string xml = migrated(text, sink);
        REQUIRE_MESSAGE(xml != "<failed>", text);
        CHECK_MESSAGE(loads(xml), xml);
    }
}

TEST_CASE("hsf: the embedded block is found from its declaration to its end tag") {
    static constexpr char kHsf[] = ";; HSF V17 ;;\0\x7e\x10\0\0\0<?xml version=\"1.0\"?><Animdef/>junk</Animdef>\0tail";
    const std::string hsf(kHsf, sizeof kHsf - 1);
    CHECK(hoops::is_container(hsf));
    const auto b = hoops::find_animation_block(hsf);
    REQUIRE(b);
    CHECK(hsf.substr(b->offset, b->size) == "<?xml version=\"1.0\"?><Animdef/>junk</Animdef>");
    static constexpr char kNone[] = ";; HSF\0nothing";
    CHECK(!hoops::find_animation_block(std::string(kNone, sizeof kNone - 1)));
    CHECK(!hoops::is_container("<Animdef/>"));
}

TEST_CASE("dialect: comments between elements are kept in place, with their text") {
    auto p = parse("<!--a--><Animdef><!-- b --><X/><!--c--></Animdef><!--d-->");
    REQUIRE(p->doc);
    const auto& doc = *p->doc;
    REQUIRE(doc.comments.size() == 2);
    CHECK(doc.comments[0].text == "a");
    CHECK(doc.comments[0].before == 0);
    CHECK(doc.comments[1].text == "d");
    CHECK(doc.comments[1].before == 1);
    const auto& root = doc.roots.at(0);
    REQUIRE(root.comments.size() == 2);
    CHECK(root.comments[0].text == " b ");
    CHECK(root.comments[0].before == 0);
    CHECK(root.comments[1].text == "c");
    CHECK(root.comments[1].before == 1);
    CHECK(root.comments[1].at == 31);
}

TEST_CASE("migrate: comments are written where they were; '--' inside one gets a space") {
    diag::DiagnosticSink sink;
    const std::string xml = migrated("<!---- x --- y --><Animdef><!--in--></Animdef>", sink);
    CHECK(xml == "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!--- - x - - - y -->\n<Animdef>\n  <!--in-->\n"
                 "</Animdef>\n");
    REQUIRE(sink.diagnostics().size() == 1);
    CHECK(sink.diagnostics()[0].id() == "MIGRATE_LITERAL_TEXT");
}

TEST_CASE("migrate: a looping Timeline from t0 > 0 gets tick L + t0 and a holding key per interpolator") {
    diag::DiagnosticSink sink;
    const std::string xml = migrated("<Animdef><Animation Target=\"SPATH:a\" Loop=\"3\"><Timeline>5 10 20</Timeline>"
                                     "<PosInterpolator>[0 0 0] [1 0 0] [2 0 0]</PosInterpolator>"
                                     "<SegSwitchInterpolator>\"a\" \"b\" \"c\"</SegSwitchInterpolator>"
                                     "<AxisRotInterpolator>0 90</AxisRotInterpolator></Animation></Animdef>",
                                     sink);
    CHECK(xml.find("<Timeline>5 10 20 25</Timeline>") != std::string::npos);
    CHECK(xml.find(">[0 0 0] [1 0 0] [2 0 0] [2 0 0]<") != std::string::npos);
    CHECK(xml.find(">\"a\" \"b\" \"b\" \"c\"<") != std::string::npos);  // a step interpolator shows "b" through tick 20
    CHECK(xml.find(">0 90</AxisRot") != std::string::npos);  // fewer keys than ticks: it holds its last anyway
}

TEST_CASE("migrate: timelines as HOOPS inserts them, sign fixes, and no inherited target") {
    diag::DiagnosticSink sink;
    const std::string xml = migrated(
        "<Animdef><Animation Target=\"SPATH:a\"><Timeline>+10 0 10</Timeline>"
        "<QuatRotInterpolator>[0 0 0 1] [[es 1] l 0 0 0 -1] [0 0 0 1]</QuatRotInterpolator>"
        "<Animation><Timeline>0 1</Timeline><ScaleInterpolator>[1 1 1] [2 2 2]</ScaleInterpolator></Animation>"
        "</Animation></Animdef>",
        sink);
    CHECK(xml.find("<Timeline>0 10</Timeline>") != std::string::npos);  // the second 10 replaces the first
    CHECK(xml.find(">[b 0 0 0 1] [ 0 0 0 1]</QuatRot") != std::string::npos);  // negated, 'l' and [es 1] gone
    CHECK(xml.find("<TargetObject Name=\"hoops-no-target\" Path=\"\"/>") != std::string::npos);
    CHECK(xml.find("<Animation Target=\"TOB:hoops-no-target\">") != std::string::npos);
}

TEST_CASE("migrate: a tab between two numbers of a key is refused where it is") {
    diag::DiagnosticSink sink;
    CHECK(migrated("<Animdef><Animation Target=\"SPATH:a\"><Timeline>0</Timeline><PosInterpolator>[1\t2 3]</PosInterpolator>"
                   "</Animation></Animdef>",
                   sink) == "<failed>");
    REQUIRE(!sink.diagnostics().empty());
    CHECK(sink.diagnostics()[0].message.starts_with("a tab or line break between two numbers"));
    CHECK(sink.diagnostics()[0].location.offset == 78);  // the tab
}
