#include "hsfanim/check/labels.h"

#include <algorithm>
#include <string_view>

namespace hsfanim::check {

std::string animation_label(const model::Document& doc, const ResolvedAnimation& a) {
    if (!a.name.empty()) return a.name;
    return "at line " + std::to_string(doc.source->line_col(a.node->at).line);
}

std::string animation_ref(const model::Document& doc, const ResolvedAnimation& a) {
    return a.name.empty() ? animation_label(doc, a) : "'" + a.name + "'";
}

std::string interpolator_label(const model::Interpolator& ip) {
    std::string s = model::element_name(ip.kind);
    if (ip.name.present && !ip.name.text.empty()) s += " '" + ip.name.text + "'";
    return s;
}

std::string item_text(const model::Document& doc, const model::Key& key) {
    constexpr std::size_t max_len = 60;
    const std::string_view src = doc.source->text();
    const std::size_t end = std::min<std::size_t>(key.end, src.size());
    const std::size_t begin = std::min<std::size_t>(key.at, end);
    std::string out;
    bool space = false;  // runs of blanks become one space
    for (const char c : src.substr(begin, end - begin)) {
        if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            space = true;
            continue;
        }
        if (space && !out.empty()) out += ' ';
        space = false;
        out += c;
    }
    if (out.size() > max_len) out = out.substr(0, max_len - 3) + "...";
    return out;
}

}  // namespace hsfanim::check
