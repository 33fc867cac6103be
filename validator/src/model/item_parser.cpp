#include "hsfanim/model/item_parser.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cfloat>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <system_error>
#include <utility>

namespace hsfanim::model {
namespace {

using diag::Code;

constexpr bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }
constexpr bool is_digit(char c) { return c >= '0' && c <= '9'; }
constexpr bool is_letter(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z'); }
constexpr char to_lower(char c) {
    return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c;
}

bool equals_ci(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (to_lower(a[i]) != to_lower(b[i])) return false;
    }
    return true;
}

// ---- numbers ---------------------------------------------------------------------------

enum class NumStatus : std::uint8_t { ok, malformed, not_finite, out_of_range };

struct Lexed {
    NumStatus status = NumStatus::malformed;
    double value = 0;
    bool integral = false;  // written without fraction or exponent
};

// from_chars would accept these spellings; they are refused with a reason of their own so that
// "nan" does not read as an unknown modifier or a string key.
bool is_nonfinite_spelling(std::string_view t) {
    if (!t.empty() && (t.front() == '+' || t.front() == '-')) t.remove_prefix(1);
    return equals_ci(t, "nan") || equals_ci(t, "inf") || equals_ci(t, "infinity");
}

// A token is judged as a number (and refused as one) as soon as it starts like one, so that
// `12abc` is reported as a bad number rather than accepted as a string key.
bool looks_numeric(std::string_view t) {
    if (t.empty()) return false;
    const char c = t.front();
    return is_digit(c) || c == '.' || c == '+' || c == '-' || is_nonfinite_spelling(t);
}

// The grammar is checked by hand before from_chars, because from_chars alone is laxer in places
// ("inf", "nan(...)", and it stops quietly before junk) and stricter in others (a leading '+').
Lexed lex_number(std::string_view t) {
    Lexed r;
    const auto malformed = [&] {
        if (is_nonfinite_spelling(t)) r.status = NumStatus::not_finite;
        return r;
    };
    const std::size_t n = t.size();
    std::size_t i = 0;
    if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
    const std::size_t int_begin = i;
    while (i < n && is_digit(t[i])) ++i;
    const std::size_t int_digits = i - int_begin;
    std::size_t frac_digits = 0;
    bool has_dot = false;
    if (i < n && t[i] == '.') {
        has_dot = true;
        ++i;
        const std::size_t frac_begin = i;
        while (i < n && is_digit(t[i])) ++i;
        frac_digits = i - frac_begin;
    }
    if (int_digits == 0 && frac_digits == 0) return malformed();
    bool has_exp = false;
    if (i < n && (t[i] == 'e' || t[i] == 'E')) {
        has_exp = true;
        ++i;
        if (i < n && (t[i] == '+' || t[i] == '-')) ++i;
        const std::size_t exp_begin = i;
        while (i < n && is_digit(t[i])) ++i;
        if (i == exp_begin) return r;
    }
    if (i != n) return malformed();

    // Most numbers in a document are short decimals: 15 digits or fewer, no exponent. Their
    // digits are an integer below 2^53 and their scale a power of ten below 10^22, both exact
    // doubles, so one division rounds the value correctly, as from_chars does (Clinger's fast
    // path); from_chars was the largest single cost of linting keys (perf).
    if (!has_exp && int_digits + frac_digits <= 15) {
        static constexpr std::array<double, 16> kPow10 = {1e0, 1e1, 1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                          1e8, 1e9, 1e10, 1e11, 1e12, 1e13, 1e14, 1e15};
        std::uint64_t m = 0;
        for (std::size_t k = int_begin; k < n; ++k) {
            if (t[k] != '.') m = m * 10 + static_cast<std::uint64_t>(t[k] - '0');
        }
        const double v = static_cast<double>(m) / kPow10[frac_digits];
        r.status = NumStatus::ok;
        r.value = t.front() == '-' ? -v : v;
        r.integral = !has_dot;
        return r;
    }

    std::string_view num = t;
    if (num.front() == '+') num.remove_prefix(1);
    double v = 0;
    const auto [ptr, ec] = std::from_chars(num.data(), num.data() + num.size(), v);
    if (ec == std::errc::result_out_of_range) {
        // from_chars says the same for underflow as for overflow; XSD reads a
        // tiny value (1e-400) as 0, so only an overflow is out of range.
        const std::size_t e = num.find_first_of("eE");
        if (e == std::string_view::npos || e + 1 >= num.size() || num[e + 1] != '-') {
            r.status = NumStatus::out_of_range;
            return r;
        }
        r.status = NumStatus::ok;
        r.value = num.front() == '-' ? -0.0 : 0.0;
        return r;
    }
    if (ec != std::errc{} || ptr != num.data() + num.size()) return r;
    // Values end up as 32-bit floats in compiled files; refuse what would become infinite.
    if (!(std::fabs(v) <= static_cast<double>(FLT_MAX))) {
        r.status = NumStatus::out_of_range;
        return r;
    }
    r.status = NumStatus::ok;
    r.value = v;
    r.integral = !has_dot && !has_exp;
    return r;
}

// [+-]? digits, as int64.
std::optional<std::int64_t> lex_integer(std::string_view t) {
    // from_chars takes '-' but not '+'; strip a '+' only where no other sign follows it.
    if (t.size() > 1 && t.front() == '+' && is_digit(t[1])) t.remove_prefix(1);
    const std::size_t digits_at = !t.empty() && t.front() == '-' ? 1 : 0;
    if (t.size() == digits_at) return std::nullopt;
    for (std::size_t i = digits_at; i < t.size(); ++i) {
        if (!is_digit(t[i])) return std::nullopt;
    }
    std::int64_t v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec != std::errc{} || ptr != t.data() + t.size()) return std::nullopt;
    return v;
}

