#include "hsfanim/check/target.h"

#include <array>
#include <utility>

namespace hsfanim::check {
namespace {

constexpr std::array<std::pair<std::string_view, TargetType>, 6> kPrefixes = {{
    {"SPATH", TargetType::spath},
    {"TOB", TargetType::tob},
    {"ANIM", TargetType::anim},
    {"SSR", TargetType::ssr},
    {"TID", TargetType::tid},
    {"HKEY", TargetType::hkey},
}};

}  // namespace

TargetRef parse_target(std::string_view text) {
    TargetRef r;
    if (text.empty()) return r;
    r.type = TargetType::unknown;
    const std::size_t colon = text.find(':');
    if (colon == std::string_view::npos) return r;
    r.prefix = text.substr(0, colon);
    std::size_t pos = colon + 1;
    // HOOPS skips whitespace after the colon ("SPATH: MODEL/x" works there).
    while (pos < text.size() && (text[pos] == ' ' || text[pos] == '\t')) ++pos;
    r.descriptor = text.substr(pos);
    r.descriptor_pos = pos;
    for (const auto& [p, t] : kPrefixes) {
        if (p == r.prefix) r.type = t;
    }
    return r;
}

const char* to_string(TargetType type) {
    switch (type) {
        case TargetType::spath: return "SPATH";
        case TargetType::tob: return "TOB";
        case TargetType::anim: return "ANIM";
        case TargetType::ssr: return "SSR";
        case TargetType::tid: return "TID";
        case TargetType::hkey: return "HKEY";
        case TargetType::none: return "";
        case TargetType::unknown: return "?";
    }
    return "?";
}

bool is_object(TargetType type) {
    return type == TargetType::spath || type == TargetType::tob || type == TargetType::tid ||
           type == TargetType::hkey;
}

}  // namespace hsfanim::check
