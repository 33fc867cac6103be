#include "hsfanim/diag/source.h"

#include <algorithm>
#include <cstring>

namespace hsfanim::diag {

SourceFile::SourceFile(std::string name, std::string text) : name_(std::move(name)), text_(std::move(text)) {
    line_starts_.push_back(0);
    const char* base = text_.data();
    const char* end = base + text_.size();
    // memchr keeps the index build at memory speed even for large files.
    for (const char* p = base; p < end;) {
        const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(end - p));
        if (nl == nullptr) break;
        p = static_cast<const char*>(nl) + 1;
        if (p < end) line_starts_.push_back(static_cast<Offset>(p - base));
    }
}

LineCol SourceFile::line_col(Offset at) const {
    at = std::min<Offset>(at, static_cast<Offset>(text_.size()));
    // The end of a text that ends in a newline is the start of the line after
    // it, where libxml2 reports "premature end of data"; counting it as one
    // more column of the last line would name a column that line lacks.
    if (at == text_.size() && at > 0 && text_[at - 1] == '\n') return {line_count() + 1, 1};
    auto it = std::upper_bound(line_starts_.begin(), line_starts_.end(), at);
    const auto line = static_cast<std::uint32_t>(it - line_starts_.begin());
    const Offset start = line_starts_[line - 1];
    const auto continues = [this](Offset i) {
        return (static_cast<unsigned char>(text_[i]) & 0xC0U) == 0x80U;
    };
    // An offset inside a multi-byte character is that character's column,
    // not the next one's. A byte that continues no lead byte within a
    // character's length is stray and left alone.
    if (at < text_.size() && continues(at)) {
        Offset lead = at;
        while (lead > start && at - lead < 3 && continues(lead)) --lead;
        if (static_cast<unsigned char>(text_[lead]) >= 0xC0U) at = lead;
    }
    // Columns count code points: skip UTF-8 continuation bytes.
    std::uint32_t col = 1;
    for (Offset i = start; i < at; ++i) {
        if (!continues(i)) ++col;
    }
    return {line, col};
}

Offset SourceFile::offset_of(LineCol lc) const {
    if (lc.line == 0) return 0;
    if (lc.line > line_starts_.size()) return static_cast<Offset>(text_.size());
    const std::string_view line = line_text(lc.line);
    Offset off = line_starts_[lc.line - 1];
    const Offset stop = off + static_cast<Offset>(line.size());
    for (std::uint32_t col = 1; col < lc.col && off < stop; ++col) {
        ++off;
        while (off < stop && (static_cast<unsigned char>(text_[off]) & 0xC0U) == 0x80U) ++off;
    }
    return off;
}

std::string_view SourceFile::line_text(std::uint32_t line) const {
    if (line == 0 || line > line_starts_.size()) return {};
    const Offset start = line_starts_[line - 1];
    Offset end = line < line_starts_.size() ? line_starts_[line] : static_cast<Offset>(text_.size());
    while (end > start && (text_[end - 1] == '\n' || text_[end - 1] == '\r')) --end;
    return std::string_view(text_).substr(start, end - start);
}

}  // namespace hsfanim::diag
