// The item parser: keyframe items, timeline entries and modifier lists
// (DECISIONS.md §3, hoops-mvo-reference.md §4 and §5).
//
// Input is a byte range of the raw source: the content between a start tag
// and its end tag, or the inside of an attribute's quotes. XML character and
// entity references (&amp; &#x20; ...), comments, processing instructions and
// CDATA sections inside that range are decoded here, so every token keeps
// its exact source offset and diagnostics point at the bad token itself.
//
// Grammar (whitespace separates tokens; brackets nest):
//
//   items     := item*
//   item      := '[' modifier* payload* ']'     bracketed:  [b 1 2 3]  [[es 2] l 0 0 0 1]
//              | '"' text '"'                   quoted:     "SPATH:MODEL/a"
//              | word                           bare:       90   *   SPATH:MODEL/a
//   modifier  := letters                        l b d f fl ea t r c *
//              | '[' letters number* ']'        [ea] [es 2] [t 0.5 0 0] [v 0 1 0]
//   payload   := number | '"' text '"' | word   (a word is any other token)
//   number    := [+-]? (digits ['.' digits*] | '.' digits) ([eE] [+-]? digits)?
//
// Inside brackets, tokens made only of letters, or '*', are modifiers and
// must come before the payload. A bare item that is a number is a one-number
// key; a bare '*' is a hold key; any other bare word is a string key. Numbers
// are read with std::from_chars (locale-independent); NaN, infinities and
// values beyond the float range are refused.
//
// Diagnostics: ITEM_SYNTAX (unbalanced brackets or quotes, modifiers after
// values, a parameterised modifier with the wrong parameter count),
// MODIFIER_UNKNOWN, NUMBER_INVALID, TICK_NOT_INTEGER, MODIFIER_CONFLICT.
// Checks that depend on the interpolator (arity, applicability) are the
// checker's, not the parser's.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/diag/sink.h"
#include "hsfanim/model/document.h"

namespace hsfanim::model {

class ItemParser {
public:
    /// `source` and `sink` must outlive the parser.
    ItemParser(const diag::SourcePtr& source, diag::DiagnosticSink& sink);

    /// Parses a Timeline's content [begin, end) into `out.entries`, appending
    /// (vectors that were empty end at their exact size). Every
    /// entry is an integer tick, bare (10) or bracketed with modifiers ([d 10]).
    void timeline(Offset begin, Offset end, const std::string& path, Timeline& out);

    /// Parses an interpolator's content [begin, end) into `out.keys`,
    /// `out.numbers` and `out.key_extras`, appending (vectors that were empty
    /// end at their exact size when the range holds few items).
    void keys(Offset begin, Offset end, const std::string& path, Interpolator& out);

    /// Parses a Modifiers attribute value [begin, end): a list of modifiers,
    /// optionally enclosed in one pair of brackets ("b", "[ea] l", "[v 0 1 0]").
    void modifiers(Offset begin, Offset end, const std::string& path, Modifiers& out);

private:
    const diag::SourcePtr& source_;
    diag::DiagnosticSink& sink_;
    // Where items are collected before they are copied, at their exact count,
    // into the element's vectors; kept from call to call for their storage.
    Interpolator keys_scratch_;
    Timeline timeline_scratch_;
};

/// Parses one number in the grammar above; nullopt when malformed, not
/// finite, or beyond the float range. Surrounding whitespace is not allowed.
[[nodiscard]] std::optional<double> parse_number(std::string_view text);

/// Parses an optionally signed decimal integer ("+7", "007", "-3").
[[nodiscard]] std::optional<std::int64_t> parse_integer(std::string_view text);

/// Parses whitespace-separated numbers, optionally enclosed in one pair of
/// brackets ("1 2 3", "[1 2 3]"). Returns false, leaving `out` unspecified,
/// on any malformed token. Used for attribute values such as Pivot.
[[nodiscard]] bool parse_number_list(std::string_view text, std::vector<double>& out);

}  // namespace hsfanim::model
