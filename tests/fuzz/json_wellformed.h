// fuzz_lint's check that the JSON and SARIF reports are JSON: RFC 8259's
// grammar, whole, without building anything. It accepts what
// nlohmann::json::accept accepts (json_wellformed_test.cpp compares the
// two), at a fraction of the cost under ASan and coverage instrumentation,
// but for two things: a NUL byte between tokens, which nlohmann takes for the
// end of the text, and nesting deeper than 512 (the reports nest 8 deep).
#pragma once

#include <cstddef>
#include <string_view>

namespace hsfanim::fuzz {

class JsonGrammar {
public:
    explicit JsonGrammar(std::string_view text) : s_(text) {}

    /// One value, white space around it, nothing else; strings well-formed
    /// UTF-8 without raw control characters, \u escapes with their surrogates
    /// paired, numbers as the grammar spells them; nesting at most `max_depth`.
    bool document(int max_depth = 512) {
        depth_left_ = max_depth;
        space();
        if (!value()) return false;
        space();
        return i_ == s_.size();
    }

private:
    [[nodiscard]] int peek() const { return i_ < s_.size() ? static_cast<unsigned char>(s_[i_]) : -1; }
    bool eat(char c) {
        if (peek() != static_cast<unsigned char>(c)) return false;
        ++i_;
        return true;
    }
    void space() {
        while (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r') ++i_;
    }
    bool word(std::string_view w) {
        if (s_.substr(i_, w.size()) != w) return false;
        i_ += w.size();
        return true;
    }
    bool digits() {
        const std::size_t start = i_;
        while (peek() >= '0' && peek() <= '9') ++i_;
        return i_ > start;
    }

    bool value() {
        switch (peek()) {
            case '{': return container('}', true);
            case '[': return container(']', false);
            case '"': return string();
            case 't': return word("true");
            case 'f': return word("false");
            case 'n': return word("null");
            default: return number();
        }
    }

    // An object (members "key": value) or an array, after its bracket.
    bool container(char close, bool members) {
        if (--depth_left_ < 0) return false;
        ++i_;
        space();
        if (!eat(close)) {
            do {
                space();
                if (members) {
                    if (!string()) return false;
                    space();
                    if (!eat(':')) return false;
                    space();
                }
                if (!value()) return false;
                space();
            } while (eat(','));
            if (!eat(close)) return false;
        }
        ++depth_left_;
        return true;
    }

    bool number() {
        eat('-');
        if (!eat('0') && !digits()) return false;
        if (eat('.') && !digits()) return false;
        if (eat('e') || eat('E')) {
            if (!eat('+')) eat('-');
            if (!digits()) return false;
        }
        return true;
    }

    int hex4() {
        int v = 0;
        for (int k = 0; k < 4; ++k) {
            const int c = peek();
            int d = -1;
            if (c >= '0' && c <= '9') d = c - '0';
            if (c >= 'a' && c <= 'f') d = c - 'a' + 10;
            if (c >= 'A' && c <= 'F') d = c - 'A' + 10;
            if (d < 0) return -1;
            v = v * 16 + d;
            ++i_;
        }
        return v;
    }

    bool escape() {
        const int c = peek();
        ++i_;
        switch (c) {
            case '"': case '\\': case '/': case 'b': case 'f': case 'n': case 'r': case 't': return true;
            case 'u': {
                const int u = hex4();
                if (u < 0 || (u >= 0xDC00 && u <= 0xDFFF)) return false;  // a lone low surrogate
                if (u < 0xD800 || u > 0xDBFF) return true;
                if (!eat('\\') || !eat('u')) return false;  // a high one needs its low one
                const int low = hex4();
                return low >= 0xDC00 && low <= 0xDFFF;
            }
            default: return false;
        }
    }

    // One UTF-8 sequence of two to four bytes (Unicode table 3-7).
    bool multibyte() {
        const int c = peek();
        int length = 0, low = 0x80, high = 0xBF;
        if (c >= 0xC2 && c <= 0xDF) length = 2;
        else if (c == 0xE0) length = 3, low = 0xA0;
        else if (c == 0xED) length = 3, high = 0x9F;
        else if (c >= 0xE1 && c <= 0xEF) length = 3;
        else if (c == 0xF0) length = 4, low = 0x90;
        else if (c >= 0xF1 && c <= 0xF3) length = 4;
        else if (c == 0xF4) length = 4, high = 0x8F;
        else return false;
        ++i_;
        for (int k = 1; k < length; ++k, low = 0x80, high = 0xBF) {
            if (peek() < low || peek() > high) return false;
            ++i_;
        }
        return true;
    }

    bool string() {
        if (!eat('"')) return false;
        for (;;) {
            const int c = peek();
            if (c < 0x20) return false;  // the end of the text (-1) or a raw control
            if (c == '"') {
                ++i_;
                return true;
            }
            if (c == '\\') {
                ++i_;
                if (!escape()) return false;
            } else if (c < 0x80) {
                ++i_;
            } else if (!multibyte()) {
                return false;
            }
        }
    }

    std::string_view s_;
    std::size_t i_ = 0;
    int depth_left_ = 0;
};

/// Whether `text` is one JSON document (JsonGrammar::document).
inline bool json_wellformed(std::string_view text) { return JsonGrammar(text).document(); }

}  // namespace hsfanim::fuzz
