#include "plot/svg_writer.h"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace hsfanim::tool::plot {

std::string svg_number(double v, int decimals) {
    if (!std::isfinite(v)) return "0";
    decimals = decimals < 0 ? 0 : decimals > 6 ? 6 : decimals;
    std::array<char, 64> buf{};
    // Values beyond 1e15 never reach a picture; clamping keeps the buffer bounded.
    v = std::fmax(-1e15, std::fmin(1e15, v));
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals);
    std::string s(buf.data(), r.ptr);
    if (s.find('.') != std::string::npos) {
        while (s.back() == '0') s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    if (s == "-0") s = "0";
    return s;
}

std::string xml_escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                if (static_cast<unsigned char>(c) < 0x20 && c != '\t' && c != '\n' && c != '\r') {
                    out += '?';
                } else {
                    out += c;
                }
        }
    }
    return out;
}

SvgWriter::SvgWriter(double width, double height) {
    const std::string w = svg_number(width), h = svg_number(height);
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
           "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w + "\" height=\"" + h + "\" viewBox=\"0 0 " + w +
           " " + h + "\" font-family=\"DejaVu Sans, Verdana, sans-serif\">\n";
}

void SvgWriter::indent() { out_.append(2 * (open_.size() + 1), ' '); }

void SvgWriter::start_tag(std::string_view name, const Attrs& attrs) {
    indent();
    out_ += '<';
    out_ += name;
    for (const Attr& a : attrs) {
        out_ += ' ';
        out_ += a.name;
        out_ += "=\"";
        out_ += xml_escape(a.value);
        out_ += '"';
    }
}

void SvgWriter::open(std::string_view name, const Attrs& attrs) {
    start_tag(name, attrs);
    out_ += ">\n";
    open_.emplace_back(name);
}

void SvgWriter::close() {
    if (open_.empty()) return;
    const std::string name = std::move(open_.back());
    open_.pop_back();
    indent();
    out_ += "</" + name + ">\n";
}

void SvgWriter::element(std::string_view name, const Attrs& attrs, std::string_view text) {
    start_tag(name, attrs);
    if (text.empty()) {
        out_ += "/>\n";
        return;
    }
    out_ += '>';
    out_ += xml_escape(text);
    out_ += "</";
    out_ += name;
    out_ += ">\n";
}

std::string SvgWriter::finish() {
    while (!open_.empty()) close();
    out_ += "</svg>\n";
    return std::move(out_);
}

}  // namespace hsfanim::tool::plot
