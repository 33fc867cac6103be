#include "json_writer.h"

#include <charconv>

namespace hsfanim::diag {
namespace {

constexpr char kHex[] = "0123456789abcdef";

void append_u00(std::string& out, unsigned byte) {
    out += "\\u00";
    out += kHex[byte >> 4U];
    out += kHex[byte & 0xFU];
}

// The replacement character, U+FFFD, in UTF-8.
constexpr std::string_view kReplacement = "\xEF\xBF\xBD";

// The range of the byte that follows a lead byte, from the table of
// well-formed UTF-8 (Unicode 15, table 3-7): it is what keeps out overlong
// forms, surrogates and code points above U+10FFFF, and it is the table that
// nlohmann::json's decoder implements, so the two replace the same bytes.
struct Lead {
    int length = 0;  // 0: not a lead byte
    unsigned char low = 0x80, high = 0xBF;
};

Lead lead_of(unsigned char c) {
    if (c >= 0xC2 && c <= 0xDF) return {2, 0x80, 0xBF};
    if (c == 0xE0) return {3, 0xA0, 0xBF};
    if (c == 0xED) return {3, 0x80, 0x9F};
    if (c >= 0xE1 && c <= 0xEF) return {3, 0x80, 0xBF};
    if (c == 0xF0) return {4, 0x90, 0xBF};
    if (c >= 0xF1 && c <= 0xF3) return {4, 0x80, 0xBF};
    if (c == 0xF4) return {4, 0x80, 0x8F};
    return {};
}

}  // namespace

JsonWriter& JsonWriter::key(std::string_view name) {
    next_member();
    string(name);
    out_ += ": ";
    after_key_ = true;
    return *this;
}

void JsonWriter::value(std::string_view text) {
    before_value();
    string(text);
}

void JsonWriter::value(std::uint64_t number) {
    before_value();
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, number).ptr;
    out_.append(digits, end);
}

void JsonWriter::value(std::int64_t number) {
    before_value();
    char digits[24];
    const auto end = std::to_chars(digits, digits + sizeof digits, number).ptr;
    out_.append(digits, end);
}

void JsonWriter::null() {
    before_value();
    out_ += "null";
}

std::string JsonWriter::finish() && {
    out_ += '\n';
    return std::move(out_);
}

void JsonWriter::open(char bracket) {
    before_value();
    out_ += bracket;
    has_members_.push_back(false);
}

void JsonWriter::close(char bracket) {
    const bool had_members = has_members_.back();
    has_members_.pop_back();
    if (had_members) {
        out_ += '\n';
        out_.append(2 * has_members_.size(), ' ');
    }
    out_ += bracket;
}

// A value in an object has had its key (which started the member); one in
// an array starts the next member itself.
void JsonWriter::before_value() {
    if (after_key_) {
        after_key_ = false;
    } else if (!has_members_.empty()) {
        next_member();
    }
}

void JsonWriter::next_member() {
    out_ += has_members_.back() ? ",\n" : "\n";
    has_members_.back() = true;
    out_.append(2 * has_members_.size(), ' ');
}

void JsonWriter::string(std::string_view text) {
    out_ += '"';
    std::size_t i = 0;
    while (i < text.size()) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c < 0x80) {
            switch (c) {
                case '"': out_ += "\\\""; break;
                case '\\': out_ += "\\\\"; break;
                case '\b': out_ += "\\b"; break;
                case '\f': out_ += "\\f"; break;
                case '\n': out_ += "\\n"; break;
                case '\r': out_ += "\\r"; break;
                case '\t': out_ += "\\t"; break;
                default:
                    if (c < 0x20) {
                        append_u00(out_, c);
                    } else {
                        out_ += static_cast<char>(c);
                    }
            }
            ++i;
            continue;
        }
        const Lead lead = lead_of(c);
        if (lead.length == 0) {  // cannot start a sequence: replaced alone
            out_ += kReplacement;
            ++i;
            continue;
        }
        std::size_t j = i + 1;
        bool complete = true;
        for (int k = 1; k < lead.length; ++k, ++j) {
            const auto low = k == 1 ? lead.low : static_cast<unsigned char>(0x80);
            const auto high = k == 1 ? lead.high : static_cast<unsigned char>(0xBF);
            if (j >= text.size() || static_cast<unsigned char>(text[j]) < low ||
                static_cast<unsigned char>(text[j]) > high) {
                complete = false;
                break;
            }
        }
        if (!complete) {  // cut short: one replacement, and text[j] is read afresh
            out_ += kReplacement;
            i = j;
            continue;
        }
        const auto second = static_cast<unsigned char>(text[i + 1]);
        if (c == 0xC2 && second <= 0x9F) {
            append_u00(out_, second);  // C1: U+0080..U+009F
        } else {
            out_.append(text, i, j - i);
        }
        i = j;
    }
    out_ += '"';
}

}  // namespace hsfanim::diag
