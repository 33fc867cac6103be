#include <fmt/format.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "hsfanim/diag/render.h"

namespace hsfanim::diag {
namespace {

// clang's palette: bold locations, bold coloured severities, a bold green caret.
constexpr std::string_view kReset = "\x1b[0m";
constexpr std::string_view kBold = "\x1b[1m";
constexpr std::string_view kRed = "\x1b[1;31m";
constexpr std::string_view kMagenta = "\x1b[1;35m";
constexpr std::string_view kCyan = "\x1b[1;36m";
constexpr std::string_view kGreen = "\x1b[1;32m";

// Minified XML puts a whole document on one line; past this many characters
// the source line is cut to a window around the caret so that one diagnostic
// cannot print megabytes.
constexpr std::size_t kMaxSnippetChars = 200;
constexpr std::string_view kEllipsis = "...";

unsigned byte_at(std::string_view text, std::size_t i) {
    return static_cast<unsigned char>(text[i]);
}

// Length of the well-formed UTF-8 sequence at text[i], or 0 when the bytes
// there are not one. Follows Unicode's table of well-formed byte sequences,
// so overlong forms, surrogates and code points past U+10FFFF are refused:
// a terminal must never be handed bytes it might decode differently.
std::size_t sequence_length(std::string_view text, std::size_t i) {
    const unsigned lead = byte_at(text, i);
    if (lead < 0x80U) return 1;
    std::size_t length = 0;
    unsigned low = 0x80U;  // range of the second byte; later ones are always 80..BF
    unsigned high = 0xBFU;
    if (lead >= 0xC2U && lead <= 0xDFU) {
        length = 2;
    } else if (lead >= 0xE0U && lead <= 0xEFU) {
        length = 3;
        if (lead == 0xE0U) low = 0xA0U;
        if (lead == 0xEDU) high = 0x9FU;
    } else if (lead >= 0xF0U && lead <= 0xF4U) {
        length = 4;
        if (lead == 0xF0U) low = 0x90U;
        if (lead == 0xF4U) high = 0x8FU;
    } else {
        return 0;
    }
    if (text.size() - i < length) return 0;
    const unsigned second = byte_at(text, i + 1);
    if (second < low || second > high) return 0;
    for (std::size_t k = 2; k < length; ++k) {
        if ((byte_at(text, i + k) & 0xC0U) != 0x80U) return 0;
    }
    return length;
}

void append_hex_escape(std::string& out, std::string_view prefix, unsigned value) {
    constexpr std::string_view kDigits = "0123456789abcdef";
    out += prefix;
    out += kDigits[(value >> 4U) & 0xFU];
    out += kDigits[value & 0xFU];
}

// Appends the printable form of the character at text[i]; returns the index
// of the next one.
std::size_t append_printable(std::string& out, std::string_view text, std::size_t i) {
    const std::size_t length = sequence_length(text, i);
    const unsigned lead = byte_at(text, i);
    if (length == 0) {
        append_hex_escape(out, "\\x", lead);
        return i + 1;
    }
    if (length == 1) {
        if ((lead < 0x20U && lead != '\t' && lead != '\n') || lead == 0x7FU) {
            append_hex_escape(out, "\\x", lead);
        } else {
            out += static_cast<char>(lead);
        }
        return i + 1;
    }
    // C1 controls (CSI, OSC, ...) are terminal commands as much as ESC is.
    // \u00NN keeps them apart from the \xNN of a stray byte 0x80..0x9F.
    if (length == 2 && lead == 0xC2U && byte_at(text, i + 1) <= 0x9FU) {
        append_hex_escape(out, "\\u00", byte_at(text, i + 1));
        return i + 2;
    }
    out += text.substr(i, length);
    return i + length;
}

std::size_t count_code_points(std::string_view text) {
    return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
        return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
    }));
}

std::string_view severity_colour(Severity s) {
    switch (s) {
        case Severity::note: return kCyan;
        case Severity::warning: return kMagenta;
        case Severity::error: return kRed;
    }
    return kRed;
}

// "name:line:col", "name:line", "name" or "hsfanim", as far as it is known.
std::string location_prefix(const Location& where) {
    if (!where.source) return "hsfanim";
    std::string prefix = printable(where.source->name());
    if (!where.known) return prefix;
    const LineCol lc = where.source->line_col(where.offset);
    prefix += fmt::format(":{}", lc.line);
    if (where.has_column) prefix += fmt::format(":{}", lc.col);
    return prefix;
}

