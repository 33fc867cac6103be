#include "writer.h"

#include "text.h"

namespace hsfanim::raise {

XmlWriter::XmlWriter() {
    out_ = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
}

void XmlWriter::indent(std::size_t depth) {
    line_start_ = out_.size();
    out_.append(2 * depth, ' ');
}

void XmlWriter::start(std::string_view name) {
    indent(open_.size());
    out_ += '<';
    out_ += name;
    open_.emplace_back(name);
}

void XmlWriter::attribute(std::string_view name, std::string_view value) {
    out_ += ' ';
    out_ += name;
    out_ += "=\"";
    append_escaped(out_, value);
    out_ += '"';
}

void XmlWriter::end_empty() {
    out_ += "/>\n";
    open_.pop_back();
}

void XmlWriter::end_open() {
    out_ += ">\n";
}

void XmlWriter::close() {
    indent(open_.size() - 1);
    out_ += "</";
    out_ += open_.back();
    out_ += ">\n";
    open_.pop_back();
}

void XmlWriter::begin_items() {
    out_ += '>';
    wrapped_ = false;
    pending_.clear();
    pending_width_ = out_.size() - line_start_;
}

void XmlWriter::item(std::string_view text) {
    if (wrapped_) {
        wrapped_item(text);
        return;
    }
    // The tag's line must still hold the closing tag: "</" name ">".
    const std::size_t close = open_.back().size() + 3;
    const std::size_t width = pending_width_ + (pending_.empty() ? 0 : 1) + text.size();
    if (width + close <= kWidth) {
        pending_.emplace_back(text);
        pending_width_ = width;
        return;
    }
    wrap_to_lines();
    wrapped_item(text);
}

// From here on the items go on lines of their own, one level deeper than the
// element; those that waited are laid out first.
void XmlWriter::wrap_to_lines() {
    wrapped_ = true;
    out_ += '\n';
    indent(open_.size());
    for (const std::string& p : pending_) wrapped_item(p);
    pending_.clear();
}

void XmlWriter::wrapped_item(std::string_view text) {
    const std::size_t here = out_.size() - line_start_;
    const std::size_t margin = 2 * open_.size();
    if (here > margin) {
        if (here + 1 + text.size() > kWidth) {
            out_ += '\n';
            indent(open_.size());
        } else {
            out_ += ' ';
        }
    }
    out_ += text;
}

void XmlWriter::end_items() {
    if (wrapped_) {
        out_ += '\n';
        indent(open_.size() - 1);
    } else {
        for (std::size_t i = 0; i < pending_.size(); ++i) {
            if (i > 0) out_ += ' ';
            out_ += pending_[i];
        }
        pending_.clear();
    }
    out_ += "</";
    out_ += open_.back();
    out_ += ">\n";
    open_.pop_back();
}

}  // namespace hsfanim::raise
