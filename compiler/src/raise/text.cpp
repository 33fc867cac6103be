// Strings in a compiled file come from anywhere (a hand-made or damaged
// buffer passes the verifier as long as it is well-formed): they are checked
// here, not trusted.
//
// XML 1.0 has no way at all to write NUL, the other C0 controls but TAB, LF
// and CR, U+FFFE and U+FFFF (not even as character references), and the
// reader takes UTF-8 only, so those are refused. TAB, LF and CR are written
// as character references: raw, an attribute value would be normalised to
// spaces and a CR in content to LF. DEL, the C1 controls and the Unicode line
// and paragraph separators are legal but invisible or act on terminals and
// editors; they are written as references too, so that no control character
// appears raw in the output. Inside a quoted string key the item parser ends
// the key at the first '"', decoded or not, so a key holding one has no
// spelling at all.
#include "text.h"

#include <array>
#include <cstdint>

namespace hsfanim::raise {
namespace {

// The next code point of `s` at `i` (advancing `i`), or -1 when the bytes
// there are not valid UTF-8 (overlong forms, surrogates and values beyond
// U+10FFFF included).
std::int32_t next_code_point(std::string_view s, std::size_t& i) {
    const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(s[k]); };
    const std::uint8_t b0 = byte(i);
    if (b0 < 0x80) {
        ++i;
        return b0;
    }
    std::size_t len = 0;
    std::uint32_t cp = 0, min = 0;
    if (b0 >= 0xC2 && b0 <= 0xDF) {
        len = 2, cp = b0 & 0x1FU, min = 0x80;
    } else if (b0 >= 0xE0 && b0 <= 0xEF) {
        len = 3, cp = b0 & 0x0FU, min = 0x800;
    } else if (b0 >= 0xF0 && b0 <= 0xF4) {
        len = 4, cp = b0 & 0x07U, min = 0x10000;
    } else {
        return -1;
    }
    if (s.size() - i < len) return -1;
    for (std::size_t k = 1; k < len; ++k) {
        const std::uint8_t b = byte(i + k);
        if ((b & 0xC0U) != 0x80) return -1;
        cp = (cp << 6) | (b & 0x3FU);
    }
    if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return -1;
    i += len;
    return static_cast<std::int32_t>(cp);
}

// Legal in XML, but written as a reference so that it is never raw.
bool referenced(std::int32_t cp) {
    return cp == 0x09 || cp == 0x0A || cp == 0x0D || (cp >= 0x7F && cp <= 0x9F) || cp == 0x2028 ||
           cp == 0x2029;
}

void append_reference(std::string& out, std::int32_t cp) {
    constexpr std::array<char, 16> hex = {'0', '1', '2', '3', '4', '5', '6', '7',
                                          '8', '9', 'A', 'B', 'C', 'D', 'E', 'F'};
    out += "&#x";
    bool digits = false;
    for (int shift = 20; shift >= 0; shift -= 4) {
        const auto d = static_cast<std::size_t>((static_cast<std::uint32_t>(cp) >> shift) & 0xFU);
        if (d == 0 && !digits && shift > 0) continue;
        digits = true;
        out += hex[d];
    }
    out += ';';
}

}  // namespace

const char* unwritable(std::string_view s, bool quoted_key) {
    for (std::size_t i = 0; i < s.size();) {
        const std::int32_t cp = next_code_point(s, i);
        if (cp < 0) return "it is not valid UTF-8";
        if (cp < 0x20 && cp != 0x09 && cp != 0x0A && cp != 0x0D) {
            return "it holds a control character that XML cannot carry";
        }
        if (cp == 0xFFFE || cp == 0xFFFF) return "it holds U+FFFE or U+FFFF, which XML cannot carry";
        if (quoted_key && cp == '"') return "a string key cannot hold '\"'";
    }
    return nullptr;
}

void append_escaped(std::string& out, std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t at = i;
        const std::int32_t cp = next_code_point(s, i);
        if (cp < 0) {  // broken precondition: drop the byte rather than loop
            i = at + 1;
            continue;
        }
        switch (cp) {
            case '&':
                out += "&amp;";
                continue;
            case '<':
                out += "&lt;";
                continue;
            case '>':
                out += "&gt;";
                continue;
            case '"':
                out += "&quot;";
                continue;
            default:
                break;
        }
        if (referenced(cp)) {
            append_reference(out, cp);
        } else {
            out.append(s.substr(at, i - at));
        }
    }
}

bool optional_text(const flatbuffers::String* s, const std::string& what, std::optional<std::string>& out,
                   Why& why) {
    out.reset();
    if (s == nullptr) return true;
    if (s->size() == 0) return why.fail(what + " is present but empty, which the compiler leaves out");
    if (const char* bad = unwritable(s->string_view(), false))
        return why.fail(what + " cannot be written: " + bad);
    out = s->str();
    return true;
}

std::string upper(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(c >= 'a' && c <= 'z' ? c - 'a' + 'A' : c);
    return out;
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    return out;
}

std::string_view trim(std::string_view s) {
    const auto ws = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
    while (!s.empty() && ws(s.front())) s.remove_prefix(1);
    while (!s.empty() && ws(s.back())) s.remove_suffix(1);
    return s;
}

}  // namespace hsfanim::raise
