#include "writer.h"

#include <string_view>
#include <utility>
#include <vector>

namespace hsfanim::hoops {
namespace {

using diag::Code;
using diag::Location;
using diag::Offset;

// ---- what a namespace-aware reader takes (check_writable) ------------------------------------

constexpr std::string_view kXmlNamespace = "http://www.w3.org/XML/1998/namespace";
constexpr std::string_view kXmlnsNamespace = "http://www.w3.org/2000/xmlns/";
// libxml2 refuses a start tag it cannot see the end of within 10,000,000
// bytes ("Huge input lookup"), and an attribute value longer than that: the
// loader feeds it 256 KiB at a time, so 9,000,000 leaves room for a chunk.
constexpr std::size_t kMaxStartTag = 9000000;

bool alpha(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z'); }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool hex(char c) { return digit(c) || (c >= 'A' && c <= 'F') || (c >= 'a' && c <= 'f'); }
bool unreserved(char c) { return alpha(c) || digit(c) || c == '-' || c == '.' || c == '_' || c == '~'; }
bool sub_delim(char c) { return std::string_view("!$&'()*+,;=").find(c) != std::string_view::npos; }

// Whether all of `s` is unreserved characters, sub-delims, percent-encodings
// and the characters of `also` (RFC 3986's character classes).
bool uri_chars(std::string_view s, std::string_view also) {
    for (std::size_t i = 0; i < s.size(); ++i) {
        const char c = s[i];
        if (unreserved(c) || sub_delim(c) || also.find(c) != std::string_view::npos) continue;
        if (c == '%' && i + 2 < s.size() && hex(s[i + 1]) && hex(s[i + 2])) {
            i += 2;
            continue;
        }
        return false;
    }
    return true;
}

// authority = [ userinfo "@" ] host [ ":" port ], with a port of at least one
// digit (libxml2 refuses an empty one).
bool authority(std::string_view a) {
    if (const std::size_t at = a.find('@'); at != std::string_view::npos) {
        if (!uri_chars(a.substr(0, at), ":")) return false;
        a.remove_prefix(at + 1);
    }
    std::string_view port;
    if (a.starts_with('[')) {  // IP-literal
        const std::size_t close = a.find(']');
        if (close == std::string_view::npos || !uri_chars(a.substr(1, close - 1), ":")) return false;
        port = a.substr(close + 1);
    } else {
        const std::size_t colon = a.find(':');
        if (!uri_chars(a.substr(0, colon), "")) return false;
        port = colon == std::string_view::npos ? std::string_view() : a.substr(colon);
    }
    if (port.empty()) return true;
    if (port[0] != ':' || port.size() == 1) return false;
    for (const char c : port.substr(1)) {
        if (!digit(c)) return false;
    }
    return true;
}

// Whether `s` is a URI reference (RFC 3986 section 4.1, which libxml2's
// xmlParseURI reads; a namespace name must be one).
bool uri_reference(std::string_view s) {
    if (const std::size_t hash = s.find('#'); hash != std::string_view::npos) {
        if (!uri_chars(s.substr(hash + 1), ":@/?")) return false;
        s = s.substr(0, hash);
    }
    if (const std::size_t q = s.find('?'); q != std::string_view::npos) {
        if (!uri_chars(s.substr(q + 1), ":@/?")) return false;
        s = s.substr(0, q);
    }
    const std::size_t colon = s.find(':');
    if (colon != std::string_view::npos && colon < s.find('/')) {
        // A scheme, or a relative reference whose first segment holds a ':' (not allowed).
        const std::string_view scheme = s.substr(0, colon);
        if (scheme.empty() || !alpha(scheme[0])) return false;
        for (const char c : scheme) {
            if (!alpha(c) && !digit(c) && c != '+' && c != '-' && c != '.') return false;
        }
        s.remove_prefix(colon + 1);
    }
    if (s.starts_with("//")) {
        s.remove_prefix(2);
        const std::size_t slash = s.find('/');
        if (!authority(s.substr(0, slash))) return false;
        s = slash == std::string_view::npos ? std::string_view() : s.substr(slash);
    }
    return uri_chars(s, ":@/");
}

std::size_t escaped_value_size(std::string_view v);

class NamespaceCheck {
public:
    NamespaceCheck(const DialectDocument& doc, diag::DiagnosticSink& sink) : doc_(doc), sink_(sink) {}

    bool run() {
        scope_.emplace_back("xml", kXmlNamespace);
        for (const Element& root : doc_.roots) {
            if (!element(root)) return false;
        }
        return true;
    }

private:
    bool fail(Offset at, std::string message) {
        sink_.report(Code::HOOPS_SYNTAX, Location::at(doc_.source, at), {std::move(message)});
        return false;
    }

    // The namespace `prefix` is bound to, or nullptr.
    const std::string_view* bound(std::string_view prefix) const {
        for (auto it = scope_.rbegin(); it != scope_.rend(); ++it) {
            if (it->first == prefix) return &it->second;
        }
        return nullptr;
    }

    bool declaration(const Attribute& a, std::string_view prefix) {
        const std::string_view uri = a.value;
        const std::string what = prefix.empty() ? "the default namespace" : "namespace prefix '" + std::string(prefix) + "'";
        if (prefix == "xmlns") return fail(a.name_at, "'xmlns:xmlns' declares the reserved prefix xmlns, which XML forbids");
        if (prefix == "xml") {
            if (uri != kXmlNamespace) return fail(a.value_at, "the prefix xml can only be bound to " + std::string(kXmlNamespace));
            return true;
        }
        if (uri == kXmlNamespace || uri == kXmlnsNamespace) {
            return fail(a.value_at, "'" + std::string(uri) + "' is reserved: XML forbids binding " + what + " to it");
        }
        if (uri.empty()) {
            if (prefix.empty()) return true;  // xmlns="": no default namespace
            return fail(a.value_at, "'" + a.name + "' declares an empty namespace, which XML forbids for a prefix");
        }
        // libxml2 (without entity substitution, as the loader reads) passes a namespace
        // declaration's '&' on as "&#38;", and judges that text as a URI: "a&b#c" holds two '#'.
        std::string seen;
        for (const char c : uri) seen += c == '&' ? std::string_view("&#38;") : std::string_view(&c, 1);
        if (!uri_reference(seen)) {
            return fail(a.value_at, "the namespace name '" + std::string(uri).substr(0, 60) + "' of " + what +
                                        " is not a URI reference, which XML readers refuse");
        }
        scope_.emplace_back(prefix, uri);
        return true;
    }

    bool element(const Element& e) {
        const std::size_t scope_size = scope_.size();
        std::size_t tag = 1 + e.name.size() + 2;  // '<', the name, "/>" or ">"
        for (const Attribute& a : e.attributes) {
            tag += 1 + a.name.size() + 3 + escaped_value_size(a.value);
            if (a.name == "xmlns") {
                if (!declaration(a, "")) return false;
            } else if (a.name.starts_with("xmlns:")) {
                if (!declaration(a, std::string_view(a.name).substr(6))) return false;
            }
        }
        if (tag > kMaxStartTag) {
            return fail(e.at, "the start tag of '<" + e.name + ">' would be " + std::to_string(tag) +
                                  " bytes, longer than XML readers buffer (10 MB)");
        }
        if (const std::size_t colon = e.name.find(':'); colon != std::string::npos) {
            const std::string_view prefix = std::string_view(e.name).substr(0, colon);
            if (prefix == "xmlns") {
                return fail(e.at + 1, "'<" + e.name + ">' has the prefix xmlns, which XML keeps for namespace "
                                      "declarations");
            }
            if (bound(prefix) == nullptr) {
                return fail(e.at + 1, "the namespace prefix '" + std::string(prefix) + "' of '<" + e.name +
                                          ">' is not declared (by an xmlns:" + std::string(prefix) +
                                          " attribute here or on an enclosing element)");
            }
        }
        std::vector<std::pair<std::string_view, std::string_view>> expanded;  // prefixed attributes
        for (const Attribute& a : e.attributes) {
            const std::size_t colon = a.name.find(':');
            if (colon == std::string::npos || a.name.starts_with("xmlns:")) continue;
            const std::string_view prefix = std::string_view(a.name).substr(0, colon);
            const std::string_view local = std::string_view(a.name).substr(colon + 1);
            const std::string_view* uri = bound(prefix);
            if (uri == nullptr) {
                return fail(a.name_at, "the namespace prefix '" + std::string(prefix) + "' of attribute '" + a.name +
                                           "' is not declared (by an xmlns:" + std::string(prefix) +
                                           " attribute here or on an enclosing element)");
            }
            for (const auto& [u, l] : expanded) {
                if (u == *uri && l == local) {
                    return fail(a.name_at, "attribute '" + a.name + "' has the namespace and local name of another "
                                           "attribute of '<" + e.name + ">', which XML forbids");
                }
            }
            expanded.emplace_back(*uri, local);
        }
        for (const Element& c : e.children) {
            if (!element(c)) return false;
        }
        scope_.resize(scope_size);
        return true;
    }

    const DialectDocument& doc_;
    diag::DiagnosticSink& sink_;
    std::vector<std::pair<std::string_view, std::string_view>> scope_;  // prefix -> namespace, innermost last
};

// ---- writing ------------------------------------------------------------------------------------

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

// The length of what escape_value writes for `v`.
std::size_t escaped_value_size(std::string_view v) {
    std::size_t n = 0;
    for (const char c : v) {
        switch (c) {
            case '&': n += 5; break;
            case '<': n += 4; break;
            case '"': n += 6; break;
            case '\t': n += 4; break;
            case '\n': case '\r': n += 5; break;
            default: n += 1;
        }
    }
    return n;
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

void write_comment(std::string& out, const Comment& c, std::size_t depth) {
    out.append(2 * depth, ' ');
    out += "<!--";
    out += xml_comment_text(c.text);
    out += "-->\n";
}

// Children (or roots) with their comments in between.
void write_all(std::string& out, const std::vector<Element>& elements, const std::vector<Comment>& comments,
               std::size_t depth);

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
    if (e.items.empty() && e.children.empty() && e.comments.empty()) {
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
        write_all(out, e.children, e.comments, depth + 1);
        out.append(2 * depth, ' ');
    }
    out += "</";
    out += e.name;
    out += ">\n";
}

void write_all(std::string& out, const std::vector<Element>& elements, const std::vector<Comment>& comments,
               std::size_t depth) {
    std::size_t c = 0;
    for (std::size_t i = 0; i <= elements.size(); ++i) {
        for (; c < comments.size() && comments[c].before <= i; ++c) write_comment(out, comments[c], depth);
        if (i < elements.size()) write(out, elements[i], depth);
    }
}

}  // namespace

bool check_writable(const DialectDocument& doc, diag::DiagnosticSink& sink) {
    return NamespaceCheck(doc, sink).run();
}

std::string xml_comment_text(std::string_view text) {
    std::string out;
    for (const char c : text) {
        if (c == '-' && !out.empty() && out.back() == '-') out += ' ';
        out += c;
    }
    if (!out.empty() && out.back() == '-') out += ' ';
    return out;
}

std::string write_xml(const DialectDocument& doc) {
    std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    write_all(out, doc.roots, doc.comments, 0);
    return out;
}

}  // namespace hsfanim::hoops
