// The HOOPS dialect tokenizer. Decisions beyond dialect.h:
//   - One pass, no recursion: open elements live on an explicit stack, so
//     depth costs no native stack and the depth limit is a plain count.
//   - It stops at the first problem: after a misread token HOOPS's own
//     reading of the rest is a guess, and a migration must not guess.
//   - A bracketed item ends at its matching ']'; a '<' before it is taken for
//     a missing ']' (HOOPS would read on into the markup).
//   - An unquoted value that runs into a tab or line break is refused only
//     when text follows before the value's end (HOOPS would swallow that
//     text, §1.1); trailing white space is dropped.
//   - A CR ends nothing in HOOPS (§1.3) and is dropped from bare tokens,
//     where HOOPS keeps it harmlessly for numbers; CRLF files then migrate
//     like LF ones.
#include "hsfanim/hoops/dialect.h"

#include <string_view>

namespace hsfanim::hoops {

const Attribute* Element::attribute(std::string_view n) const {
    for (auto it = attributes.rbegin(); it != attributes.rend(); ++it) {
        if (it->name == n) return &*it;
    }
    return nullptr;
}

Attribute* Element::attribute(std::string_view n) {
    return const_cast<Attribute*>(static_cast<const Element*>(this)->attribute(n));
}

namespace {

using diag::Code;
using diag::Location;
using diag::Offset;

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The offset of the first byte that is not well-formed UTF-8, or npos.
std::size_t first_bad_utf8(std::string_view t) {
    std::size_t i = 0;
    while (i < t.size()) {
        const auto c = static_cast<unsigned char>(t[i]);
        std::size_t len = 0;
        unsigned min = 0;
        if (c < 0x80) {
            ++i;
            continue;
        }
        if ((c & 0xE0) == 0xC0) len = 2, min = 0x80;
        else if ((c & 0xF0) == 0xE0) len = 3, min = 0x800;
        else if ((c & 0xF8) == 0xF0) len = 4, min = 0x10000;
        else return i;
        if (i + len > t.size()) return i;
        unsigned cp = c & (0x7F >> len);
        for (std::size_t k = 1; k < len; ++k) {
            const auto d = static_cast<unsigned char>(t[i + k]);
            if ((d & 0xC0) != 0x80) return i;
            cp = (cp << 6) | (d & 0x3F);
        }
        if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return i;
        i += len;
    }
    return std::string_view::npos;
}

// The code point of the UTF-8 sequence at t[i] (already checked well-formed),
// and its length in `len`.
char32_t code_point(std::string_view t, std::size_t i, std::size_t& len) {
    const auto c = static_cast<unsigned char>(t[i]);
    len = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 ? 2 : (c & 0xF0) == 0xE0 ? 3 : 4;
    char32_t cp = len == 1 ? c : c & (0x7FU >> len);
    for (std::size_t k = 1; k < len && i + k < t.size(); ++k) {
        cp = (cp << 6) | (static_cast<unsigned char>(t[i + k]) & 0x3FU);
    }
    return cp;
}

// XML 1.0 (fifth edition, as libxml2 reads it) NameStartChar without ':',
// and NameChar without ':'.
bool name_start(char32_t c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_' || (c >= 0xC0 && c <= 0xD6) ||
           (c >= 0xD8 && c <= 0xF6) || (c >= 0xF8 && c <= 0x2FF) || (c >= 0x370 && c <= 0x37D) ||
           (c >= 0x37F && c <= 0x1FFF) || (c >= 0x200C && c <= 0x200D) || (c >= 0x2070 && c <= 0x218F) ||
           (c >= 0x2C00 && c <= 0x2FEF) || (c >= 0x3001 && c <= 0xD7FF) || (c >= 0xF900 && c <= 0xFDCF) ||
           (c >= 0xFDF0 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0xEFFFF);
}
bool name_char(char32_t c) {
    return name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.' || c == 0xB7 ||
           (c >= 0x300 && c <= 0x36F) || (c >= 0x203F && c <= 0x2040);
}

// The longest name libxml2 reads without XML_PARSE_HUGE (XML_MAX_NAME_LENGTH).
constexpr std::size_t kMaxNameBytes = 50000;

// Why XML with namespaces cannot hold `n` as an element or attribute name,
// or empty when it can: a name (XML 1.0 fifth edition) with at most one ':',
// between two non-empty parts (a QName: XML readers that know namespaces,
// libxml2 among them, refuse "a:b:c", ":a" and "a:"), at most kMaxNameBytes.
// Whether its prefix is declared is the writer's check (writer.h).
std::string name_problem(std::string_view n) {
    if (n.empty()) return "an empty name";
    if (n.size() > kMaxNameBytes) {
        return "a name of " + std::to_string(n.size()) + " bytes: XML readers take at most " +
               std::to_string(kMaxNameBytes);
    }
    bool start = true;  // at the start of the name or of the part after ':'
    bool colon = false;
    for (std::size_t i = 0, len = 0; i < n.size(); i += len) {
        const char32_t c = code_point(n, i, len);
        if (c == ':') {
            if (colon) return "more than one ':' (XML namespaces allow one, between a prefix and a local name)";
            if (start) return "a ':' at the start of the name";
            colon = start = true;
            continue;
        }
        if (start ? !name_start(c) : !name_char(c)) {
            return start ? "a character that cannot start a name" : "a character that a name cannot hold";
        }
        start = false;
    }
    if (start) return "a ':' at the end of the name";
    return {};
}

std::string shown(std::string_view s) {
    std::string out;
    for (const char c : s.substr(0, 40)) {
        if (c == '\t') out += "\\t";
        else if (c == '\n') out += "\\n";
        else if (c == '\r') out += "\\r";
        else out += c;
    }
    if (s.size() > 40) out += "...";
    return out;
}

class Tokenizer {
public:
    Tokenizer(diag::SourcePtr src, const DialectOptions& o, diag::DiagnosticSink& sink)
        : src_(std::move(src)), t_(src_->text()), o_(o), sink_(sink) {}

