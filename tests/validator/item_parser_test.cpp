// The item parser (validator/src/model/item_parser.cpp): keyframe items, timeline entries,
// Modifiers attributes, their XML decoding and the exact diagnostics they give.
#include "hsfanim/model/item_parser.h"

#include <doctest/doctest.h>

#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

// Readable failures: print diagnostic lists one per line.
namespace doctest {
template <>
struct StringMaker<std::vector<std::string>> {
    static String convert(const std::vector<std::string>& v) {
        std::string out = "{";
        for (const std::string& s : v) out += "\n  \"" + s + "\"";
        out += v.empty() ? "}" : "\n}";
        return String(out.c_str());
    }
};
}  // namespace doctest

namespace {

using hsfanim::diag::DiagnosticSink;
using hsfanim::diag::SourceFile;
using hsfanim::diag::SourcePtr;
using hsfanim::model::Curve;
using hsfanim::model::Interpolator;
using hsfanim::model::ItemParser;
using hsfanim::model::Key;
using hsfanim::model::ModKind;
using hsfanim::model::Modifiers;
using hsfanim::model::Offset;
using hsfanim::model::Timeline;

// One source text under a fake name; by default the whole text is the parsed range.
struct Parse {
    explicit Parse(std::string text)
        : source(std::make_shared<const SourceFile>("t.xml", std::move(text))),
          parser(source, sink) {}

    [[nodiscard]] Offset size() const { return static_cast<Offset>(source->text().size()); }

    Interpolator keys() { return keys(0, size()); }
    Interpolator keys(Offset begin, Offset end) {
        Interpolator ip;
        parser.keys(begin, end, "/Animdef/Animation/PosInterpolator", ip);
        return ip;
    }
    Timeline timeline() {
        Timeline t;
        parser.timeline(0, size(), "/Animdef/Animation/Timeline", t);
        return t;
    }
    Modifiers modifiers() { return modifiers(0, size()); }
    Modifiers modifiers(Offset begin, Offset end) {
        Modifiers m;
        parser.modifiers(begin, end, "/Animdef/Animation/PosInterpolator/@Modifiers", m);
        return m;
    }

    // "line:col: CODE: message", one per diagnostic, in report order.
    [[nodiscard]] std::vector<std::string> diags() const {
        std::vector<std::string> out;
        for (const auto& d : sink.diagnostics()) {
            const auto lc = source->line_col(d.location.offset);
            out.push_back(std::to_string(lc.line) + ":" + std::to_string(lc.col) + ": " +
                          std::string(d.id()) + ": " + d.message);
        }
        return out;
    }

    [[nodiscard]] Offset find(std::string_view what) const {
        return static_cast<Offset>(source->text().find(what));
    }

    SourcePtr source;
    DiagnosticSink sink;
    ItemParser parser;
};

using Strings = std::vector<std::string>;

std::vector<double> numbers_of(const Interpolator& ip, const Key& k) {
    return {ip.numbers.begin() + k.first, ip.numbers.begin() + k.first + k.count};
}

Strings key_diags(std::string text) {
    Parse p(std::move(text));
    (void)p.keys();
    return p.diags();
}

Strings timeline_diags(std::string text) {
    Parse p(std::move(text));
    (void)p.timeline();
    return p.diags();
}

Strings modifier_diags(std::string text) {
    Parse p(std::move(text));
    (void)p.modifiers();
    return p.diags();
}

}  // namespace

// ---- keyframe items: the syntax forms of DECISIONS §3 and the reference §4 -----------