// The source line of `where` and a caret under its column. The caret's
// padding copies TABs and is as wide as each character's printed form, so it
// lines up even after escapes and multi-byte characters.
void append_snippet(std::string& out, const Location& where, const TextStyle& style) {
    const SourceFile& src = *where.source;
    const std::uint32_t line = src.line_col(where.offset).line;
    const std::string_view text = src.line_text(line);
    const std::size_t line_start = src.offset_of({line, 1});
    const std::size_t caret_byte = std::min<std::size_t>(
        std::max<std::size_t>(where.offset, line_start) - line_start, text.size());

    // Characters are counted first and printed in a second pass, so a
    // hostile multi-megabyte line costs no more memory than the window.
    std::size_t count = 0;
    std::size_t caret_char = 0;  // characters wholly before the caret
    for (std::size_t i = 0; i < text.size(); ++count) {
        i += std::max<std::size_t>(1, sequence_length(text, i));
        if (i <= caret_byte) caret_char = count + 1;
    }
    std::size_t first = 0;
    std::size_t last = count;
    if (count > kMaxSnippetChars) {
        first = caret_char > kMaxSnippetChars / 2 ? caret_char - kMaxSnippetChars / 2 : 0;
        last = std::min(count, first + kMaxSnippetChars);
        first = last - kMaxSnippetChars;
    }

    std::string shown;
    std::string padding;
    if (first > 0) {
        shown += kEllipsis;
        padding.append(kEllipsis.size(), ' ');
    }
    std::size_t k = 0;
    for (std::size_t i = 0; i < text.size() && k < last; ++k) {
        if (k < first) {
            i += std::max<std::size_t>(1, sequence_length(text, i));
            continue;
        }
        const std::size_t begin = shown.size();
        i = append_printable(shown, text, i);
        if (k >= caret_char) continue;
        const std::string_view printed = std::string_view(shown).substr(begin);
        if (printed == "\t") {
            padding += '\t';
        } else {
            padding.append(count_code_points(printed), ' ');
        }
    }
    if (last < count) shown += kEllipsis;

    const std::string number = fmt::format("{}", line);
    const std::size_t gutter = std::max<std::size_t>(4, number.size()) + 1;
    out.append(gutter - number.size(), ' ');
    out += number;
    out += " |";
    if (!shown.empty()) {
        out += ' ';
        out += shown;
    }
    out += '\n';

    out.append(gutter, ' ');
    out += " | ";
    out += padding;
    if (style.color) out += kGreen;
    out += '^';
    if (style.color) out += kReset;
    out += '\n';
}

// One line "location: severity: message" plus its snippet.
void append_entry(std::string& out, const Location& where, Severity severity,
                  std::string_view message, std::string_view suffix, bool primary,
                  const TextStyle& style) {
    if (style.color) out += kBold;
    out += location_prefix(where);
    out += ':';
    if (style.color) out += kReset;
    out += ' ';
    if (style.color) out += severity_colour(severity);
    out += to_string(severity);
    out += ':';
    if (style.color) out += kReset;
    out += ' ';
    // As clang does, the message of the diagnostic itself is bold, a note's is not.
    const bool bold_message = style.color && primary;
    if (bold_message) out += kBold;
    out += printable(message);
    out += suffix;
    if (bold_message) out += kReset;
    out += '\n';
    if (style.show_source && where.source && where.known && where.has_column) {
        append_snippet(out, where, style);
    }
}

}  // namespace

std::string printable(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (std::size_t i = 0; i < text.size();) i = append_printable(out, text, i);
    return out;
}

void render_text(std::ostream& out, const Diagnostic& d, const TextStyle& style) {
    std::string text;
    std::string suffix = fmt::format(" [{}]", d.id());
    if (d.repeats > 1) suffix += fmt::format(" (and {} more like this)", d.repeats - 1);
    append_entry(text, d.location, d.severity, d.message, suffix, true, style);
    for (const Note& n : d.notes) {
        append_entry(text, n.location, Severity::note, n.message, {}, false, style);
    }
    out << text;
}

}  // namespace hsfanim::diag
