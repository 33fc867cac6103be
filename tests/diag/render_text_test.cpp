#include <doctest/doctest.h>

#include <initializer_list>
#include <memory>
#include <sstream>
#include <string>
#include <string_view>

#include "hsfanim/diag/render.h"
#include "hsfanim/diag/sink.h"

using hsfanim::diag::Code;
using hsfanim::diag::Diagnostic;
using hsfanim::diag::DiagnosticSink;
using hsfanim::diag::Location;
using hsfanim::diag::Offset;
using hsfanim::diag::printable;
using hsfanim::diag::Severity;
using hsfanim::diag::SinkOptions;
using hsfanim::diag::SourceFile;
using hsfanim::diag::SourcePtr;
using hsfanim::diag::TextStyle;

namespace {

constexpr std::string_view kDoor =
    "<Animdef>\n"
    "  <Animation Name=\"door\">\n"
    "    <Timeline>0 10 5 20</Timeline>\n"
    "    <QuatRotInterpolator>[0 0 0 2]</QuatRotInterpolator>\n"
    "  </Animation>\n"
    "</Animdef>\n";

SourcePtr make_source(std::string name, std::string_view text) {
    return std::make_shared<const SourceFile>(std::move(name), std::string(text));
}

// Offset of the first `needle` in the source.
Offset position_of(const SourcePtr& src, std::string_view needle) {
    const std::size_t at = src->text().find(needle);
    REQUIRE(at != std::string_view::npos);
    return static_cast<Offset>(at);
}

std::string render(const Diagnostic& d, TextStyle style = {}) {
    std::ostringstream out;
    render_text(out, d, style);
    return out.str();
}

// The single diagnostic a sink kept.
const Diagnostic& only(const DiagnosticSink& sink) {
    REQUIRE(sink.diagnostics().size() == 1);
    return sink.diagnostics()[0];
}

std::string spaces(std::size_t n) { return std::string(n, ' '); }

// The caret line of a snippet in the narrowest gutter: `padding`, then `caret`.
std::string caret_line(const std::string& padding, std::string_view caret = "^") {
    return "      | " + padding + std::string(caret);
}

// The expected output: every line ends with a newline.
std::string lines(std::initializer_list<std::string> all) {
    std::string out;
    for (const std::string& line : all) out += line + "\n";
    return out;
}

}  // namespace

TEST_CASE("an error with a caret under its column") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")),
                {"5", "10"});
    // "    <Timeline>0 10 " is 19 characters, so the 5 is column 20.
    CHECK(render(only(sink)) ==
          lines({
              "door.xml:3:20: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING]",
              "    3 |     <Timeline>0 10 5 20</Timeline>",
              caret_line(spaces(19)),
          }));
}

TEST_CASE("show_source = false prints the location line only") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")),
                {"5", "10"});
    CHECK(render(only(sink), {.color = false, .show_source = false}) ==
          "door.xml:3:20: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING]\n");
}

TEST_CASE("TABs before the column are repeated in the caret line") {
    const SourcePtr src = make_source("tabs.xml", "<Animation>\n\t\t<Timeline>0 10 5</Timeline>\n");
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5<")), {"5", "10"});
    CHECK(render(only(sink)) ==
          lines({
              "tabs.xml:2:18: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING]",
              "    2 | \t\t<Timeline>0 10 5</Timeline>",
              caret_line("\t\t" + spaces(15)),
          }));
}

TEST_CASE("columns and caret count code points after multi-byte characters") {
    // ü and Ö are two bytes each, → three: 4 bytes more than characters.
    const std::string line =
        "<Animation Name=\"T\xC3\xBCr\xE2\x86\x92\xC3\x96"
        "ffner\" Loop=\"x\"/>";
    const SourcePtr src = make_source("utf8.xml", line + "\n");
    DiagnosticSink sink;
    sink.report(Code::TIME_NEGATIVE, Location::at(src, position_of(src, "Loop")), {"Loop", "x"});
    // <Animation Name=" (17) + Tür→Öffner (10) + "space (2) = 29 characters before Loop.
    CHECK(render(only(sink)) ==
          lines({
              "utf8.xml:1:30: error: Loop is x; it cannot be negative [TIME_NEGATIVE]",
              "    1 | " + line,
              caret_line(spaces(29)),
          }));
}

TEST_CASE("without a column: file:line: and no caret") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    Location where = Location::at(src, position_of(src, "<QuatRot"));
    where.has_column = false;
    sink.report(Code::SCHEMA_INVALID, where,
                {"Element 'QuatRotInterpolator': This element is not expected."});
    CHECK(render(only(sink)) ==
          "door.xml:4: error: Element 'QuatRotInterpolator': This element is not expected. "
          "[SCHEMA_INVALID]\n");
}