TEST_CASE("item_parser: plain bracketed key") {
    Parse p("[0 1 2]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Key& k = ip.keys[0];
    CHECK(k.at == 0);
    CHECK(k.end == 7);
    CHECK(k.first == 0);
    CHECK(numbers_of(ip, k) == std::vector<double>{0, 1, 2});
    CHECK_FALSE(k.has_text);
    CHECK(ip.modifiers_of(k).empty());
    CHECK(ip.modifiers_of(k).curve == Curve::unset);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: spline key [b 1 2 3]") {
    Parse p("[b 1 2 3]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Modifiers& m = ip.modifiers_of(ip.keys[0]);
    CHECK(m.curve == Curve::hermite);
    REQUIRE(m.token_count == 1);
    CHECK(m.tokens[0].kind == ModKind::hermite);
    CHECK(m.tokens[0].at == 1);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{1, 2, 3});
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: eased key [[ea] 1 2 3]") {
    Parse p("[[ea] 1 2 3]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Modifiers& m = ip.modifiers_of(ip.keys[0]);
    CHECK(m.ease);
    CHECK(m.curve == Curve::unset);
    REQUIRE(m.token_count == 1);
    CHECK(m.tokens[0].kind == ModKind::ease);
    CHECK(m.tokens[0].at == 1);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{1, 2, 3});
    CHECK(ip.keys[0].end == 12);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: quaternion key as HOOPS writes it [ l x y z w]") {
    Parse p("[ l 0.707107 0 0 0.707107]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    CHECK(ip.modifiers_of(ip.keys[0]).curve == Curve::linear);
    CHECK(ip.modifiers_of(ip.keys[0]).tokens[0].at == 2);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{0.707107, 0, 0, 0.707107});
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: extra spins [[es 2] l 0 0 0 1]") {
    Parse p("[[es 2] l 0 0 0 1]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Modifiers& m = ip.modifiers_of(ip.keys[0]);
    REQUIRE(m.spins.has_value());
    CHECK(*m.spins == 2);
    CHECK(m.curve == Curve::linear);
    REQUIRE(m.token_count == 2);
    CHECK(m.tokens[0].kind == ModKind::spins);
    CHECK(m.tokens[0].at == 1);
    CHECK(m.tokens[1].kind == ModKind::linear);
    CHECK(m.tokens[1].at == 8);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{0, 0, 0, 1});
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: TCB parameters [[t 0.5 -0.5 1] 1 2 3]") {
    Parse p("[[t 0.5 -0.5 1] 1 2 3]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Modifiers& m = ip.modifiers_of(ip.keys[0]);
    CHECK(m.curve == Curve::tcb);
    CHECK(m.tension == 0.5);
    CHECK(m.continuity == -0.5);
    CHECK(m.bias == 1);
    CHECK(m.tokens[0].kind == ModKind::tcb);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{1, 2, 3});
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: TCB defaults: bare t, and missing parameters are 0") {
    Parse p("[t 1 2 3] [[t 0.25] 1 2 3] [[t] 4 5 6]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 3);
    CHECK(ip.modifiers_of(ip.keys[0]).curve == Curve::tcb);
    CHECK(ip.modifiers_of(ip.keys[0]).tension == 0);
    CHECK(ip.modifiers_of(ip.keys[1]).tension == 0.25);
    CHECK(ip.modifiers_of(ip.keys[1]).continuity == 0);
    CHECK(ip.modifiers_of(ip.keys[1]).bias == 0);
    CHECK(ip.modifiers_of(ip.keys[2]).curve == Curve::tcb);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: angles bare and bracketed: 90 [90]") {
    Parse p("90 [90]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 2);
    CHECK(ip.keys[0].at == 0);
    CHECK(ip.keys[0].end == 2);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{90});
    CHECK(ip.keys[1].at == 3);
    CHECK(ip.keys[1].end == 7);
    CHECK(ip.keys[1].first == 1);
    CHECK(numbers_of(ip, ip.keys[1]) == std::vector<double>{90});
    CHECK(ip.modifiers_of(ip.keys[1]).empty());
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: only keys with modifiers or a string have an extra entry") {
    // Keys are the bulk of a large file's model: a plain key holds no heap
    // object, and its modifiers and string read as empty.
    static_assert(sizeof(Key) <= 24);
    static_assert(sizeof(hsfanim::model::TimelineEntry) <= 16);
    Parse p("[0 1 2] [b 3 4 5] \"SPATH:a\" 6 *");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 5);
    REQUIRE(ip.key_extras.size() == 3);
    CHECK(ip.keys[0].extra == Key::no_extra);
    CHECK(ip.modifiers_of(ip.keys[0]).empty());
    CHECK(ip.text_of(ip.keys[0]).empty());
    CHECK(ip.text_at_of(ip.keys[0]) == 0);
    CHECK(ip.keys[1].extra == 0);
    CHECK(ip.modifiers_of(ip.keys[1]).curve == Curve::hermite);
    CHECK(ip.keys[2].extra == 1);
    CHECK(ip.text_of(ip.keys[2]) == "SPATH:a");
    CHECK(ip.text_at_of(ip.keys[2]) == 19);
    CHECK(ip.keys[3].extra == Key::no_extra);
    CHECK(ip.keys[4].extra == 2);
    CHECK(ip.modifiers_of(ip.keys[4]).hold);
    CHECK(p.diags().empty());
}

// Every element's vectors stay in the model to the end of the run: they are
// collected in the parser's own storage and copied once, at their size.
TEST_CASE("item_parser: an element of few items leaves no spare room in its vectors") {
    Parse p("[0 1 2] [b 3 4 5] \"SPATH:a\" 6 * [d 7 8 9]");
    const Interpolator ip = p.keys();
    CHECK(ip.keys.size() == 6);
    CHECK(ip.keys.capacity() == ip.keys.size());
    CHECK(ip.numbers.size() == 10);
    CHECK(ip.numbers.capacity() == ip.numbers.size());
    CHECK(ip.key_extras.size() == 4);
    CHECK(ip.key_extras.capacity() == ip.key_extras.size());

    Parse q("0 [d 10] 20 30 [l 40]");
    const Timeline t = q.timeline();
    CHECK(t.entries.size() == 5);
    CHECK(t.entries.capacity() == t.entries.size());
    CHECK(t.entry_modifiers.size() == 2);
    CHECK(t.entry_modifiers.capacity() == t.entry_modifiers.size());
}

// Beyond a sample of items, the rest goes straight into the element's vectors,
// sized from the sample: the items read before and after must index the same
// numbers and extras either way.
TEST_CASE("item_parser: many items, and elements parsed one after another, keep their own values") {
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += i % 7 == 0 ? "[b " : "[";
        text += std::to_string(i) + " " + std::to_string(i + 1) + " " + std::to_string(i + 2) + "] ";
        if (i % 50 == 0) text += "\"S" + std::to_string(i) + "\" ";
    }
    const std::string second = "[d 5 6 7] [8 9 10]";
    Parse p(text + second);
    const auto first_end = static_cast<Offset>(text.size());
    const Interpolator a = p.keys(0, first_end);
    const Interpolator b = p.keys(first_end, p.size());
    REQUIRE(a.keys.size() == 306);
    std::size_t key = 0;
    for (int i = 0; i < 300; ++i, ++key) {
        const Key& k = a.keys[key];
        REQUIRE(k.count == 3);
        CHECK(numbers_of(a, k) == std::vector<double>{double(i), double(i + 1), double(i + 2)});
        CHECK(a.modifiers_of(k).curve == (i % 7 == 0 ? Curve::hermite : Curve::unset));
        if (i % 50 == 0) {
            ++key;
            CHECK(a.text_of(a.keys[key]) == "S" + std::to_string(i));
        }
    }
    REQUIRE(b.keys.size() == 2);
    CHECK(numbers_of(b, b.keys[0]) == std::vector<double>{5, 6, 7});
    CHECK(b.modifiers_of(b.keys[0]).curve == Curve::discrete);
    CHECK(numbers_of(b, b.keys[1]) == std::vector<double>{8, 9, 10});
    CHECK(b.modifiers_of(b.keys[1]).empty());
    CHECK(b.key_extras.size() == 1);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: keys parsed into an interpolator that has some are appended") {
    Parse p("[b 1 2 3] \"S\" [4 5 6] [d 7 8 9]");
    Interpolator ip;
    const auto split = static_cast<Offset>(p.source->text().find("[4"));
    p.parser.keys(0, split, "/Animdef/Animation/PosInterpolator", ip);
    p.parser.keys(split, p.size(), "/Animdef/Animation/PosInterpolator", ip);
    REQUIRE(ip.keys.size() == 4);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{1, 2, 3});
    CHECK(ip.modifiers_of(ip.keys[0]).curve == Curve::hermite);
    CHECK(ip.text_of(ip.keys[1]) == "S");
    CHECK(numbers_of(ip, ip.keys[2]) == std::vector<double>{4, 5, 6});
    CHECK(ip.modifiers_of(ip.keys[2]).empty());
    CHECK(numbers_of(ip, ip.keys[3]) == std::vector<double>{7, 8, 9});
    CHECK(ip.modifiers_of(ip.keys[3]).curve == Curve::discrete);
}