const char* reason(NumStatus s) {
    switch (s) {
        case NumStatus::not_finite: return " (not finite)";
        case NumStatus::out_of_range: return " (out of range)";
        case NumStatus::ok:
        case NumStatus::malformed: break;
    }
    return "";
}

// ---- decoding --------------------------------------------------------------------------

// Maps a position in the decoded text back to a source offset. Empty (the fast path) means the
// decoded text is the source itself, starting at `base_`. Otherwise each segment is either a
// run copied verbatim (a position inside it maps linearly) or the expansion of one piece of
// markup (every position in it maps to the markup's first byte).
class PosMap {
public:
    explicit PosMap(Offset base) : base_(base) {}

    [[nodiscard]] Offset at(std::size_t pos) const {
        if (segs_.empty()) return base_ + static_cast<Offset>(pos);
        const Seg& s = find(pos);
        return s.linear ? s.src + static_cast<Offset>(pos - s.pos) : s.src;
    }

    /// One past the source bytes that produced the decoded byte at `last`.
    [[nodiscard]] Offset end_at(std::size_t last) const {
        if (segs_.empty()) return base_ + static_cast<Offset>(last) + 1;
        const Seg& s = find(last);
        return s.linear ? s.src + static_cast<Offset>(last - s.pos) + 1 : s.src_end;
    }

    void linear(std::size_t pos, Offset src) { segs_.push_back({pos, src, src, true}); }
    void markup(std::size_t pos, Offset src, Offset src_end) {
        segs_.push_back({pos, src, src_end, false});
    }

private:
    struct Seg {
        std::size_t pos;  // first decoded position of the segment
        Offset src;
        Offset src_end;   // markup only
        bool linear;
    };

    [[nodiscard]] const Seg& find(std::size_t pos) const {
        auto it = std::upper_bound(segs_.begin(), segs_.end(), pos,
                                   [](std::size_t p, const Seg& s) { return p < s.pos; });
        return it == segs_.begin() ? *it : *(it - 1);
    }

    Offset base_;
    std::vector<Seg> segs_;
};

void append_utf8(std::string& out, std::uint32_t cp) {
    const auto byte = [&](std::uint32_t b) { out.push_back(static_cast<char>(b)); };
    if (cp < 0x80) {
        byte(cp);
    } else if (cp < 0x800) {
        byte(0xC0 | (cp >> 6));
        byte(0x80 | (cp & 0x3F));
    } else if (cp < 0x10000) {
        byte(0xE0 | (cp >> 12));
        byte(0x80 | ((cp >> 6) & 0x3F));
        byte(0x80 | (cp & 0x3F));
    } else {
        byte(0xF0 | (cp >> 18));
        byte(0x80 | ((cp >> 12) & 0x3F));
        byte(0x80 | ((cp >> 6) & 0x3F));
        byte(0x80 | (cp & 0x3F));
    }
}