TEST_CASE("file-level: the name only") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::IO_NOT_TEXT, Location::file(src), {"gzip data"});
    CHECK(render(only(sink)) ==
          "door.xml: error: input is not XML text (gzip data) [IO_NOT_TEXT]\n");
}

TEST_CASE("no source at all: the tool's name") {
    DiagnosticSink sink;
    sink.report(Code::IO_CANNOT_READ, Location{}, {"missing.xml", "No such file or directory"});
    CHECK(
        render(only(sink)) ==
        "hsfanim: error: cannot read 'missing.xml': No such file or directory [IO_CANNOT_READ]\n");
}

TEST_CASE("notes follow with their own source line and caret, without a code") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")), {"5", "10"})
        .note(Location::at(src, position_of(src, "10 5")), "previous tick here")
        .note(Location::file(src), "the Timeline is checked as a whole")
        .note(Location{}, "see 'hsfanim explain TICK_NOT_INCREASING'");
    CHECK(render(only(sink)) ==
          lines({
              "door.xml:3:20: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING]",
              "    3 |     <Timeline>0 10 5 20</Timeline>",
              caret_line(spaces(19)),
              "door.xml:3:17: note: previous tick here",
              "    3 |     <Timeline>0 10 5 20</Timeline>",
              caret_line(spaces(16)),
              "door.xml: note: the Timeline is checked as a whole",
              "hsfanim: note: see 'hsfanim explain TICK_NOT_INCREASING'",
          }));
}

TEST_CASE("colour: bold location, coloured severity, green caret") {
    const SourcePtr src = make_source("door.xml", kDoor);
    DiagnosticSink sink;
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, position_of(src, "[0 0 0 2]")), {"2"})
        .note(Location::at(src, position_of(src, "<Timeline")), "the animation's Timeline");
    CHECK(render(only(sink), {.color = true, .show_source = true}) ==
          lines({
              "\x1b[1mdoor.xml:4:26:\x1b[0m \x1b[1;35mwarning:\x1b[0m \x1b[1mquaternion has length "
              "2; "
              "it is normalised when compiled [KEY_QUAT_NOT_UNIT]\x1b[0m",
              "    4 |     <QuatRotInterpolator>[0 0 0 2]</QuatRotInterpolator>",
              caret_line(spaces(25), "\x1b[1;32m^\x1b[0m"),
              "\x1b[1mdoor.xml:3:5:\x1b[0m \x1b[1;36mnote:\x1b[0m the animation's Timeline",
              "    3 |     <Timeline>0 10 5 20</Timeline>",
              caret_line(spaces(4), "\x1b[1;32m^\x1b[0m"),
          }));
}

TEST_CASE("colour: errors are red") {
    DiagnosticSink sink;
    sink.report(Code::INTERNAL_ERROR, Location{}, {"out of memory"});
    CHECK(render(only(sink), {.color = true, .show_source = true}) ==
          "\x1b[1mhsfanim:\x1b[0m \x1b[1;31merror:\x1b[0m "
          "\x1b[1minternal error: out of memory [INTERNAL_ERROR]\x1b[0m\n");
}

TEST_CASE("folding through the sink: the last kept one says how many more") {
    const SourcePtr src = make_source("door.xml", kDoor);
    SinkOptions options;
    options.fold_after = 1;
    DiagnosticSink sink(options);
    for (const char* needle : {"10 5", "5 20", "20<"}) {
        sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, needle)),
                    {"5", "10"});
    }
    CHECK(render(only(sink), {.color = false, .show_source = false}) ==
          "door.xml:3:17: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING] "
          "(and 2 more like this)\n");
}

TEST_CASE("max_issues: only the kept ones render, the counts include the dropped") {
    const SourcePtr src = make_source("door.xml", kDoor);
    SinkOptions options;
    options.max_issues = 1;
    DiagnosticSink sink(options);
    sink.report(Code::TICK_NOT_INCREASING, Location::at(src, position_of(src, "5 20")),
                {"5", "10"});
    sink.report(Code::KEY_QUAT_NOT_UNIT, Location::at(src, position_of(src, "[0 0 0 2]")), {"2"});
    CHECK(sink.dropped() == 1);
    CHECK(sink.errors() == 1);
    CHECK(sink.warnings() == 1);
    CHECK(render(only(sink), {.color = false, .show_source = false}) ==
          "door.xml:3:20: error: tick 5 does not come after tick 10 [TICK_NOT_INCREASING]\n");
}