TEST_CASE("item_parser: only timeline entries with modifiers have an extra entry") {
    Parse p("0 [d 10] 20");
    const Timeline t = p.timeline();
    REQUIRE(t.entries.size() == 3);
    REQUIRE(t.entry_modifiers.size() == 1);
    CHECK(t.entries[0].extra == hsfanim::model::TimelineEntry::no_extra);
    CHECK(t.entries[1].extra == 0);
    CHECK(t.modifiers_of(t.entries[1]).curve == Curve::discrete);
    CHECK(t.modifiers_of(t.entries[2]).empty());
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: quoted segment path keeps its spaces, without the quotes") {
    Parse p("\"SPATH:MODEL/a b\"");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Key& k = ip.keys[0];
    CHECK(k.has_text);
    CHECK(ip.text_of(k) == "SPATH:MODEL/a b");
    CHECK(ip.text_at_of(k) == 1);
    CHECK(k.at == 0);
    CHECK(k.end == 17);
    CHECK(k.count == 0);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: discrete morph id in brackets [d quoted]") {
    Parse p("[d \"SPATH:3\"]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    const Key& k = ip.keys[0];
    CHECK(ip.modifiers_of(k).curve == Curve::discrete);
    CHECK(k.has_text);
    CHECK(ip.text_of(k) == "SPATH:3");
    CHECK(ip.text_at_of(k) == 4);
    CHECK(k.count == 0);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: hold keys, bare and bracketed") {
    Parse p("* [*]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 2);
    for (const Key& k : ip.keys) {
        CHECK(ip.modifiers_of(k).hold);
        CHECK(k.count == 0);
        CHECK_FALSE(k.has_text);
        REQUIRE(ip.modifiers_of(k).token_count == 1);
        CHECK(ip.modifiers_of(k).tokens[0].kind == ModKind::hold);
    }
    CHECK(ip.modifiers_of(ip.keys[0]).tokens[0].at == 0);
    CHECK(ip.modifiers_of(ip.keys[1]).tokens[0].at == 3);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: instance-create string with its field separators") {
    Parse p("\"a$$b$$faces = red\"");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    CHECK(ip.text_of(ip.keys[0]) == "a$$b$$faces = red");
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: bare word is a string key") {
    Parse p("SPATH:MODEL/a SPATH:MODEL/b");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 2);
    CHECK(ip.text_of(ip.keys[0]) == "SPATH:MODEL/a");
    CHECK(ip.text_of(ip.keys[1]) == "SPATH:MODEL/b");
    CHECK(ip.text_at_of(ip.keys[1]) == 14);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: other modifiers: f fl r c, and [v x y z] inside an item") {
    Parse p("[f 1 2 3] [fl 1 2 3] [r 0 0 0 1] [c 1 1 1] [[v 0 1 0] 5]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 5);
    CHECK(ip.modifiers_of(ip.keys[0]).curve == Curve::follow);
    CHECK(ip.modifiers_of(ip.keys[1]).curve == Curve::follow_linear);
    CHECK(ip.modifiers_of(ip.keys[2]).relative);
    CHECK(ip.modifiers_of(ip.keys[3]).tokens[0].kind == ModKind::constant);
    REQUIRE(ip.modifiers_of(ip.keys[4]).axis.has_value());
    CHECK((*ip.modifiers_of(ip.keys[4]).axis == hsfanim::model::Vec3{0, 1, 0}));
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: numbers: signs, fractions, exponents") {
    Parse p("[+1 -2 .5 -.25 1. 1e3 2.5E-2 007]");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 1);
    CHECK(numbers_of(ip, ip.keys[0]) ==
          std::vector<double>{1, -2, 0.5, -0.25, 1, 1000, 0.025, 7});
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: several items across lines and tabs") {
    Parse p("\n\t\t[0 0 0] [b 0 2 0]\r\n\t\t[0 2 1]\n\t");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 3);
    CHECK(ip.modifiers_of(ip.keys[1]).curve == Curve::hermite);
    CHECK(ip.keys[2].first == 6);
    CHECK(p.source->line_col(ip.keys[2].at).line == 3);
    CHECK(p.source->line_col(ip.keys[2].at).col == 3);
    CHECK(ip.numbers.size() == 9);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: a sub-range of the source keeps absolute offsets") {
    Parse p("<PosInterpolator>[1 2 3] [b 4 5 6]</PosInterpolator>");
    const Offset begin = p.find("[1");
    const Interpolator ip = p.keys(begin, p.find("</"));
    REQUIRE(ip.keys.size() == 2);
    CHECK(ip.keys[0].at == begin);
    CHECK(ip.modifiers_of(ip.keys[1]).tokens[0].at == p.find("b 4"));
    CHECK(ip.keys[1].end == p.find("</"));
}

// ---- timelines --------------------------------------------------------------------------

