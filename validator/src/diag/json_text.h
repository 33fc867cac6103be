// Finishing JSON text for the renderers.
#pragma once

#include <string>

namespace hsfanim::diag {

/// Replaces the UTF-8 encodings of U+0080..U+009F (C1 controls, which
/// nlohmann::json copies raw) with \u0080..\u009f escapes. Safe on dumped
/// JSON: its own syntax is ASCII, so C2 80..C2 9F can only be string content.
inline std::string escape_c1(std::string json) {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string out;
    out.reserve(json.size());
    for (std::size_t i = 0; i < json.size(); ++i) {
        const auto c = static_cast<unsigned char>(json[i]);
        const auto next = i + 1 < json.size() ? static_cast<unsigned char>(json[i + 1]) : 0U;
        if (c == 0xC2 && next >= 0x80 && next <= 0x9F) {
            out += "\\u00";
            out += kHex[next >> 4];
            out += kHex[next & 0xF];
            ++i;
        } else {
            out += json[i];
        }
    }
    return out;
}

}  // namespace hsfanim::diag