    std::optional<DialectDocument> run();

private:
    bool fail(std::size_t at, std::string message) {
        sink_.report(Code::HOOPS_SYNTAX, Location::at(src_, static_cast<Offset>(std::min(at, t_.size()))),
                     {std::move(message)});
        return false;
    }
    bool count_token(std::size_t at) {
        if (++tokens_ <= o_.max_tokens) return true;
        sink_.report(Code::LIMIT_TOKENS, Location::at(src_, static_cast<Offset>(at)),
                     {std::to_string(o_.max_tokens), std::to_string(o_.max_tokens)});
        return false;
    }
    bool declaration();
    bool end_tag();
    bool start_tag();
    bool attribute(Element& e);
    bool items(Element& e);
    void close(Element&& e);

    diag::SourcePtr src_;
    std::string_view t_;
    const DialectOptions& o_;
    diag::DiagnosticSink& sink_;
    std::size_t i_ = 0;
    std::size_t tokens_ = 0;
    std::vector<Element> open_;
    std::vector<Element> roots_;
    std::vector<Comment> comments_;  // around the roots
};

void Tokenizer::close(Element&& e) {
    if (open_.empty()) roots_.push_back(std::move(e));
    else open_.back().children.push_back(std::move(e));
}

// `<?...>` or `<!...>`: skipped to the '>' that balances the '<' (§1.2).
bool Tokenizer::declaration() {
    const std::size_t start = i_;
    const bool comment = t_.substr(i_, 4) == "<!--";
    int depth = 0;
    for (; i_ < t_.size(); ++i_) {
        if (t_[i_] == '<') ++depth;
        else if (t_[i_] == '>' && --depth == 0) break;
    }
    if (i_ >= t_.size()) {
        return fail(start, comment ? "unterminated comment: HOOPS skips it to a '>' that balances its '<', and there is none"
                                   : "unterminated declaration: no '>' balances its '<'");
    }
    if (comment && (i_ - start < 6 || t_.substr(i_ - 2, 2) != "--")) {
        return fail(i_, "HOOPS ends this comment here, at the first '>' that balances its '<', not at '-->'; "
                        "remove the '>' from the comment");
    }
    ++i_;
    if (!comment) return true;
    if (!count_token(start)) return false;
    // The check above leaves at least "<!--" + "-->" (i_ is past the '>').
    Comment c{std::string(t_.substr(start + 4, i_ - 3 - (start + 4))), static_cast<Offset>(start), 0};
    std::vector<Comment>& into = open_.empty() ? comments_ : open_.back().comments;
    c.before = open_.empty() ? roots_.size() : open_.back().children.size();
    into.push_back(std::move(c));
    return true;
}

bool Tokenizer::end_tag() {
    const std::size_t start = i_;
    const std::size_t gt = t_.find('>', i_);
    if (gt == std::string_view::npos) return fail(start, "unterminated end tag");
    if (open_.empty()) return fail(start, "end tag '" + shown(t_.substr(start, gt + 1 - start)) + "' closes no element");
    std::string_view name = t_.substr(start + 2, gt - start - 2);
    while (!name.empty() && is_space(name.back())) name.remove_suffix(1);
    Element e = std::move(open_.back());
    open_.pop_back();
    e.end_name = std::string(name);
    e.end_at = static_cast<Offset>(start);
    i_ = gt + 1;
    close(std::move(e));
    return true;
}

bool Tokenizer::attribute(Element& e) {
    const std::size_t name_at = i_;
    while (i_ < t_.size() && t_[i_] != ' ' && t_[i_] != '=' && t_[i_] != '>' && t_[i_] != '/' && t_[i_] != '\t' &&
           t_[i_] != '\n' && t_[i_] != '\r' && t_[i_] != '"') {
        ++i_;
    }
    const std::string_view name = t_.substr(name_at, i_ - name_at);
    if (name.empty()) return fail(name_at, "expected an attribute name, found '" + shown(t_.substr(i_, 1)) + "'");
    if (i_ < t_.size() && (t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) {
        return fail(i_, "a tab or line break after the attribute name '" + shown(name) +
                            "': HOOPS reads it into the name; write a space");
    }
    if (const std::string why = name_problem(name); !why.empty()) {
        return fail(name_at, "'" + shown(name) + "' is not a name that XML can hold: " + why);
    }
    if (!count_token(name_at)) return false;
    while (i_ < t_.size() && t_[i_] == ' ') ++i_;
    if (i_ >= t_.size() || t_[i_] != '=') return fail(i_, "attribute '" + std::string(name) + "' has no '=' and value");
    ++i_;
    while (i_ < t_.size() && t_[i_] == ' ') ++i_;
    Attribute a;
    a.name = std::string(name);
    a.name_at = static_cast<Offset>(name_at);
    if (i_ < t_.size() && t_[i_] == '"') {
        const std::size_t close = t_.find('"', i_ + 1);
        if (close == std::string_view::npos) return fail(i_, "unterminated quoted value of '" + a.name + "'");
        a.quoted = true;
        a.value_at = static_cast<Offset>(i_ + 1);
        a.value = std::string(t_.substr(i_ + 1, close - i_ - 1));
        i_ = close + 1;
    } else {
        const std::size_t v = i_;
        while (i_ < t_.size() && t_[i_] != ' ' && t_[i_] != '>' && t_[i_] != '/') ++i_;
        std::string_view value = t_.substr(v, i_ - v);
        const std::size_t ws = value.find_first_of("\t\n\r");
        if (ws != std::string_view::npos) {
            if (value.find_first_not_of(" \t\n\r", ws) != std::string_view::npos) {
                return fail(v + ws, "the unquoted value of '" + a.name +
                                        "' runs on past a tab or line break: HOOPS reads '" + shown(value) +
                                        "' as one value; quote it or end it with a space");
            }
            value = value.substr(0, ws);
        }
        if (value.empty()) return fail(v, "attribute '" + a.name + "' has no value");
        a.value_at = static_cast<Offset>(v);
        a.value = std::string(value);
    }
    e.attributes.push_back(std::move(a));
    return true;
}

// List content, up to the next '<' (§1.3).
bool Tokenizer::items(Element& e) {
    while (true) {
        while (i_ < t_.size() && is_space(t_[i_])) ++i_;
        if (i_ >= t_.size() || t_[i_] == '<') return true;
        const std::size_t at = i_;
        const char c = t_[i_];
        if (!count_token(at)) return false;
        if (c == '"') {
            const std::size_t close = t_.find('"', i_ + 1);
            if (close == std::string_view::npos) return fail(at, "unterminated quoted item");
            i_ = close + 1;
        } else if (c == '[') {
            int depth = 0;
            for (; i_ < t_.size(); ++i_) {
                if (t_[i_] == '[') ++depth;
                else if (t_[i_] == ']' && --depth == 0) break;
                else if (t_[i_] == '<') return fail(at, "bracketed item without its ']' before the next '<'");
            }
            if (i_ >= t_.size()) return fail(at, "unterminated bracketed item: no ']' closes its '['");
            ++i_;
        } else if (static_cast<unsigned char>(c) < 0x21 || static_cast<unsigned char>(c) > 0x7E) {
            return fail(at, "a byte that HOOPS skips in list content: quote non-ASCII text");
        } else {
            while (i_ < t_.size() && t_[i_] != ' ' && t_[i_] != '\t' && t_[i_] != '\n' && t_[i_] != '<') ++i_;
        }
        std::string text(t_.substr(at, i_ - at));
        if (c != '"' && c != '[') std::erase(text, '\r');
        e.items.push_back({std::move(text), static_cast<Offset>(at)});
    }
}

bool Tokenizer::start_tag() {
    const std::size_t at = i_;
    std::size_t j = i_ + 1;
    while (j < t_.size() && t_[j] != ' ' && t_[j] != '/' && t_[j] != '>') ++j;
    const std::string_view name = t_.substr(i_ + 1, j - i_ - 1);
    if (name.empty()) return fail(at, "'<' without a tag name");
    if (const std::size_t ws = name.find_first_of("\t\n\r"); ws != std::string_view::npos) {
        return fail(at + 1 + ws, "a tab or line break after the tag name '" + shown(name.substr(0, ws)) +
                                     "': HOOPS reads it into the name and skips the element; write a space");
    }
    if (const std::string why = name_problem(name); !why.empty()) {
        return fail(at + 1, "'" + shown(name) + "' is not a name that XML can hold: " + why);
    }
    if (open_.size() >= o_.max_depth) {
        sink_.report(Code::LIMIT_DEPTH, Location::at(src_, static_cast<Offset>(at)),
                     {std::to_string(open_.size() + 1), std::to_string(o_.max_depth)});
        return false;
    }
    if (!count_token(at)) return false;
    Element e;
    e.name = std::string(name);
    e.at = static_cast<Offset>(at);
    i_ = j;
    while (true) {
        while (i_ < t_.size() && is_space(t_[i_])) ++i_;  // any white space before a name (§1.1)
        if (i_ >= t_.size()) return fail(at, "unterminated tag '<" + e.name + "'");
        if (t_[i_] == '>') {
            ++i_;
            break;
        }
        if (t_[i_] == '/') {
            if (i_ + 1 < t_.size() && t_[i_ + 1] == '>') {
                i_ += 2;
                e.self_closing = true;
                close(std::move(e));
                return true;
            }
            return fail(i_, "'/' inside a tag must be followed by '>'");
        }
        if (!attribute(e)) return false;
    }
    // Content: child elements when the first non-blank character is '<' (§1.3).
    std::size_t k = i_;
    while (k < t_.size() && is_space(t_[k])) ++k;
    if (k < t_.size() && t_[k] != '<') {
        if (!items(e)) return false;
        if (i_ < t_.size() && t_.substr(i_, 2) != "</") {
            return fail(i_, "'<" + e.name + ">' holds list items and markup: an element holds either child "
                            "elements or list items, and HOOPS ends list content at the first '<'");
        }
    }
    open_.push_back(std::move(e));
    return true;
}

std::optional<DialectDocument> Tokenizer::run() {
    if (const std::size_t bad = first_bad_utf8(t_); bad != std::string_view::npos) {
        sink_.report(Code::XML_ENCODING, Location::at(src_, static_cast<Offset>(bad)),
                     {"bytes that are not UTF-8"});
        return std::nullopt;
    }
    for (std::size_t k = 0; k < t_.size(); ++k) {
        const auto c = static_cast<unsigned char>(t_[k]);
        if (c < 0x20 && c != '\t' && c != '\n' && c != '\r') {
            fail(k, "control character " + std::to_string(c) + " (XML cannot hold it)");
            return std::nullopt;
        }
        // U+FFFE and U+FFFF (EF BF BE, EF BF BF) are not XML characters either.
        if (c == 0xEF && t_.substr(k + 1, 1) == "\xBF" && k + 2 < t_.size() &&
            (t_[k + 2] == '\xBE' || t_[k + 2] == '\xBF')) {
            fail(k, std::string("the non-character U+") + (t_[k + 2] == '\xBE' ? "FFFE" : "FFFF") +
                        " (XML cannot hold it)");
            return std::nullopt;
        }
    }
    if (t_.substr(0, 3) == "\xEF\xBB\xBF") i_ = 3;
    while (true) {
        while (i_ < t_.size() && is_space(t_[i_])) ++i_;
        if (i_ >= t_.size()) break;
        bool ok = true;
        if (t_[i_] != '<') {
            std::size_t end = i_;
            while (end < t_.size() && !is_space(t_[end]) && t_[end] != '<') ++end;
            ok = fail(i_, "text '" + shown(t_.substr(i_, end - i_)) + "' between elements: only Timeline and "
                          "interpolators hold text, as their first content");
        } else if (i_ + 1 < t_.size() && (t_[i_ + 1] == '?' || t_[i_ + 1] == '!')) {
            ok = declaration();
        } else if (i_ + 1 < t_.size() && t_[i_ + 1] == '/') {
            ok = end_tag();
        } else {
            ok = start_tag();
        }
        if (!ok) return std::nullopt;
    }
    if (!open_.empty()) {
        const Element& e = open_.back();
        sink_.report(Code::HOOPS_SYNTAX, Location::at(src_, static_cast<Offset>(t_.size())),
                     {"end of input inside '<" + e.name + ">'"})
            .note(Location::at(src_, e.at), "'<" + e.name + ">' opened here");
        return std::nullopt;
    }
    if (roots_.empty()) {
        fail(t_.size(), "no element in the input");
        return std::nullopt;
    }
    return DialectDocument{src_, std::move(roots_), std::move(comments_)};
}

}  // namespace

std::optional<DialectDocument> parse_dialect(diag::SourcePtr source, const DialectOptions& options,
                                             diag::DiagnosticSink& sink) {
    return Tokenizer(std::move(source), options, sink).run();
}

}  // namespace hsfanim::hoops