TEST_CASE("item_parser: timeline 0 10 [d 20] [[ea] 30]") {
    Parse p("0 10 [d 20] [[ea] 30]");
    const Timeline t = p.timeline();
    REQUIRE(t.entries.size() == 4);
    CHECK(t.entries[0].tick == 0);
    CHECK(t.entries[1].tick == 10);
    CHECK(t.entries[2].tick == 20);
    CHECK(t.entries[3].tick == 30);
    CHECK(t.entries[0].at == 0);
    CHECK(t.entries[1].at == 2);
    CHECK(t.entries[2].at == 5);
    CHECK(t.entries[3].at == 12);
    CHECK(t.modifiers_of(t.entries[0]).empty());
    CHECK(t.modifiers_of(t.entries[2]).curve == Curve::discrete);
    CHECK(t.modifiers_of(t.entries[2]).tokens[0].at == 6);
    CHECK(t.modifiers_of(t.entries[3]).ease);
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: timeline ticks: signs and wide values are stored as written") {
    Parse p("+7 -3 007 9000000000");
    const Timeline t = p.timeline();
    REQUIRE(t.entries.size() == 4);
    CHECK(t.entries[0].tick == 7);
    CHECK(t.entries[1].tick == -3);
    CHECK(t.entries[2].tick == 7);
    CHECK(t.entries[3].tick == 9000000000);
    CHECK(p.diags().empty());
}

// ---- Modifiers attributes -------------------------------------------------------------

TEST_CASE("item_parser: Modifiers attribute forms") {
    SUBCASE("b") {
        Parse p("b");
        const Modifiers m = p.modifiers();
        CHECK(m.curve == Curve::hermite);
        CHECK(m.token_count == 1);
        CHECK(p.diags().empty());
    }
    SUBCASE("[ea] l") {
        Parse p("[ea] l");
        const Modifiers m = p.modifiers();
        CHECK(m.ease);
        CHECK(m.curve == Curve::linear);
        REQUIRE(m.token_count == 2);
        CHECK(m.tokens[1].at == 5);
        CHECK(p.diags().empty());
    }
    SUBCASE("[t 0.5 0 0]") {
        Parse p("[t 0.5 0 0]");
        const Modifiers m = p.modifiers();
        CHECK(m.curve == Curve::tcb);
        CHECK(m.tension == 0.5);
        CHECK(p.diags().empty());
    }
    SUBCASE("v 0 1 0 and [v 0 1 0]") {
        for (const char* text : {"v 0 1 0", "[v 0 1 0]", " [ v 0 1 0 ] "}) {
            Parse p(text);
            const Modifiers m = p.modifiers();
            REQUIRE(m.axis.has_value());
            CHECK((*m.axis == hsfanim::model::Vec3{0, 1, 0}));
            REQUIRE(m.token_count == 1);
            CHECK(m.tokens[0].kind == ModKind::axis);
            CHECK(p.diags().empty());
        }
    }
    SUBCASE("the whole list in one pair of brackets") {
        Parse p("[b [ea] [es 3]]");
        const Modifiers m = p.modifiers();
        CHECK(m.curve == Curve::hermite);
        CHECK(m.ease);
        CHECK(m.spins == 3);
        CHECK(m.token_count == 3);
        CHECK(p.diags().empty());
    }
    SUBCASE("[v 0 0 1 l]: a bracketed list with a bare axis") {
        Parse p("[v 0 0 1 l]");
        const Modifiers m = p.modifiers();
        CHECK(m.axis.has_value());
        CHECK(m.curve == Curve::linear);
        CHECK(p.diags().empty());
    }
    SUBCASE("empty") {
        for (const char* text : {"", "  ", "[]"}) {
            Parse p(text);
            CHECK(p.modifiers().empty());
            CHECK(p.diags().empty());
        }
    }
    SUBCASE("an attribute value inside a tag, with a character reference") {
        Parse p("<AxisRotInterpolator Modifiers=\"[v 0 &#49; 0]\">");
        const Offset begin = p.find("[v");
        const Modifiers m = p.modifiers(begin, p.find("\">"));
        REQUIRE(m.axis.has_value());
        CHECK((*m.axis == hsfanim::model::Vec3{0, 1, 0}));
        CHECK(m.tokens[0].at == begin);
        CHECK(p.diags().empty());
    }
}

// ---- diagnostics, exact -------------------------------------------------------------------

TEST_CASE("item_parser: unknown modifier inside an item, line 3 col 9") {
    Parse p("<PosInterpolator>\n\t[0 0 0]\n\t[1 2] [ee 1 2 3]\n</PosInterpolator>");
    const Interpolator ip = p.keys(p.find("\n"), p.find("</"));
    CHECK(p.diags() == Strings{"3:9: MODIFIER_UNKNOWN: unknown modifier 'ee'; did you mean 'ea'?"});
    CHECK(ip.keys.size() == 3);  // the bad item still counts as a key
}

TEST_CASE("item_parser: unknown modifier suggestions stay simple") {
    CHECK(key_diags("[x 1]") == Strings{"1:2: MODIFIER_UNKNOWN: unknown modifier 'x'"});
    CHECK(key_diags("[B 1]") ==
          Strings{"1:2: MODIFIER_UNKNOWN: unknown modifier 'B'; did you mean 'b'?"});
    CHECK(key_diags("[lf 1]") ==
          Strings{"1:2: MODIFIER_UNKNOWN: unknown modifier 'lf'; did you mean 'l'?"});
    CHECK(key_diags("[[ex 2] 1]") ==
          Strings{"1:3: MODIFIER_UNKNOWN: unknown modifier 'ex'; did you mean 'ea'?"});
    CHECK(key_diags("[abc 1]") == Strings{"1:2: MODIFIER_UNKNOWN: unknown modifier 'abc'"});
}