// Decodes the reference starting at raw[i] == '&'; returns its length, or 0 when it is not a
// reference we know (libxml2 has already refused those in well-formed input, so this only
// keeps hostile ranges from going wrong: the '&' is then taken literally).
std::size_t decode_reference(std::string_view raw, std::size_t i, std::string& out) {
    constexpr std::size_t max_len = 12;  // "&#x10FFFF;" and a little slack
    const std::size_t semi = raw.substr(i, max_len).find(';');
    if (semi == std::string_view::npos) return 0;
    const std::string_view body = raw.substr(i + 1, semi - 1);
    static constexpr std::array<std::pair<std::string_view, char>, 5> named = {{
        {"amp", '&'}, {"lt", '<'}, {"gt", '>'}, {"quot", '"'}, {"apos", '\''}}};
    for (const auto& [name, c] : named) {
        if (body == name) {
            out.push_back(c);
            return semi + 1;
        }
    }
    if (body.size() < 2 || body[0] != '#') return 0;
    const bool hex = body[1] == 'x';
    const std::string_view digits = body.substr(hex ? 2 : 1);
    std::uint32_t cp = 0;
    const auto [ptr, ec] =
        std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
    if (digits.empty() || ec != std::errc{} || ptr != digits.data() + digits.size()) return 0;
    if (cp == 0 || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
    append_utf8(out, cp);
    return semi + 1;
}

// Position just past the first `close` at or after `from` (the end of the range if none).
std::size_t skip_past(std::string_view raw, std::size_t from, std::string_view close) {
    const std::size_t e = raw.find(close, from);
    return e == std::string_view::npos ? raw.size() : e + close.size();
}

// The slow path: the range holds references or markup. Comments, processing instructions and
// child elements' tags become one space each: they separate tokens, and the schema, not this
// parser, reports child elements in list content.
void decode(std::string_view raw, Offset base, std::string& out, PosMap& map) {
    out.reserve(raw.size());
    bool in_run = false;
    std::size_t i = 0;
    const auto src = [&](std::size_t k) { return base + static_cast<Offset>(k); };
    // The next '&' and '<' after the byte at i, found by memchr and kept
    // while they are ahead of i; `cached` may fall behind after a jump.
    std::size_t next_amp = 0, next_lt = 0;
    const auto next_of = [&](std::size_t& cached, char wanted) {
        if (cached <= i) {
            const void* hit = std::memchr(raw.data() + i + 1, wanted, raw.size() - i - 1);
            cached = hit == nullptr ? raw.size()
                                    : static_cast<std::size_t>(static_cast<const char*>(hit) - raw.data());
        }
        return cached;
    };
    while (i < raw.size()) {
        const char c = raw[i];
        if (c == '&') {
            const std::size_t pos = out.size();
            const std::size_t len = decode_reference(raw, i, out);
            if (len != 0) {
                map.markup(pos, src(i), src(i + len));
                in_run = false;
                i += len;
                continue;
            }
        } else if (c == '<') {
            const std::string_view rest = raw.substr(i);
            if (rest.starts_with("<![CDATA[")) {
                const std::size_t body = i + 9;
                const std::size_t close = raw.find("]]>", body);
                const std::size_t body_end = close == std::string_view::npos ? raw.size() : close;
                if (body_end > body) {
                    map.linear(out.size(), src(body));
                    out.append(raw.substr(body, body_end - body));
                }
                in_run = false;
                i = close == std::string_view::npos ? raw.size() : close + 3;
                continue;
            }
            std::size_t next = 0;
            if (rest.starts_with("<!--")) {
                next = skip_past(raw, i + 4, "-->");
            } else if (rest.starts_with("<?")) {
                next = skip_past(raw, i + 2, "?>");
            } else {
                // A child element's tag: its attribute values may hold '>'.
                char quote = 0;
                next = i + 1;
                while (next < raw.size()) {
                    const char d = raw[next++];
                    if (quote != 0) {
                        if (d == quote) quote = 0;
                    } else if (d == '"' || d == '\'') {
                        quote = d;
                    } else if (d == '>') {
                        break;
                    }
                }
            }
            map.markup(out.size(), src(i), src(next));
            out.push_back(' ');
            in_run = false;
            i = next;
            continue;
        }
        if (!in_run) {
            map.linear(out.size(), src(i));
            in_run = true;
        }
        // Plain text up to the next '&' or '<' is copied at once: byte by
        // byte, this loop was the most of what a large text cost.
        const std::size_t stop = std::min(next_of(next_amp, '&'), next_of(next_lt, '<'));
        out.append(raw.substr(i, stop - i));
        i = stop;
    }
}

// ---- tokens ----------------------------------------------------------------------------

enum class Tok : std::uint8_t { end, open, close, string, bad_string, word };

// Positions are in the decoded text. A string spans its quotes.
struct Token {
    Tok kind = Tok::end;
    std::size_t begin = 0;
    std::size_t end = 0;
};

class Lexer {
public:
    explicit Lexer(std::string_view s) : s_(s) {}

    Token next() {
        const std::size_t n = s_.size();
        while (pos_ < n && is_space(s_[pos_])) ++pos_;
        const std::size_t b = pos_;
        if (b >= n) return {Tok::end, n, n};
        switch (s_[b]) {
            case '[': ++pos_; return {Tok::open, b, pos_};
            case ']': ++pos_; return {Tok::close, b, pos_};
            case '"': {
                const void* q = std::memchr(s_.data() + b + 1, '"', n - b - 1);
                if (q == nullptr) {
                    pos_ = n;
                    return {Tok::bad_string, b, n};
                }
                pos_ = static_cast<std::size_t>(static_cast<const char*>(q) - s_.data()) + 1;
                return {Tok::string, b, pos_};
            }
            default: break;
        }
        while (pos_ < n) {
            const char c = s_[pos_];
            if (is_space(c) || c == '[' || c == ']' || c == '"') break;
            ++pos_;
        }
        return {Tok::word, b, pos_};
    }

    [[nodiscard]] std::size_t pos() const { return pos_; }
    void seek(std::size_t p) { pos_ = p; }

private:
    std::string_view s_;
    std::size_t pos_ = 0;
};

// ---- modifiers ---------------------------------------------------------------------------

bool is_modifier_word(std::string_view w) {
    if (w == "*") return true;
    if (w.empty()) return false;
    return std::all_of(w.begin(), w.end(), is_letter);
}

// The letter modifiers, in the order suggestions are tried.
constexpr std::array<std::string_view, 11> known_words = {"l",  "b", "t", "d",  "f", "fl",
                                                          "ea", "r", "c", "es", "v"};

bool one_edit_apart(std::string_view a, std::string_view b) {
    if (a.size() < b.size()) std::swap(a, b);
    if (a.size() - b.size() > 1) return false;
    std::size_t i = 0;
    while (i < b.size() && a[i] == b[i]) ++i;
    if (a.size() == b.size()) return a.substr(i + 1) == b.substr(i + 1);
    return a.substr(i + 1) == b.substr(i);
}

// Every single letter is one edit from every other, so one-letter words only get a suggestion
// for a case slip ('B' for 'b'); otherwise any other letter would "suggest" 'l'.
std::string suggestion(std::string_view w) {
    for (std::string_view k : known_words) {
        if (equals_ci(w, k)) return fmt::format("; did you mean '{}'?", k);
    }
    if (w.size() >= 2) {
        for (std::string_view k : known_words) {
            if (one_edit_apart(w, k)) return fmt::format("; did you mean '{}'?", k);
        }
    }
    return {};
}

const char* curve_word(Curve c) {
    switch (c) {
        case Curve::linear: return "l";
        case Curve::tcb: return "t";
        case Curve::hermite: return "b";
        case Curve::discrete: return "d";
        case Curve::follow: return "f";
        case Curve::follow_linear: return "fl";
        case Curve::unset: break;
    }
    return "";
}

struct WordInfo {
    std::string_view word;
    ModKind kind;
    Curve curve;  // unset: not a curve-choosing modifier
};

// The modifiers written as plain words. `es` and `v` take parameters and are handled apart.
constexpr std::array<WordInfo, 10> plain_words = {{
    {"l", ModKind::linear, Curve::linear},
    {"b", ModKind::hermite, Curve::hermite},
    {"t", ModKind::tcb, Curve::tcb},
    {"d", ModKind::discrete, Curve::discrete},
    {"f", ModKind::follow, Curve::follow},
    {"fl", ModKind::follow_linear, Curve::follow_linear},
    {"ea", ModKind::ease, Curve::unset},
    {"*", ModKind::hold, Curve::unset},
    {"r", ModKind::relative, Curve::unset},
    {"c", ModKind::constant, Curve::unset},
}};

const WordInfo* find_plain(std::string_view w) {
    for (const WordInfo& info : plain_words) {
        if (info.word == w) return &info;
    }
    return nullptr;
}

// ---- the parser proper -------------------------------------------------------------------

// How an item ended. `failed` means a problem was recorded and the rest of the item has
// already been skipped; `eof` and `bad_string` mean the item never ended, which stops the
// element.
enum class Status : std::uint8_t { ok, failed, eof, bad_string };

// True when `m` is not the empty Modifiers.
bool has_any(const Modifiers& m) {
    return m.token_count != 0 || m.curve != Curve::unset || m.ease || m.hold || m.relative || m.spins ||
           m.axis || m.tension != 0 || m.continuity != 0 || m.bias != 0;
}

class Run {
public:
    Run(const diag::SourcePtr& source, diag::DiagnosticSink& sink, const std::string& path,
        std::string_view text, const PosMap& map)
        : source_(source), sink_(sink), path_(path), text_(text), map_(map), lex_(text) {}

    /// Appends the keys of the range to `out`, through `scratch` (see the definition).
    void keys(Interpolator& out, Interpolator& scratch);
    /// Appends the timeline entries to `out`, through `scratch` (see the definition).
    void timeline(Timeline& out, Timeline& scratch);
    void modifiers(Modifiers& out);

private:
    struct Pending {
        Code code;
        Offset at;
        std::vector<std::string> args;
    };

    Token next() {
        Token t = lex_.next();
        if (t.kind == Tok::open) {
            ++depth_;
        } else if (t.kind == Tok::close && depth_ > 0) {
            --depth_;
        } else if (t.kind == Tok::bad_string) {
            bad_at_ = t.begin;
        }
        last_end_ = t.end;
        return t;
    }
    Token peek() {
        const std::size_t p = lex_.pos();
        Token t = lex_.next();
        lex_.seek(p);
        return t;
    }

    [[nodiscard]] std::string_view text(const Token& t) const {
        return text_.substr(t.begin, t.end - t.begin);
    }
    [[nodiscard]] Offset at(std::size_t pos) const { return map_.at(pos); }

    void report(Code code, std::size_t pos, std::vector<std::string> args) {
        sink_.report(code, diag::Location::at(source_, at(pos)), std::move(args), path_);
    }
    // Problems inside an item wait for its end: if the item turns out not to end at all, only
    // that is reported, since everything read inside it is suspect.
    void defer(Code code, std::size_t pos, std::vector<std::string> args) {
        pending_.push_back({code, at(pos), std::move(args)});
    }
    void syntax(std::size_t pos, std::string message) {
        defer(Code::ITEM_SYNTAX, pos, {std::move(message)});
    }
    void flush() {
        for (Pending& p : pending_) {
            sink_.report(p.code, diag::Location::at(source_, p.at), std::move(p.args), path_);
        }
        pending_.clear();
    }

    // Reports how an item that opened at `open` ended; false when the element must stop.
    bool finish(Status s, std::size_t open) {
        switch (s) {
            case Status::ok:
            case Status::failed: flush(); return true;
            case Status::eof:
                pending_.clear();
                report(Code::ITEM_SYNTAX, open, {"unterminated '['"});
                return false;
            case Status::bad_string:
                pending_.clear();
                report(Code::ITEM_SYNTAX, bad_at_, {"unterminated string"});
                return false;
        }
        return false;
    }

    // Consumes the rest of the current item, down to bracket depth `base_depth_`.
    Status skip_rest() {
        while (depth_ > base_depth_) {
            const Token t = next();
            if (t.kind == Tok::end) return Status::eof;
            if (t.kind == Tok::bad_string) return Status::bad_string;
        }
        return Status::failed;
    }

    bool number_or_report(const Token& t, Lexed& out) {
        out = lex_number(text(t));
        if (out.status == NumStatus::ok) return true;
        defer(Code::NUMBER_INVALID, t.begin, {std::string(text(t)), reason(out.status)});
        return false;
    }

    bool add_token(Modifiers& m, ModKind kind, std::size_t pos) {
        if (m.token_count == Modifiers::max_tokens) {
            syntax(pos, fmt::format("too many modifiers (at most {})", Modifiers::max_tokens));
            return false;
        }
        m.tokens[m.token_count++] = {kind, at(pos)};
        return true;
    }

    // The first curve wins; a different second one is a conflict, the same one is harmless.
    bool set_curve(Modifiers& m, Curve c, std::string_view word, std::size_t pos) {
        if (m.curve == Curve::unset || m.curve == c) {
            m.curve = c;
            return true;
        }
        defer(Code::MODIFIER_CONFLICT, pos, {curve_word(m.curve), std::string(word)});
        return false;
    }

    // For a '[' just consumed after the payload `what` ("values", "tick").
    std::string misplaced_group(std::string_view what) {
        const Token name = peek();
        if (name.kind == Tok::word && is_modifier_word(text(name))) {
            return fmt::format("modifier '{}' must come before the {}", text(name), what);
        }
        return "unexpected '[' inside an item";
    }

    bool apply_word(Modifiers& m, std::string_view w, std::size_t pos);
    Status group(Modifiers& m, std::size_t open);
    Status key_item(std::vector<double>& numbers, Key& key, KeyExtra& extra);
    void read_keys(Interpolator& out, Interpolator*& dst);
    void read_timeline(Timeline& out);
    void keep_extra(Interpolator& out, Key& key);
    Status tick_item(TimelineEntry& e, Modifiers& m, std::size_t open, bool& have_tick);
    bool read_tick(const Token& t, std::int64_t& tick);
    void axis_words(Modifiers& m, const Token& v_word);
    [[nodiscard]] bool whole_list_bracketed() const;

    const diag::SourcePtr& source_;
    diag::DiagnosticSink& sink_;
    const std::string& path_;
    std::string_view text_;
    const PosMap& map_;
    Lexer lex_;
    int depth_ = 0;
    int base_depth_ = 0;
    std::size_t last_end_ = 0;
    std::size_t bad_at_ = 0;
    std::vector<Pending> pending_;
    KeyExtra extra_;  // the current key's modifiers and string; default between keys
};

// Most keys have neither modifiers nor a string: only those that do get an entry.
void Run::keep_extra(Interpolator& out, Key& key) {
    if (!key.has_text && !has_any(extra_.modifiers)) return;
    key.extra = static_cast<std::uint32_t>(out.key_extras.size());
    out.key_extras.push_back(std::move(extra_));
    extra_ = KeyExtra{};
}

bool Run::apply_word(Modifiers& m, std::string_view w, std::size_t pos) {
    const WordInfo* info = find_plain(w);
    if (info == nullptr) {
        if (w == "es") {
            syntax(pos, "'es' takes its count in brackets: [es N]");
        } else if (w == "v") {
            syntax(pos, "'v' takes its axis in brackets here: [v x y z]");
        } else {
            defer(Code::MODIFIER_UNKNOWN, pos, {std::string(w), suggestion(w)});
        }
        return false;
    }
    if (!add_token(m, info->kind, pos)) return false;
    if (info->curve != Curve::unset) {
        set_curve(m, info->curve, w, pos);
    } else if (info->kind == ModKind::ease) {
        m.ease = true;
    } else if (info->kind == ModKind::hold) {
        m.hold = true;
    } else if (info->kind == ModKind::relative) {
        m.relative = true;
    }
    return true;
}

// A nested group `[name values...]`; the '[' at `open` has been consumed.
Status Run::group(Modifiers& m, std::size_t open) {
    const Token name = next();
    if (name.kind == Tok::end) return Status::eof;
    if (name.kind == Tok::bad_string) return Status::bad_string;
    const std::string_view w = text(name);
    if (name.kind != Tok::word || !is_modifier_word(w)) {
        syntax(open, "expected a modifier name after '['");
        return skip_rest();
    }
    const WordInfo* plain = find_plain(w);
    if (plain == nullptr && w != "es" && w != "v") {
        defer(Code::MODIFIER_UNKNOWN, name.begin, {std::string(w), suggestion(w)});
        return skip_rest();
    }

    std::array<double, 3> values{};
    std::size_t count = 0;
    bool all_integral = true;
    Token first_value;
    for (;;) {
        const Token t = next();
        if (t.kind == Tok::end) return Status::eof;
        if (t.kind == Tok::bad_string) return Status::bad_string;
        if (t.kind == Tok::close) break;
        if (t.kind == Tok::word && looks_numeric(text(t))) {
            Lexed v;
            if (!number_or_report(t, v)) return skip_rest();
            if (count == 0) first_value = t;
            if (count < values.size()) values[count] = v.value;
            all_integral = all_integral && v.integral;
            ++count;
            continue;
        }
        const std::string found = t.kind == Tok::string ? std::string("a string")
                                  : t.kind == Tok::word ? fmt::format("'{}'", text(t))
                                                        : std::string("'['");
        syntax(t.begin, fmt::format("expected a number in '[{} ...]', not {}", w, found));
        return skip_rest();
    }

    if (w == "es") {
        if (count != 1) {
            syntax(open, fmt::format("'[es N]' takes exactly one integer, found {}", count));
            return skip_rest();
        }
        const double n = values[0];
        if (!all_integral || n < std::numeric_limits<std::int32_t>::min() ||
            n > std::numeric_limits<std::int32_t>::max()) {
            syntax(first_value.begin,
                   fmt::format("'[es N]' needs an integer, not '{}'", text(first_value)));
            return skip_rest();
        }
        if (m.spins) {
            syntax(open, "'[es N]' given twice");
            return skip_rest();
        }
        if (!add_token(m, ModKind::spins, open)) return skip_rest();
        m.spins = static_cast<std::int32_t>(n);
        return Status::ok;
    }
    if (w == "v") {
        if (count != 3) {
            syntax(open, fmt::format("'[v x y z]' takes exactly 3 values, found {}", count));
            return skip_rest();
        }
        if (m.axis) {
            syntax(open, "'[v x y z]' given twice");
            return skip_rest();
        }
        if (!add_token(m, ModKind::axis, open)) return skip_rest();
        m.axis = Vec3{values[0], values[1], values[2]};
        return Status::ok;
    }
    if (w == "t") {
        if (count > 3) {
            syntax(open, fmt::format("'[t T C B]' takes at most 3 values, found {}", count));
            return skip_rest();
        }
        if (!add_token(m, ModKind::tcb, open)) return skip_rest();
        if (set_curve(m, Curve::tcb, w, open)) {
            m.tension = values[0];
            m.continuity = values[1];
            m.bias = values[2];
        }
        return Status::ok;
    }
    if (count != 0) {
        syntax(open, fmt::format("'[{}]' takes no values", w));
        return skip_rest();
    }
    return apply_word(m, w, open) ? Status::ok : skip_rest();
}

// A bracketed key; the '[' has been consumed.
Status Run::key_item(std::vector<double>& numbers, Key& key, KeyExtra& extra) {
    Modifiers& m = extra.modifiers;
    bool payload = false;
    for (;;) {
        const Token t = next();
        switch (t.kind) {
            case Tok::end: return Status::eof;
            case Tok::bad_string: return Status::bad_string;
            case Tok::close: return Status::ok;
            case Tok::open: {
                if (payload) {
                    syntax(t.begin, misplaced_group("values"));
                    return skip_rest();
                }
                const Status s = group(m, t.begin);
                if (s != Status::ok) return s;
                break;
            }
            case Tok::string:
            case Tok::word: {
                const std::string_view w = text(t);
                if (t.kind == Tok::word && looks_numeric(w)) {
                    Lexed v;
                    if (!number_or_report(t, v)) return skip_rest();
                    if (key.count == std::numeric_limits<std::uint16_t>::max()) {
                        syntax(t.begin, fmt::format("too many numbers in one item (at most {})",
                                                    std::numeric_limits<std::uint16_t>::max()));
                        return skip_rest();
                    }
                    numbers.push_back(v.value);
                    ++key.count;
                    payload = true;
                    break;
                }
                if (t.kind == Tok::word && is_modifier_word(w)) {
                    if (payload) {
                        syntax(t.begin,
                               fmt::format("modifier '{}' must come before the values", w));
                        return skip_rest();
                    }
                    if (!apply_word(m, w, t.begin)) return skip_rest();
                    break;
                }
                if (key.has_text) {
                    syntax(t.begin, "an item holds at most one string");
                    return skip_rest();
                }
                key.has_text = true;
                if (t.kind == Tok::string) {
                    extra.text.assign(w.substr(1, w.size() - 2));
                    extra.text_at = at(t.begin + 1);
                } else {
                    extra.text.assign(w);
                    extra.text_at = at(t.begin);
                }
                payload = true;
                break;
            }
        }
    }
}

// Reads a tick token; false (after reporting) when it is not a number at all. A number that is
// not an integer is reported but still yields its truncated value, so that the entry keeps its
// place and the checker's order and count rules do not fire on its account.
bool Run::read_tick(const Token& t, std::int64_t& tick) {
    Lexed v;
    if (!number_or_report(t, v)) return false;
    if (!v.integral) {
        defer(Code::TICK_NOT_INTEGER, t.begin, {std::string(text(t))});
        constexpr double limit = 9.2e18;  // inside the int64 range
        tick = static_cast<std::int64_t>(std::clamp(std::trunc(v.value), -limit, limit));
        return true;
    }
    const auto i = lex_integer(text(t));
    if (!i) {
        defer(Code::NUMBER_INVALID, t.begin, {std::string(text(t)), " (out of range)"});
        return false;
    }
    tick = *i;
    return true;
}

// A bracketed timeline entry; the '[' has been consumed.
Status Run::tick_item(TimelineEntry& e, Modifiers& m, std::size_t open, bool& have_tick) {
    for (;;) {
        const Token t = next();
        switch (t.kind) {
            case Tok::end: return Status::eof;
            case Tok::bad_string: return Status::bad_string;
            case Tok::close:
                if (!have_tick) {
                    syntax(open, "timeline entry has no tick");
                    return Status::failed;
                }
                return Status::ok;
            case Tok::open: {
                if (have_tick) {
                    syntax(t.begin, misplaced_group("tick"));
                    return skip_rest();
                }
                const Status s = group(m, t.begin);
                if (s != Status::ok) return s;
                break;
            }
            case Tok::string:
                syntax(t.begin, "expected a tick, not a string");
                return skip_rest();
            case Tok::word: {
                const std::string_view w = text(t);
                if (looks_numeric(w)) {
                    if (have_tick) {
                        syntax(t.begin, "timeline entry holds more than one tick");
                        return skip_rest();
                    }
                    if (!read_tick(t, e.tick)) return skip_rest();
                    have_tick = true;
                } else if (is_modifier_word(w)) {
                    if (have_tick) {
                        syntax(t.begin, fmt::format("modifier '{}' must come before the tick", w));
                        return skip_rest();
                    }
                    if (!apply_word(m, w, t.begin)) return skip_rest();
                } else {
                    syntax(t.begin, fmt::format("expected a tick, not '{}'", w));
                    return skip_rest();
                }
                break;
            }
        }
    }
}

// Moves what `from` holds to the end of `to` (empty, or `from`'s items would index the wrong
// numbers and extras), allocating each vector once, at its exact size.
void append_keys(Interpolator& to, Interpolator& from) {
    to.keys.insert(to.keys.end(), from.keys.begin(), from.keys.end());
    to.numbers.insert(to.numbers.end(), from.numbers.begin(), from.numbers.end());
    to.key_extras.insert(to.key_extras.end(), std::make_move_iterator(from.key_extras.begin()),
                         std::make_move_iterator(from.key_extras.end()));
}

void Run::keys(Interpolator& out, Interpolator& scratch) {
    // Items go to `scratch`, whose vectors the ItemParser keeps from element to element, until
    // a sample of them is read; then `out` is sized once from the sample's density (rather than
    // regrown, or the whole range pre-scanned: a range may hold tens of millions of items) and
    // the rest goes straight into it. Most elements end before the sample and are copied once
    // into vectors of their exact size. Growing `out` from empty took about twenty allocations
    // per element, with spare room left at the end: malloc was an eighth of lint's time on a
    // keyframes document (perf) and the spare room a quarter of the heap (massif).
    const bool direct = !out.keys.empty() || !out.numbers.empty() || !out.key_extras.empty();
    scratch.keys.clear();
    scratch.numbers.clear();
    scratch.key_extras.clear();
    Interpolator* dst = direct ? &out : &scratch;
    read_keys(out, dst);
    if (dst != &out) append_keys(out, *dst);
}

void Run::read_keys(Interpolator& out, Interpolator*& dst) {
    const std::size_t keys_at = out.keys.size();
    const std::size_t numbers_at = out.numbers.size();
    const std::size_t extras_at = out.key_extras.size();
    constexpr std::size_t sample = 64;
    const auto extrapolate = [&](std::size_t have, std::size_t done) {
        return have + have * (text_.size() - done) / done + have / 8 + 1;
    };

    for (;;) {
        const Token t = next();
        if (t.kind == Tok::end) return;
        if (t.kind == Tok::close) {
            report(Code::ITEM_SYNTAX, t.begin, {"unexpected ']'"});
            continue;
        }
        if (t.kind == Tok::bad_string) {
            report(Code::ITEM_SYNTAX, t.begin, {"unterminated string"});
            return;
        }
        if (dst->keys.size() - keys_at == sample && t.begin > 0) {
            out.keys.reserve(keys_at + extrapolate(sample, t.begin));
            out.numbers.reserve(numbers_at + extrapolate(dst->numbers.size() - numbers_at, t.begin));
            out.key_extras.reserve(extras_at + extrapolate(dst->key_extras.size() - extras_at, t.begin));
            if (dst != &out) {
                append_keys(out, *dst);
                dst = &out;
            }
        }
        Key& key = dst->keys.emplace_back();
        key.at = at(t.begin);
        key.first = static_cast<std::uint32_t>(dst->numbers.size());
        if (t.kind == Tok::open) {
            const Status s = key_item(dst->numbers, key, extra_);
            if (!finish(s, t.begin)) {
                dst->numbers.resize(key.first);
                dst->keys.pop_back();
                extra_ = KeyExtra{};
                return;
            }
            key.refused = s == Status::failed;
            key.end = map_.end_at(last_end_ - 1);
            keep_extra(*dst, key);
            continue;
        }
        key.end = map_.end_at(t.end - 1);
        const std::string_view w = text(t);
        if (t.kind == Tok::string) {
            key.has_text = true;
            extra_.text.assign(w.substr(1, w.size() - 2));
            extra_.text_at = at(t.begin + 1);
        } else if (looks_numeric(w)) {
            const Lexed v = lex_number(w);
            if (v.status == NumStatus::ok) {
                dst->numbers.push_back(v.value);
                key.count = 1;
            } else {
                report(Code::NUMBER_INVALID, t.begin, {std::string(w), reason(v.status)});
                key.refused = true;
            }
        } else if (w == "*") {
            extra_.modifiers.hold = true;
            extra_.modifiers.tokens[0] = {ModKind::hold, key.at};
            extra_.modifiers.token_count = 1;
        } else {
            key.has_text = true;
            extra_.text.assign(w);
            extra_.text_at = key.at;
        }
        keep_extra(*dst, key);
    }
}

void Run::timeline(Timeline& out, Timeline& scratch) {
    // As for keys: entries go to `scratch`, then once into vectors of their exact size.
    const bool direct = !out.entries.empty() || !out.entry_modifiers.empty();
    scratch.entries.clear();
    scratch.entry_modifiers.clear();
    Timeline& dst = direct ? out : scratch;
    read_timeline(dst);
    if (&dst != &out) {
        out.entries.assign(dst.entries.begin(), dst.entries.end());
        out.entry_modifiers.assign(dst.entry_modifiers.begin(), dst.entry_modifiers.end());
    }
}

void Run::read_timeline(Timeline& out) {
    for (;;) {
        const Token t = next();
        switch (t.kind) {
            case Tok::end: return;
            case Tok::close: report(Code::ITEM_SYNTAX, t.begin, {"unexpected ']'"}); break;
            case Tok::bad_string:
                report(Code::ITEM_SYNTAX, t.begin, {"unterminated string"});
                return;
            case Tok::string:
                report(Code::ITEM_SYNTAX, t.begin, {"expected a tick, not a string"});
                break;
            case Tok::word: {
                const std::string_view w = text(t);
                if (!looks_numeric(w)) {
                    report(Code::ITEM_SYNTAX, t.begin,
                           {fmt::format("expected a tick, not '{}'", w)});
                    break;
                }
                TimelineEntry e;
                e.at = at(t.begin);
                const bool ok = read_tick(t, e.tick);
                flush();
                if (ok) out.entries.push_back(e);
                break;
            }
            case Tok::open: {
                TimelineEntry e;
                e.at = at(t.begin);
                bool have_tick = false;
                Modifiers& m = extra_.modifiers;
                const Status s = tick_item(e, m, t.begin, have_tick);
                if (!finish(s, t.begin)) return;
                if (have_tick) {
                    if (has_any(m)) {
                        e.extra = static_cast<std::uint32_t>(out.entry_modifiers.size());
                        out.entry_modifiers.push_back(m);
                    }
                    out.entries.push_back(e);
                }
                m = Modifiers{};
                break;
            }
        }
    }
}

// True when the whole value is enclosed in one pair of brackets that is a list ("[b [ea]]",
// "[]"), not itself a group: a group's content is a name followed only by numbers ("[v 0 1 0]",
// "[t 0.5 0 0]", "[ea]"), and reading it as a list would leave its numbers outside any group.
bool Run::whole_list_bracketed() const {
    Lexer l(text_);
    l.seek(lex_.pos());
    if (l.next().kind != Tok::open) return false;
    int depth = 1;
    bool group_form = true;
    bool first = true;
    for (;;) {
        const Token t = l.next();
        if (t.kind == Tok::end || t.kind == Tok::bad_string) return false;  // group() reports
        if (t.kind == Tok::close && --depth == 0) break;
        if (depth == 1 && t.kind != Tok::close) {
            const bool word = t.kind == Tok::word;
            const std::string_view w = text_.substr(t.begin, t.end - t.begin);
            group_form = group_form && word && (first ? is_modifier_word(w) : looks_numeric(w));
            first = false;
        }
        if (t.kind == Tok::open) ++depth;
    }
    if (first) group_form = false;  // "[]": an empty list
    return !group_form && l.next().kind == Tok::end;
}

void Run::modifiers(Modifiers& m) {
    if (whole_list_bracketed()) {
        next();
        base_depth_ = 1;
    }
    for (;;) {
        const Token t = next();
        switch (t.kind) {
            case Tok::end: return;
            case Tok::close:
                if (base_depth_ == 1 && depth_ == 0) {
                    base_depth_ = 0;
                } else {
                    report(Code::ITEM_SYNTAX, t.begin, {"unexpected ']'"});
                }
                break;
            case Tok::bad_string:
                report(Code::ITEM_SYNTAX, t.begin, {"unterminated string"});
                return;
            case Tok::string:
                report(Code::ITEM_SYNTAX, t.begin, {"unexpected string in a modifier list"});
                break;
            case Tok::open:
                if (!finish(group(m, t.begin), t.begin)) return;
                break;
            case Tok::word: {
                const std::string_view w = text(t);
                if (w == "v") {
                    axis_words(m, t);
                } else if (looks_numeric(w)) {
                    syntax(t.begin, fmt::format("unexpected number '{}'; parameters go inside "
                                                "the modifier's brackets, as in [t 0.5 0 0]",
                                                w));
                } else if (is_modifier_word(w)) {
                    apply_word(m, w, t.begin);
                } else {
                    syntax(t.begin, fmt::format("expected a modifier, not '{}'", w));
                }
                flush();
                break;
            }
        }
    }
}

// `v x y z` written without brackets, which a Modifiers attribute allows.
void Run::axis_words(Modifiers& m, const Token& v_word) {
    std::array<double, 3> v{};
    std::size_t n = 0;
    while (n < v.size()) {
        const Token p = peek();
        if (p.kind != Tok::word || !looks_numeric(text(p))) break;
        next();
        Lexed x;
        if (!number_or_report(p, x)) return;
        v[n++] = x.value;
    }
    if (n < v.size()) {
        syntax(v_word.begin, "'v' takes exactly 3 numbers: v x y z");
    } else if (m.axis) {
        syntax(v_word.begin, "'v' given twice");
    } else if (add_token(m, ModKind::axis, v_word.begin)) {
        m.axis = Vec3{v[0], v[1], v[2]};
    }
}

template <class F>
void with_text(const diag::SourcePtr& source, Offset begin, Offset end, F&& parse) {
    const std::string_view all = source->text();
    end = std::min<Offset>(end, static_cast<Offset>(all.size()));
    begin = std::min(begin, end);
    const std::string_view raw = all.substr(begin, end - begin);
    PosMap map(begin);
    // Nearly every range is plain text: tokenize it in place, with no copy and no map.
    if (std::memchr(raw.data(), '&', raw.size()) == nullptr &&
        std::memchr(raw.data(), '<', raw.size()) == nullptr) {
        parse(raw, map);
        return;
    }
    std::string decoded;
    decode(raw, begin, decoded, map);
    parse(std::string_view(decoded), map);
}

}  // namespace

