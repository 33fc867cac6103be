// The HOOPS XML dialect: what HOOPS/MVO's own writer produces and its own
// tokenizer reads (hoops-mvo-reference.md §1, §9.2). It is not XML: values
// may be unquoted (`Loop = 0`), spaces surround '=', references are not
// decoded, end tags are not name-checked. This tokenizer reads it into a
// plain tree with a source position on every token, without libxml2.
//
// What it accepts, as HOOPS does:
//   - attributes `name = value`, spaces around '=' optional; a quoted value
//     runs to the next '"' verbatim (no references, no escapes, single
//     quotes are ordinary characters); an unquoted one to a space, '>' or '/';
//   - a tag name runs from '<' to a space, '/' or '>'; `<X .../>`;
//   - `<?...>` and `<!...>` are skipped to the '>' that balances their '<';
//     the text of a comment `<!--...-->` between elements is kept;
//   - any end tag closes the innermost open element (its name is kept);
//   - an element holds child elements or list items: "quoted" (quotes kept),
//     [bracketed] (nested brackets, brackets kept) or bare tokens (ending at
//     a space, tab, LF or '<'; a CR is dropped).
// What it refuses with HOOPS_SYNTAX and a position (HOOPS would misread it,
// or hang, or it is ambiguous): unterminated tags, quotes, brackets and
// declarations; a comment that HOOPS ends early at a '>'; a tab or line
// break after a tag name, an attribute name or inside an unquoted value that
// goes on after it; text between elements; items and child elements in one
// element; a stray end tag; end of input inside an element; names XML
// cannot hold; control characters; bytes HOOPS skips in list content.
// Limits: LIMIT_DEPTH above max_depth open elements, LIMIT_TOKENS above
// max_tokens elements + attributes + items + comments. It stops at the first error.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "hsfanim/diag/sink.h"

namespace hsfanim::hoops {

struct Attribute {
    std::string name;
    std::string value;
    diag::Offset name_at = 0;
    diag::Offset value_at = 0;  // first byte of the value (after an opening quote)
    bool quoted = false;
};

/// A comment between elements: its text, between `<!--` and `-->`, placed
/// before the child (or root) of index `before` (the number of children,
/// or roots, for one after the last).
struct Comment {
    std::string text;
    diag::Offset at = 0;  // the '<'
    std::size_t before = 0;
};

/// One list item as written, quotes and brackets included.
struct Item {
    std::string text;
    diag::Offset at = 0;
};

struct Element {
    std::string name;
    diag::Offset at = 0;  // the '<'
    std::vector<Attribute> attributes;
    std::vector<Item> items;        // list content, or
    std::vector<Element> children;  // child elements (never both)
    std::vector<Comment> comments;  // between the children, in order
    bool self_closing = false;
    std::string end_name;  // the name in its end tag, as written (HOOPS checks none)
    diag::Offset end_at = 0;

    /// The last attribute named `name` (HOOPS keeps the last), or nullptr.
    [[nodiscard]] const Attribute* attribute(std::string_view name) const;
    [[nodiscard]] Attribute* attribute(std::string_view name);
};

struct DialectDocument {
    diag::SourcePtr source;
    std::vector<Element> roots;  // top-level elements, in order (normally one)
    std::vector<Comment> comments;  // around them, in order
};

struct DialectOptions {
    unsigned max_depth = 64;
    std::size_t max_tokens = std::size_t{1} << 22;
};

/// Reads `source` as the HOOPS dialect. Returns the tree, or nullopt after
/// reporting the first problem (HOOPS_SYNTAX, XML_ENCODING for bytes that are
/// not UTF-8, LIMIT_DEPTH, LIMIT_TOKENS) into `sink`. Every location it
/// reports lies inside the source text (at most its end). Never throws for
/// bad input; time and memory are linear in the input.
[[nodiscard]] std::optional<DialectDocument> parse_dialect(diag::SourcePtr source, const DialectOptions& options,
                                                           diag::DiagnosticSink& sink);

}  // namespace hsfanim::hoops