TEST_CASE("item_parser: malformed numbers") {
    CHECK(key_diags("[1.2.3 0 0]") ==
          Strings{"1:2: NUMBER_INVALID: '1.2.3' is not a valid number"});
    CHECK(key_diags("1.2.3") == Strings{"1:1: NUMBER_INVALID: '1.2.3' is not a valid number"});
    CHECK(key_diags("[0 12abc]") ==
          Strings{"1:4: NUMBER_INVALID: '12abc' is not a valid number"});
    CHECK(key_diags("[1,5 0]") == Strings{"1:2: NUMBER_INVALID: '1,5' is not a valid number"});
    CHECK(key_diags("[1e 0]") == Strings{"1:2: NUMBER_INVALID: '1e' is not a valid number"});
    CHECK(key_diags("[- 0]") == Strings{"1:2: NUMBER_INVALID: '-' is not a valid number"});
    CHECK(key_diags("[0x10]") == Strings{"1:2: NUMBER_INVALID: '0x10' is not a valid number"});
}

TEST_CASE("item_parser: NaN and infinities are refused") {
    CHECK(key_diags("nan") ==
          Strings{"1:1: NUMBER_INVALID: 'nan' is not a valid number (not finite)"});
    CHECK(key_diags("[0 NaN 0]") ==
          Strings{"1:4: NUMBER_INVALID: 'NaN' is not a valid number (not finite)"});
    CHECK(key_diags("[-inf 0 0]") ==
          Strings{"1:2: NUMBER_INVALID: '-inf' is not a valid number (not finite)"});
    CHECK(key_diags("[Infinity]") ==
          Strings{"1:2: NUMBER_INVALID: 'Infinity' is not a valid number (not finite)"});
}

TEST_CASE("item_parser: out-of-range numbers") {
    CHECK(key_diags("[1e400 0 0]") ==
          Strings{"1:2: NUMBER_INVALID: '1e400' is not a valid number (out of range)"});
    // Beyond FLT_MAX but a fine double: still refused, it would be infinite in a float.
    CHECK(key_diags("[0 -3.5e38]") ==
          Strings{"1:4: NUMBER_INVALID: '-3.5e38' is not a valid number (out of range)"});
    CHECK(key_diags("[3.4e38]").empty());
}

TEST_CASE("item_parser: unterminated bracket") {
    Parse p("[1 2 3]\n  [4 5 6\n  [7 8 9]");
    const Interpolator ip = p.keys();
    CHECK(p.diags() == Strings{"2:3: ITEM_SYNTAX: unterminated '['"});
    REQUIRE(ip.keys.size() == 1);
    CHECK(ip.numbers.size() == 3);
}

TEST_CASE("item_parser: unterminated bracket hides the problems read inside it") {
    CHECK(key_diags("[1 [2 3] x") == Strings{"1:1: ITEM_SYNTAX: unterminated '['"});
    CHECK(key_diags("[[ea 1 2 3") == Strings{"1:1: ITEM_SYNTAX: unterminated '['"});
}

TEST_CASE("item_parser: unterminated quote") {
    CHECK(key_diags("\"SPATH:a\" \"SPATH:b [1 2 3]") ==
          Strings{"1:11: ITEM_SYNTAX: unterminated string"});
    CHECK(key_diags("[d \"SPATH:3]") == Strings{"1:4: ITEM_SYNTAX: unterminated string"});
}

TEST_CASE("item_parser: stray closing bracket") {
    Parse p("[1 2 3]] 4");
    const Interpolator ip = p.keys();
    CHECK(p.diags() == Strings{"1:8: ITEM_SYNTAX: unexpected ']'"});
    CHECK(ip.keys.size() == 2);
}

TEST_CASE("item_parser: modifier after the values") {
    CHECK(key_diags("[1 2 b 3]") ==
          Strings{"1:6: ITEM_SYNTAX: modifier 'b' must come before the values"});
    CHECK(key_diags("[1 2 3 [ea]]") ==
          Strings{"1:8: ITEM_SYNTAX: modifier 'ea' must come before the values"});
    CHECK(key_diags("[\"SPATH:3\" d]") ==
          Strings{"1:12: ITEM_SYNTAX: modifier 'd' must come before the values"});
    CHECK(key_diags("[1 [2 3]]") == Strings{"1:4: ITEM_SYNTAX: unexpected '[' inside an item"});
}

TEST_CASE("item_parser: [es N] needs exactly one integer") {
    CHECK(key_diags("[[es] 0 0 0 1]") ==
          Strings{"1:2: ITEM_SYNTAX: '[es N]' takes exactly one integer, found 0"});
    CHECK(key_diags("[[es 1 2] 0 0 0 1]") ==
          Strings{"1:2: ITEM_SYNTAX: '[es N]' takes exactly one integer, found 2"});
    CHECK(key_diags("[[es 1.5] 0 0 0 1]") ==
          Strings{"1:6: ITEM_SYNTAX: '[es N]' needs an integer, not '1.5'"});
    CHECK(key_diags("[es 2 0 0 0 1]") ==
          Strings{"1:2: ITEM_SYNTAX: 'es' takes its count in brackets: [es N]"});
    CHECK(key_diags("[[es 1] [es 2] 0 0 0 1]") ==
          Strings{"1:9: ITEM_SYNTAX: '[es N]' given twice"});
}

TEST_CASE("item_parser: parameter counts of the other groups") {
    CHECK(key_diags("[[t 1 2 3 4] 0]") ==
          Strings{"1:2: ITEM_SYNTAX: '[t T C B]' takes at most 3 values, found 4"});
    CHECK(key_diags("[[v 1 2] 0]") ==
          Strings{"1:2: ITEM_SYNTAX: '[v x y z]' takes exactly 3 values, found 2"});
    CHECK(key_diags("[[ea 1] 0]") == Strings{"1:2: ITEM_SYNTAX: '[ea]' takes no values"});
    CHECK(key_diags("[[1 2] 3]") ==
          Strings{"1:2: ITEM_SYNTAX: expected a modifier name after '['"});
    CHECK(key_diags("[[t a] 3]") ==
          Strings{"1:5: ITEM_SYNTAX: expected a number in '[t ...]', not 'a'"});
    CHECK(key_diags("[[t \"a\"] 3]") ==
          Strings{"1:5: ITEM_SYNTAX: expected a number in '[t ...]', not a string"});
    CHECK(key_diags("[[t [ea]] 3]") ==
          Strings{"1:5: ITEM_SYNTAX: expected a number in '[t ...]', not '['"});
    CHECK(key_diags("[v 0 1 0]") ==
          Strings{"1:2: ITEM_SYNTAX: 'v' takes its axis in brackets here: [v x y z]"});
}