ItemParser::ItemParser(const diag::SourcePtr& source, diag::DiagnosticSink& sink)
    : source_(source), sink_(sink) {}

void ItemParser::timeline(Offset begin, Offset end, const std::string& path, Timeline& out) {
    with_text(source_, begin, end, [&](std::string_view text, const PosMap& map) {
        Run(source_, sink_, path, text, map).timeline(out, timeline_scratch_);
    });
}

void ItemParser::keys(Offset begin, Offset end, const std::string& path, Interpolator& out) {
    with_text(source_, begin, end, [&](std::string_view text, const PosMap& map) {
        Run(source_, sink_, path, text, map).keys(out, keys_scratch_);
    });
}

void ItemParser::modifiers(Offset begin, Offset end, const std::string& path, Modifiers& out) {
    out = Modifiers{};
    with_text(source_, begin, end, [&](std::string_view text, const PosMap& map) {
        Run(source_, sink_, path, text, map).modifiers(out);
    });
}

std::optional<double> parse_number(std::string_view text) {
    const Lexed v = lex_number(text);
    if (v.status != NumStatus::ok) return std::nullopt;
    return v.value;
}

std::optional<std::int64_t> parse_integer(std::string_view text) { return lex_integer(text); }

bool parse_number_list(std::string_view text, std::vector<double>& out) {
    out.clear();
    const auto trim = [](std::string_view s) {
        while (!s.empty() && is_space(s.front())) s.remove_prefix(1);
        while (!s.empty() && is_space(s.back())) s.remove_suffix(1);
        return s;
    };
    text = trim(text);
    if (!text.empty() && text.front() == '[') {
        if (text.back() != ']') return false;
        text = trim(text.substr(1, text.size() - 2));
    }
    while (!text.empty()) {
        std::size_t n = 0;
        while (n < text.size() && !is_space(text[n])) ++n;
        const auto v = parse_number(text.substr(0, n));
        if (!v) return false;
        out.push_back(*v);
        text = trim(text.substr(n));
    }
    return true;
}

}  // namespace hsfanim::model
