// The SVG writer (compiler/tool/plot/svg_writer.h): numbers, escaping, nesting.
#include "plot/svg_writer.h"

#include <doctest/doctest.h>

#include <clocale>
#include <cmath>
#include <limits>

using namespace hsfanim::tool::plot;

TEST_CASE("svg_number: fixed precision, no trailing zeros, no negative zero") {
    CHECK(svg_number(0) == "0");
    CHECK(svg_number(1.5) == "1.5");
    CHECK(svg_number(2.0) == "2");
    CHECK(svg_number(191.25) == "191.25");
    CHECK(svg_number(1.0 / 3) == "0.33");
    CHECK(svg_number(1.0 / 3, 3) == "0.333");
    CHECK(svg_number(0.999) == "1");
    CHECK(svg_number(0.125) == "0.12");  // the binary tie rounds to even, as std::to_chars does
    CHECK(svg_number(-0.001) == "0");
    CHECK(svg_number(-12.5) == "-12.5");
    CHECK(svg_number(1e6) == "1000000");
    CHECK(svg_number(std::numeric_limits<double>::quiet_NaN()) == "0");
    CHECK(svg_number(std::numeric_limits<double>::infinity()) == "0");
}

TEST_CASE("svg_number does not follow the locale") {
    // de_DE writes 0,5; the writer must not. Where the locale is missing the
    // check still holds for "C".
    const char* old = std::setlocale(LC_NUMERIC, nullptr);
    const std::string saved = old != nullptr ? old : "C";
    std::setlocale(LC_NUMERIC, "de_DE.UTF-8");
    CHECK(svg_number(0.5) == "0.5");
    std::setlocale(LC_NUMERIC, saved.c_str());
}

TEST_CASE("xml_escape: markup characters and control bytes") {
    CHECK(xml_escape("a<b>&\"c'") == "a&lt;b&gt;&amp;&quot;c&apos;");
    CHECK(xml_escape(std::string("x\x01y\tz", 5)) == "x?y\tz");
    CHECK(xml_escape("\xc2\xb7") == "\xc2\xb7");  // UTF-8 passes through
}

TEST_CASE("SvgWriter: a document with nested elements, escaped attributes and text") {
    SvgWriter w(100, 50.5);
    w.open("g", {{"class", "panel"}, {"data-target", "SPATH:A&B"}});
    w.element("rect", {{"x", 1.0}, {"width", 2.25}});
    w.element("text", {{"x", 3.0}}, "a < b");
    w.close();
    w.element("line", {{"x1", 0.126}});
    CHECK(w.finish() ==
          "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
          "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"50.5\" viewBox=\"0 0 100 50.5\" "
          "font-family=\"DejaVu Sans, Verdana, sans-serif\">\n"
          "  <g class=\"panel\" data-target=\"SPATH:A&amp;B\">\n"
          "    <rect x=\"1\" width=\"2.25\"/>\n"
          "    <text x=\"3\">a &lt; b</text>\n"
          "  </g>\n"
          "  <line x1=\"0.13\"/>\n"
          "</svg>\n");
}

TEST_CASE("SvgWriter::finish closes what is still open") {
    SvgWriter w(1, 1);
    w.open("g");
    w.open("g", {{"id", "inner"}});
    const std::string svg = w.finish();
    CHECK(svg.ends_with("    </g>\n  </g>\n</svg>\n"));
}