TEST_CASE("item_parser: conflicting curve modifiers keep the first") {
    Parse p("[l b 1 2 3]");
    const Interpolator ip = p.keys();
    CHECK(p.diags() ==
          Strings{"1:4: MODIFIER_CONFLICT: modifiers 'l' and 'b' contradict each other"});
    REQUIRE(ip.keys.size() == 1);
    CHECK(ip.modifiers_of(ip.keys[0]).curve == Curve::linear);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{1, 2, 3});
    // The same curve twice is redundant, not contradictory.
    CHECK(key_diags("[b b 1 2 3]").empty());
    CHECK(key_diags("[d [t 1] 0]") ==
          Strings{"1:4: MODIFIER_CONFLICT: modifiers 'd' and 't' contradict each other"});
}

TEST_CASE("item_parser: too many modifiers, too many strings") {
    CHECK(key_diags("[l ea r c * ea [es 1] 1]") ==
          Strings{"1:16: ITEM_SYNTAX: too many modifiers (at most 6)"});
    CHECK(key_diags("[\"a\" \"b\"]") ==
          Strings{"1:6: ITEM_SYNTAX: an item holds at most one string"});
}

TEST_CASE("item_parser: every problem of an element is reported, one per item") {
    Parse p("[1 2.3.4 5.5.5] [x 1] [1 2 3] ] [0 0 nan]");
    const Interpolator ip = p.keys();
    CHECK(p.diags() == Strings{
                           "1:4: NUMBER_INVALID: '2.3.4' is not a valid number",
                           "1:18: MODIFIER_UNKNOWN: unknown modifier 'x'",
                           "1:31: ITEM_SYNTAX: unexpected ']'",
                           "1:38: NUMBER_INVALID: 'nan' is not a valid number (not finite)",
                       });
    CHECK(ip.keys.size() == 4);
    CHECK(numbers_of(ip, ip.keys[2]) == std::vector<double>{1, 2, 3});
}

TEST_CASE("item_parser: timeline diagnostics") {
    Parse p("0 10.5 1e2 20");
    const Timeline t = p.timeline();
    CHECK(p.diags() == Strings{"1:3: TICK_NOT_INTEGER: tick '10.5' is not an integer",
                               "1:8: TICK_NOT_INTEGER: tick '1e2' is not an integer"});
    // A non-integer keeps its place (truncated), so counts and order still line up.
    REQUIRE(t.entries.size() == 4);
    CHECK(t.entries[1].tick == 10);
    CHECK(t.entries[2].tick == 100);

    CHECK(timeline_diags("[d 10.5]") ==
          Strings{"1:4: TICK_NOT_INTEGER: tick '10.5' is not an integer"});
    CHECK(timeline_diags("0 [d] 10") == Strings{"1:3: ITEM_SYNTAX: timeline entry has no tick"});
    CHECK(timeline_diags("[10 20]") ==
          Strings{"1:5: ITEM_SYNTAX: timeline entry holds more than one tick"});
    CHECK(timeline_diags("0 \"x\" 10") ==
          Strings{"1:3: ITEM_SYNTAX: expected a tick, not a string"});
    CHECK(timeline_diags("0 abc * 10") ==
          Strings{"1:3: ITEM_SYNTAX: expected a tick, not 'abc'",
                  "1:7: ITEM_SYNTAX: expected a tick, not '*'"});
    CHECK(timeline_diags("[ea 0]").empty());
    CHECK(timeline_diags("[10 d]") ==
          Strings{"1:5: ITEM_SYNTAX: modifier 'd' must come before the tick"});
    CHECK(timeline_diags("[\"x\" 10]") ==
          Strings{"1:2: ITEM_SYNTAX: expected a tick, not a string"});
    CHECK(timeline_diags("12abc") ==
          Strings{"1:1: NUMBER_INVALID: '12abc' is not a valid number"});
    CHECK(timeline_diags("99999999999999999999") ==
          Strings{"1:1: NUMBER_INVALID: '99999999999999999999' is not a valid number (out of "
                  "range)"});
    CHECK(timeline_diags("0 [10") == Strings{"1:3: ITEM_SYNTAX: unterminated '['"});
    CHECK(timeline_diags("0 ] 10") == Strings{"1:3: ITEM_SYNTAX: unexpected ']'"});
    CHECK(timeline_diags("[q 10]") == Strings{"1:2: MODIFIER_UNKNOWN: unknown modifier 'q'"});
}