TEST_CASE("ignore, severity overrides and -Werror change what is printed") {
    const SourcePtr src = make_source("door.xml", kDoor);
    const Location quat = Location::at(src, position_of(src, "[0 0 0 2]"));
    const TextStyle plain{.color = false, .show_source = false};

    SUBCASE("ignored: nothing") {
        SinkOptions options;
        options.ignore = {Code::KEY_QUAT_NOT_UNIT};
        DiagnosticSink sink(options);
        sink.report(Code::KEY_QUAT_NOT_UNIT, quat, {"2"});
        CHECK(sink.diagnostics().empty());
    }
    SUBCASE("--severity KEY_QUAT_NOT_UNIT=note") {
        SinkOptions options;
        options.overrides = {{Code::KEY_QUAT_NOT_UNIT, Severity::note}};
        DiagnosticSink sink(options);
        sink.report(Code::KEY_QUAT_NOT_UNIT, quat, {"2"});
        CHECK(render(only(sink), plain) ==
              "door.xml:4:26: note: quaternion has length 2; it is normalised when compiled "
              "[KEY_QUAT_NOT_UNIT]\n");
    }
    SUBCASE("-Werror") {
        SinkOptions options;
        options.werror = true;
        DiagnosticSink sink(options);
        sink.report(Code::KEY_QUAT_NOT_UNIT, quat, {"2"});
        CHECK(render(only(sink), plain) ==
              "door.xml:4:26: error: quaternion has length 2; it is normalised when compiled "
              "[KEY_QUAT_NOT_UNIT]\n");
    }
}

TEST_CASE("printable escapes control characters and invalid UTF-8") {
    CHECK(printable("plain text") == "plain text");
    CHECK(printable("tab\tand\nnewline") == "tab\tand\nnewline");
    CHECK(printable("\x1b[31mred") == "\\x1b[31mred");  // ESC
    CHECK(printable("a\xC2\x9B"
                    "31mb") == "a\\u009b31mb");                    // U+009B CSI
    CHECK(printable("a\xC2\x80z\xC2\x9F") == "a\\u0080z\\u009f");  // C1 bounds
    CHECK(printable("del\x7f") == "del\\x7f");                     // DEL
    CHECK(printable(std::string_view("nul\0cr\r", 7)) == "nul\\x00cr\\x0d");
    CHECK(printable("bad\xFF"
                    "byte") == "bad\\xffbyte");
    CHECK(printable("cut\xE2\x86") == "cut\\xe2\\x86");                    // truncated sequence
    CHECK(printable("stray\x80") == "stray\\x80");                         // lone continuation
    CHECK(printable("over\xC0\xAF") == "over\\xc0\\xaf");                  // overlong '/'
    CHECK(printable("surr\xED\xA0\x80") == "surr\\xed\\xa0\\x80");         // U+D800
    CHECK(printable("big\xF4\x90\x80\x80") == "big\\xf4\\x90\\x80\\x80");  // past U+10FFFF
    // Valid characters at the edges of each length stay as they are.
    CHECK(printable("\xC2\xA0\xDF\xBF\xE0\xA0\x80\xED\x9F\xBF\xEF\xBF\xBD\xF0\x90\x80\x80\xF4\x8F"
                    "\xBF\xBF") ==
          "\xC2\xA0\xDF\xBF\xE0\xA0\x80\xED\x9F\xBF\xEF\xBF\xBD\xF0\x90\x80\x80\xF4\x8F\xBF\xBF");
}

TEST_CASE("messages, names and source lines are printed escaped, and the caret still lines up") {
    const SourcePtr src = make_source(
        "ev\x1b"
        "il.xml",
        "<a>\x1b[2J</a>\n");
    DiagnosticSink sink;
    sink.report(Code::UNKNOWN_ELEMENT, Location::at(src, position_of(src, "</a>")),
                {"\xC2\x9B"
                 "x",
                 ""});
    // ESC is one code point, so </a> is column 8, but ESC prints as four characters.
    CHECK(render(only(sink)) ==
          lines({
              "ev\\x1bil.xml:1:8: warning: unknown element '\\u009bx' [UNKNOWN_ELEMENT]",
              "    1 | <a>\\x1b[2J</a>",
              caret_line(spaces(10)),
          }));
}

