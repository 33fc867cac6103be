// Writing the XML document: the declaration, elements with 2-space
// indentation, one per line, and list elements (Timeline, interpolators)
// whose items stay on the element's line when they fit in kWidth columns and
// are wrapped onto lines of their own otherwise. Internal to hsfanim::raise.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::raise {

class XmlWriter {
public:
    static constexpr std::size_t kWidth = 110;  // the project's own line length

    XmlWriter();

    /// Starts the start tag of a new element, nested in the open one.
    void start(std::string_view name);
    /// Adds an attribute to the tag being started; `value` is escaped.
    /// Precondition: unwritable(value, false) is nullptr (text.h).
    void attribute(std::string_view name, std::string_view value);
    /// Ends the tag being started as an empty element ("/>").
    void end_empty();
    /// Ends the tag being started; elements that follow are its children
    /// until close().
    void end_open();
    /// Closes the innermost element that end_open() left open.
    void close();

    /// Ends the tag being started and begins its list content.
    void begin_items();
    /// Appends one item (a tick or key, already XML text) to the list.
    void item(std::string_view text);
    /// Ends the list and the element.
    void end_items();

    /// The document so far; the writer is empty afterwards.
    [[nodiscard]] std::string take() { return std::move(out_); }

private:
    void indent(std::size_t depth);
    void wrap_to_lines();
    void wrapped_item(std::string_view text);

    std::string out_;
    std::vector<std::string> open_;  // names of the open elements, the tag being started last
    std::size_t line_start_ = 0;     // offset in out_ where the current line starts
    // List content: items wait in `pending_` while they fit on the tag's line.
    bool wrapped_ = false;
    std::vector<std::string> pending_;
    std::size_t pending_width_ = 0;
};

}  // namespace hsfanim::raise