TEST_CASE("item_parser: Modifiers attribute diagnostics") {
    CHECK(modifier_diags("b 0.5") ==
          Strings{"1:3: ITEM_SYNTAX: unexpected number '0.5'; parameters go inside the "
                  "modifier's brackets, as in [t 0.5 0 0]"});
    CHECK(modifier_diags("v 0 1") ==
          Strings{"1:1: ITEM_SYNTAX: 'v' takes exactly 3 numbers: v x y z"});
    CHECK(modifier_diags("v 0 1 0 0") ==
          Strings{"1:9: ITEM_SYNTAX: unexpected number '0'; parameters go inside the "
                  "modifier's brackets, as in [t 0.5 0 0]"});
    CHECK(modifier_diags("l \"x\"") ==
          Strings{"1:3: ITEM_SYNTAX: unexpected string in a modifier list"});
    CHECK(modifier_diags("SPATH:x") ==
          Strings{"1:1: ITEM_SYNTAX: expected a modifier, not 'SPATH:x'"});
    CHECK(modifier_diags("[b l]") ==
          Strings{"1:4: MODIFIER_CONFLICT: modifiers 'b' and 'l' contradict each other"});
    CHECK(modifier_diags("bb [zz]") ==
          Strings{"1:1: MODIFIER_UNKNOWN: unknown modifier 'bb'; did you mean 'b'?",
                  "1:5: MODIFIER_UNKNOWN: unknown modifier 'zz'"});
    CHECK(modifier_diags("[ea") == Strings{"1:1: ITEM_SYNTAX: unterminated '['"});
    CHECK(modifier_diags("l ]") == Strings{"1:3: ITEM_SYNTAX: unexpected ']'"});
    CHECK(modifier_diags("[es]") ==
          Strings{"1:1: ITEM_SYNTAX: '[es N]' takes exactly one integer, found 0"});
    CHECK(modifier_diags("[es 1 2]") ==
          Strings{"1:1: ITEM_SYNTAX: '[es N]' takes exactly one integer, found 2"});
    CHECK(modifier_diags("es") ==
          Strings{"1:1: ITEM_SYNTAX: 'es' takes its count in brackets: [es N]"});
    CHECK(modifier_diags("[es 1.5]") ==
          Strings{"1:5: ITEM_SYNTAX: '[es N]' needs an integer, not '1.5'"});
    CHECK(modifier_diags("v 0 x 0") ==
          Strings{"1:1: ITEM_SYNTAX: 'v' takes exactly 3 numbers: v x y z",
                  "1:5: MODIFIER_UNKNOWN: unknown modifier 'x'",
                  "1:7: ITEM_SYNTAX: unexpected number '0'; parameters go inside the "
                  "modifier's brackets, as in [t 0.5 0 0]"});
}

// ---- XML decoding and offset mapping --------------------------------------------------------

TEST_CASE("item_parser: entities decode, and offsets after them stay exact") {
    Parse p("\"SPATH:A&amp;B\" 1.2.3");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 2);
    CHECK(ip.text_of(ip.keys[0]) == "SPATH:A&B");
    CHECK(ip.text_at_of(ip.keys[0]) == 1);
    CHECK(ip.keys[0].end == 15);
    CHECK(ip.keys[1].at == 16);
    CHECK(p.diags() == Strings{"1:17: NUMBER_INVALID: '1.2.3' is not a valid number"});
}

TEST_CASE("item_parser: all five predefined entities and character references") {
    Parse p("&quot;a b&quot; \"&lt;&gt;&apos;&amp;\"");
    const Interpolator ip = p.keys();
    REQUIRE(ip.keys.size() == 2);
    CHECK(ip.text_of(ip.keys[0]) == "a b");
    CHECK(ip.keys[0].at == 0);
    CHECK(ip.text_at_of(ip.keys[0]) == 6);
    CHECK(ip.keys[0].end == 15);
    CHECK(ip.text_of(ip.keys[1]) == "<>'&");
    CHECK(ip.keys[1].at == 16);

    Parse q("\"&#65;&#x42;&#xe9;&#x20AC;&#x1F600;\"");
    const Interpolator iq = q.keys();
    REQUIRE(iq.keys.size() == 1);
    CHECK(iq.text_of(iq.keys[0]) == "AB\xC3\xA9\xE2\x82\xAC\xF0\x9F\x98\x80");
    CHECK(p.diags().empty());
    CHECK(q.diags().empty());
}

TEST_CASE("item_parser: character references as separators and brackets") {
    Parse p("[1&#32;2&#10;3&#x5D; 4&#9;5x");
    const Interpolator ip = p.keys();
    CHECK(p.diags() == Strings{"1:27: NUMBER_INVALID: '5x' is not a valid number"});
    REQUIRE(ip.keys.size() == 3);
    CHECK(numbers_of(ip, ip.keys[0]) == std::vector<double>{1, 2, 3});
    CHECK(ip.keys[0].end == p.find(" 4"));  // the ']' came from "&#x5D;"
    CHECK(ip.keys[1].at == p.find("4&"));
}

TEST_CASE("item_parser: a bad token after a comment") {
    Parse p("[1 2 3] <!-- [a] \"b -->\n  1.2.3");
    const Interpolator ip = p.keys();
    CHECK(p.diags() == Strings{"2:3: NUMBER_INVALID: '1.2.3' is not a valid number"});
    CHECK(ip.keys.size() == 2);
}

TEST_CASE("item_parser: comments, processing instructions and tags separate tokens") {
    Parse p("1<!---->2<?pi [ ?>3<Child a=\"x>y\"/>4</Child>5");
    const Interpolator ip = p.keys();
    CHECK(ip.numbers == std::vector<double>{1, 2, 3, 4, 5});
    REQUIRE(ip.keys.size() == 5);
    CHECK(ip.keys[4].at == p.find("5"));
    CHECK(p.diags().empty());
}

TEST_CASE("item_parser: CDATA text is taken verbatim, with its own offsets") {
    Parse p("[0 0 0] <![CDATA[[1 2 3] 4x]]> [5 6 7]");
    const Interpolator ip = p.keys();
    CHECK(p.diags() == Strings{"1:26: NUMBER_INVALID: '4x' is not a valid number"});
    REQUIRE(ip.keys.size() == 4);
    CHECK(ip.keys[1].at == p.find("[1"));
    CHECK(ip.keys[1].end == p.find(" 4x"));
    CHECK(ip.keys[3].at == p.find("[5"));

    Parse q("<![CDATA[\"a&amp;<b>\"]]>");
    const Interpolator iq = q.keys();
    REQUIRE(iq.keys.size() == 1);
    CHECK(iq.text_of(iq.keys[0]) == "a&amp;<b>");
    CHECK(iq.text_at_of(iq.keys[0]) == 10);
}

TEST_CASE("item_parser: a bad token inside CDATA, on a later line") {
    Parse p("\t[0 0 0]\n\t<![CDATA[\n\t\t[1 2 1.2.3]]]>");
    (void)p.keys();
    CHECK(p.diags() == Strings{"3:8: NUMBER_INVALID: '1.2.3' is not a valid number"});
}

