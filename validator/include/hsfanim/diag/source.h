// A source text and the positions inside it.
//
// Every diagnostic and every node of the document model points into a
// SourceFile by byte offset. Line and column are derived on demand from a
// line index built once, so the model stays small and the position of any
// node, attribute or keyframe item can be rendered as file:line:col.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::diag {

/// Byte offset into a SourceFile's text. Files are capped well below 4 GiB.
using Offset = std::uint32_t;

/// A 1-based line and a 1-based column, counted in characters (UTF-8 code
/// points), so that a caret printed under the source line lines up.
struct LineCol {
    std::uint32_t line = 0;
    std::uint32_t col = 0;
};

/// An immutable named text: the display name (a path as the user gave it,
/// "<stdin>", or a fake name in tests) and the bytes.
class SourceFile {
public:
    SourceFile(std::string name, std::string text);

    [[nodiscard]] const std::string& name() const { return name_; }
    [[nodiscard]] std::string_view text() const { return text_; }

    /// Line and column of a byte offset; offsets past the end map to the end.
    [[nodiscard]] LineCol line_col(Offset at) const;

    /// The byte offset of a line and column (as libxml2 reports them); clamped
    /// to the line's end and to the text's end.
    [[nodiscard]] Offset offset_of(LineCol lc) const;

    /// The text of 1-based line `line`, without its line terminator; empty
    /// when out of range.
    [[nodiscard]] std::string_view line_text(std::uint32_t line) const;

    /// Number of lines (a final line without a newline counts).
    [[nodiscard]] std::uint32_t line_count() const {
        return static_cast<std::uint32_t>(line_starts_.size());
    }

private:
    std::string name_;
    std::string text_;
    std::vector<Offset> line_starts_;  // offset of the first byte of each line
};

using SourcePtr = std::shared_ptr<const SourceFile>;

/// A position: a source (may be null for diagnostics about no file, such as a
/// usage problem) and a byte offset in it. `has_column` is false where only
/// the line is known (libxml2 gives no column for some errors).
struct Location {
    SourcePtr source;
    Offset offset = 0;
    bool known = false;       // false: no position at all (file-level)
    bool has_column = true;   // false: print file:line: only

    static Location at(SourcePtr src, Offset off) { return {std::move(src), off, true, true}; }
    static Location file(SourcePtr src) { return {std::move(src), 0, false, false}; }
};

}  // namespace hsfanim::diag
