#include "hsfanim/diag/source.h"

#include <doctest/doctest.h>

#include <string>

using hsfanim::diag::LineCol;
using hsfanim::diag::Offset;
using hsfanim::diag::SourceFile;

namespace {

// doctest prints both sides of a failed CHECK only for types it can show.
std::string show(LineCol lc) { return std::to_string(lc.line) + ":" + std::to_string(lc.col); }

}  // namespace

TEST_CASE("SourceFile keeps its name and text") {
    const SourceFile src("door.xml", "<Animdef/>\n");
    CHECK(src.name() == "door.xml");
    CHECK(src.text() == "<Animdef/>\n");
}

TEST_CASE("line_col at the start, middle and end of lines") {
    // Bytes: "abc\n" 0..3, "def\n" 4..7, "ghi" 8..10.
    const SourceFile src("t.xml", "abc\ndef\nghi");
    CHECK(show(src.line_col(0)) == "1:1");
    CHECK(show(src.line_col(2)) == "1:3");
    CHECK(show(src.line_col(3)) == "1:4");  // the newline itself
    CHECK(show(src.line_col(4)) == "2:1");
    CHECK(show(src.line_col(6)) == "2:3");
    CHECK(show(src.line_col(8)) == "3:1");
    CHECK(show(src.line_col(10)) == "3:3");
}

TEST_CASE("line_col past the end maps to the end") {
    SUBCASE("without a final newline the end is after the last character") {
        const SourceFile src("t.xml", "abc\nghi");
        CHECK(show(src.line_col(7)) == "2:4");
        CHECK(show(src.line_col(8)) == "2:4");
        CHECK(show(src.line_col(0xFFFFFFFFU)) == "2:4");
    }
    SUBCASE("after a final newline the end is the start of the next line") {
        const SourceFile src("t.xml", "abc\nghi\n");
        CHECK(show(src.line_col(8)) == "3:1");
        CHECK(show(src.line_col(1000)) == "3:1");
        CHECK(src.line_count() == 2);
        CHECK(src.line_text(3).empty());
    }
}

TEST_CASE("line_col counts columns in code points") {
    // "Tür" is T, C3 BC, r; "→" is E2 86 92; "😀" is F0 9F 98 80.
    const SourceFile src("t.xml", "T\xC3\xBCr\xE2\x86\x92x\xF0\x9F\x98\x80y");
    CHECK(show(src.line_col(0)) == "1:1");
    CHECK(show(src.line_col(1)) == "1:2");   // ü
    CHECK(show(src.line_col(3)) == "1:3");   // r
    CHECK(show(src.line_col(4)) == "1:4");   // →
    CHECK(show(src.line_col(7)) == "1:5");   // x
    CHECK(show(src.line_col(8)) == "1:6");   // 😀
    CHECK(show(src.line_col(12)) == "1:7");  // y
}

TEST_CASE("an offset inside a multi-byte character is that character's column") {
    const SourceFile src("t.xml", "T\xC3\xBCr\xF0\x9F\x98\x80y");
    CHECK(show(src.line_col(2)) == "1:2");  // second byte of ü
    CHECK(show(src.line_col(5)) == "1:4");  // second byte of 😀
    CHECK(show(src.line_col(7)) == "1:4");  // last byte of 😀
    CHECK(show(src.line_col(8)) == "1:5");  // y
}

TEST_CASE("CRLF files") {
    // Bytes: "<a>\r\n" 0..4, "<b x='1'/>\r\n" 5..16.
    const SourceFile src("crlf.xml", "<a>\r\n<b x='1'/>\r\n");
    CHECK(src.line_count() == 2);
    CHECK(src.line_text(1) == "<a>");
    CHECK(src.line_text(2) == "<b x='1'/>");
    CHECK(show(src.line_col(3)) == "1:4");  // the CR ends line 1
    CHECK(show(src.line_col(5)) == "2:1");
    CHECK(show(src.line_col(8)) == "2:4");
    CHECK(show(src.line_col(17)) == "3:1");
}

TEST_CASE("a file without a final newline") {
    const SourceFile src("t.xml", "<a>\n</a>");
    CHECK(src.line_count() == 2);
    CHECK(src.line_text(2) == "</a>");
    CHECK(show(src.line_col(8)) == "2:5");
}

TEST_CASE("line_text") {
    const SourceFile src("t.xml", "first\n\n  third\n");
    CHECK(src.line_count() == 3);
    CHECK(src.line_text(1) == "first");
    CHECK(src.line_text(2).empty());
    CHECK(src.line_text(3) == "  third");
    CHECK(src.line_text(0).empty());
    CHECK(src.line_text(4).empty());
}

TEST_CASE("an empty text has one empty line") {
    const SourceFile src("empty.xml", "");
    CHECK(src.line_count() == 1);
    CHECK(src.line_text(1).empty());
    CHECK(show(src.line_col(0)) == "1:1");
    CHECK(show(src.line_col(5)) == "1:1");
}

TEST_CASE("offset_of and line_col agree") {
    const SourceFile src("t.xml", "a\xC3\xA9z\n\tb\r\nlast\n");
    for (Offset at : {Offset{0}, Offset{1}, Offset{3}, Offset{4}, Offset{5}, Offset{6}, Offset{9},
                      Offset{12}, Offset{14}}) {
        CAPTURE(at);
        CHECK(src.offset_of(src.line_col(at)) == at);
    }
    CHECK(src.offset_of({1, 3}) == 3);   // after é
    CHECK(src.offset_of({1, 99}) == 4);  // clamped to the end of line 1
    CHECK(src.offset_of({9, 1}) == 14);  // clamped to the end of the text
}
