// Writing an SVG document as text: nested elements, attributes, escaped
// text, and numbers at a fixed precision.
//
// Contract:
//   - Output depends only on the calls made: no locale, no pointers, no
//     time. Numbers go through svg_number (std::to_chars), so 0.5 is "0.5"
//     whatever LC_NUMERIC says.
//   - Elements nest as opened; finish() closes what is still open and
//     returns the document. Attribute values and text are escaped here;
//     names are the caller's literals and are written as given.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::tool::plot {

/// `v` with at most `decimals` (0..6) digits after the point, trailing zeros
/// and a trailing point dropped, "-0" written as "0"; non-finite values as "0".
[[nodiscard]] std::string svg_number(double v, int decimals = 2);

/// `text` with & < > " ' replaced by entities, and bytes that XML 1.0 cannot
/// hold (C0 controls other than tab, newline, carriage return) by '?'.
[[nodiscard]] std::string xml_escape(std::string_view text);

/// One attribute: a number (svg_number, 2 decimals) or text.
struct Attr {
    Attr(std::string_view n, double v) : name(n), value(svg_number(v)) {}
    Attr(std::string_view n, std::string_view v) : name(n), value(v) {}
    Attr(std::string_view n, const char* v) : name(n), value(v) {}
    Attr(std::string_view n, const std::string& v) : name(n), value(v) {}
    std::string_view name;
    std::string value;
};
using Attrs = std::vector<Attr>;

class SvgWriter {
public:
    /// Starts a document of `width` x `height` pixels (the viewBox too).
    SvgWriter(double width, double height);

    /// <name attrs>, to be closed by close().
    void open(std::string_view name, const Attrs& attrs = {});
    /// Closes the innermost open element (not the <svg> root).
    void close();
    /// <name attrs/>, or <name attrs>text</name> when text is not empty.
    void element(std::string_view name, const Attrs& attrs, std::string_view text = {});
    /// Closes every element still open and the root; returns the document.
    /// The writer is spent afterwards.
    [[nodiscard]] std::string finish();

private:
    void start_tag(std::string_view name, const Attrs& attrs);
    void indent();
    std::string out_;
    std::vector<std::string> open_;
};

}  // namespace hsfanim::tool::plot
