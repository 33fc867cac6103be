#include "writer.h"

namespace hsfanim::hoops {
namespace {

void escape_value(std::string& out, std::string_view v) {
    for (const char c : v) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '"': out += "&quot;"; break;
            // Attribute-value normalisation would turn these into spaces.
            case '\t': out += "&#9;"; break;
            case '\n': out += "&#10;"; break;
            case '\r': out += "&#13;"; break;
            default: out += c;
        }
    }
}

void escape_text(std::string& out, std::string_view v) {
    for (const char c : v) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;  // so that "]]>" never appears
            case '\r': out += "&#13;"; break;
            default: out += c;
        }
    }
}

void write(std::string& out, const Element& e, std::size_t depth) {
    out.append(2 * depth, ' ');
    out += '<';
    out += e.name;
    for (const Attribute& a : e.attributes) {
        out += ' ';
        out += a.name;
        out += "=\"";
        escape_value(out, a.value);
        out += '"';
    }
    if (e.items.empty() && e.children.empty()) {
        out += "/>\n";
        return;
    }
    out += '>';
    if (!e.items.empty()) {
        for (std::size_t i = 0; i < e.items.size(); ++i) {
            if (i > 0) out += ' ';
            escape_text(out, e.items[i].text);
        }
    } else {
        out += '\n';
        for (const Element& c : e.children) write(out, c, depth + 1);
        out.append(2 * depth, ' ');
    }
    out += "</";
    out += e.name;
    out += ">\n";
}

}  // namespace

std::string write_xml(const DialectDocument& doc) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    for (const Element& e : doc.roots) write(out, e, 0);
    return out;
}

}  // namespace hsfanim::hoops