TEST_CASE("item_parser: decoded and raw ranges give the same keys") {
    const std::string plain = "[b 1 2 3] [[ea] 4 5 6]\n\t\"SPATH:x\" 90 *";
    Parse a(plain);
    Parse b(plain + "<!-- -->");
    const Interpolator ia = a.keys();
    const Interpolator ib = b.keys();
    REQUIRE(ia.keys.size() == ib.keys.size());
    CHECK(ia.numbers == ib.numbers);
    for (std::size_t i = 0; i < ia.keys.size(); ++i) {
        CHECK(ia.keys[i].at == ib.keys[i].at);
        CHECK(ia.keys[i].end == ib.keys[i].end);
        CHECK(ia.text_of(ia.keys[i]) == ib.text_of(ib.keys[i]));
        CHECK(ia.text_at_of(ia.keys[i]) == ib.text_at_of(ib.keys[i]));
        CHECK(ia.modifiers_of(ia.keys[i]).token_count == ib.modifiers_of(ib.keys[i]).token_count);
    }
}

// ---- parse_number, parse_integer, parse_number_list --------------------------------------

TEST_CASE("item_parser: parse_number") {
    using hsfanim::model::parse_number;
    CHECK(parse_number("0") == 0.0);
    CHECK(parse_number("+1.5") == 1.5);
    CHECK(parse_number("-.5") == -0.5);
    CHECK(parse_number("2.") == 2.0);
    CHECK(parse_number("1e-3") == 0.001);
    CHECK(parse_number("-2E+2") == -200.0);
    for (const char* bad : {"", " 1", "1 ", "+", "-", ".", "e5", "1e", "1e+", "1.2.3", "12abc",
                            "1,5", "0x10", "nan", "NAN", "inf", "-Infinity", "1e400", "3.5e38",
                            "++1", "+-1"}) {
        const std::string text = bad;
        CAPTURE(text);
        CHECK_FALSE(parse_number(bad).has_value());
    }
}

TEST_CASE("item_parser: parse_integer") {
    using hsfanim::model::parse_integer;
    CHECK(parse_integer("+7") == 7);
    CHECK(parse_integer("007") == 7);
    CHECK(parse_integer("-3") == -3);
    CHECK(parse_integer("9223372036854775807") == INT64_MAX);
    for (const char* bad :
         {"", "+", "-", "1.0", "1e2", " 1", "1 ", "9223372036854775808", "0x1", "+-1", "--1"}) {
        const std::string text = bad;
        CAPTURE(text);
        CHECK_FALSE(parse_integer(bad).has_value());
    }
}

TEST_CASE("item_parser: parse_number_list") {
    using hsfanim::model::parse_number_list;
    std::vector<double> v;
    CHECK(parse_number_list("1 2 3", v));
    CHECK(v == std::vector<double>{1, 2, 3});
    CHECK(parse_number_list("[0.000000 -1.000000 0.000000]", v));
    CHECK(v == std::vector<double>{0, -1, 0});
    CHECK(parse_number_list(" [ 1\t2\n3 ] ", v));
    CHECK(v == std::vector<double>{1, 2, 3});
    CHECK(parse_number_list("", v));
    CHECK(v.empty());
    CHECK(parse_number_list("[]", v));
    CHECK(v.empty());
    CHECK_FALSE(parse_number_list("[1 2 3", v));
    CHECK_FALSE(parse_number_list("1 2 3]", v));
    CHECK_FALSE(parse_number_list("[1 [2] 3]", v));
    CHECK_FALSE(parse_number_list("1 x 3", v));
    CHECK_FALSE(parse_number_list("1 nan", v));
}

// ---- robustness ---------------------------------------------------------------------------

TEST_CASE("item_parser: random input: no crash, and every offset stays inside the range") {
    // A fixed seed and raw engine output keep the inputs the same on every platform.
    std::mt19937 rng(20240611);
    static constexpr std::string_view pieces[] = {
        "[", "]", "\"", " ", "\t", "\n", "1", "-2.5", "1e3", ".", "e", "b", "l", "ea", "es",
        "t", "v", "*", "x", "nan", "&amp;", "&#x5D;", "&#91;", "&quot;", "&", ";", "<!--",
        "-->", "<![CDATA[", "]]>", "<?", "?>", "<a b='>'>", "</a>", "1.2.3", "SPATH:a"};
    for (int round = 0; round < 3000; ++round) {
        std::string body;
        const auto n = rng() % 24;
        for (std::size_t i = 0; i < n; ++i) body += pieces[rng() % std::size(pieces)];
        Parse p("<X>" + body + "</X>");
        const Offset begin = 3;
        const Offset end = begin + static_cast<Offset>(body.size());
        CAPTURE(body);
        const Interpolator ip = p.keys(begin, end);
        for (const Key& k : ip.keys) {
            CHECK(k.at >= begin);
            CHECK(k.at < k.end);
            CHECK(k.end <= end);
            CHECK(std::size_t{k.first} + k.count <= ip.numbers.size());
            if (k.has_text) {
                CHECK(ip.text_at_of(k) >= k.at);
                CHECK(ip.text_at_of(k) < k.end);
            }
            for (std::uint8_t i = 0; i < ip.modifiers_of(k).token_count; ++i) {
                CHECK(ip.modifiers_of(k).tokens[i].at >= k.at);
                CHECK(ip.modifiers_of(k).tokens[i].at < k.end);
            }
        }
        Timeline t;
        p.parser.timeline(begin, end, "/t", t);
        for (const auto& e : t.entries) {
            CHECK(e.at >= begin);
            CHECK(e.at < end);
        }
        (void)p.modifiers(begin, end);
        for (const auto& d : p.sink.diagnostics()) {
            CHECK(d.location.offset >= begin);
            CHECK(d.location.offset < end);
        }
    }
}