TEST_CASE("CRLF: the CR is not part of the printed line") {
    const SourcePtr src = make_source("crlf.xml", "<a>\r\n<b x='1'/>\r\n");
    DiagnosticSink sink;
    sink.report(Code::UNKNOWN_ATTRIBUTE, Location::at(src, position_of(src, "x=")), {"x", "b", ""});
    CHECK(render(only(sink)) ==
          lines({
              "crlf.xml:2:4: warning: unknown attribute 'x' on 'b' [UNKNOWN_ATTRIBUTE]",
              "    2 | <b x='1'/>",
              caret_line(spaces(3)),
          }));
}

TEST_CASE("a caret at the end of a line, and at the end of the file") {
    const SourcePtr src = make_source("cut.xml", "<a>\n\n<b>\n");
    SUBCASE("the end of a line") {
        DiagnosticSink sink;
        sink.report(Code::XML_MALFORMED, Location::at(src, 3), {"expected '<'"});
        CHECK(render(only(sink)) == lines({
                                        "cut.xml:1:4: error: expected '<' [XML_MALFORMED]",
                                        "    1 | <a>",
                                        caret_line(spaces(3)),
                                    }));
    }
    SUBCASE("an empty line has no trailing space") {
        DiagnosticSink sink;
        sink.report(Code::XML_MALFORMED, Location::at(src, 4), {"blank"});
        CHECK(render(only(sink)) == lines({
                                        "cut.xml:2:1: error: blank [XML_MALFORMED]",
                                        "    2 |",
                                        caret_line(""),
                                    }));
    }
    SUBCASE("the end of the file is the line after the last newline") {
        DiagnosticSink sink;
        sink.report(Code::XML_MALFORMED, Location::at(src, 9),
                    {"Premature end of data in tag b line 3"});
        CHECK(render(only(sink)) ==
              lines({
                  "cut.xml:4:1: error: Premature end of data in tag b line 3 [XML_MALFORMED]",
                  "    4 |",
                  caret_line(""),
              }));
    }
}

TEST_CASE("a window keeps TABs in the caret line") {
    const std::string line =
        std::string(250, 'a') + "\t" + std::string(49, 'a') + "X" + std::string(299, 'b');
    const SourcePtr src = make_source("min.xml", line + "\n");
    DiagnosticSink sink;
    sink.report(Code::XML_MALFORMED, Location::at(src, 300), {"here"});
    CHECK(render(only(sink)) == lines({
                                    "min.xml:1:301: error: here [XML_MALFORMED]",
                                    "    1 | ..." + std::string(50, 'a') + "\t" +
                                        std::string(49, 'a') + "X" + std::string(99, 'b') + "...",
                                    caret_line(spaces(3 + 50) + "\t" + spaces(49)),
                                }));
}

TEST_CASE("the gutter widens for line numbers of five digits and more") {
    std::string text;
    for (int i = 0; i < 12345; ++i) text += "x\n";
    const SourcePtr src = make_source("long.xml", text);
    DiagnosticSink sink;
    sink.report(Code::XML_MALFORMED, Location::at(src, (12345 - 1) * 2), {"here"});
    CHECK(render(only(sink)) == lines({
                                    "long.xml:12345:1: error: here [XML_MALFORMED]",
                                    " 12345 | x",
                                    "       | ^",
                                }));
}

TEST_CASE("very long lines are cut to a window around the caret") {
    // 600 characters: 300 'a', then X, then 299 'b'; the window holds 200.
    const std::string line = std::string(300, 'a') + "X" + std::string(299, 'b');
    const SourcePtr src = make_source("min.xml", line + "\n");
    const auto render_at = [&](Offset at) {
        DiagnosticSink sink;
        sink.report(Code::XML_MALFORMED, Location::at(src, at), {"here"});
        return render(only(sink));
    };
    SUBCASE("in the middle: cut on both sides") {
        CHECK(render_at(300) ==
              lines({
                  "min.xml:1:301: error: here [XML_MALFORMED]",
                  "    1 | ..." + std::string(100, 'a') + "X" + std::string(99, 'b') + "...",
                  caret_line(spaces(3 + 100)),
              }));
    }
    SUBCASE("near the start: cut at the end only") {
        CHECK(render_at(10) == lines({
                                   "min.xml:1:11: error: here [XML_MALFORMED]",
                                   "    1 | " + std::string(200, 'a') + "...",
                                   caret_line(spaces(10)),
                               }));
    }
    SUBCASE("near the end: cut at the start only") {
        CHECK(render_at(590) == lines({
                                    "min.xml:1:591: error: here [XML_MALFORMED]",
                                    "    1 | ..." + std::string(200, 'b'),
                                    caret_line(spaces(3 + 190)),
                                }));
    }
}
