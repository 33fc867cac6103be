// Target descriptors: `TYPE:descriptor` (hoops-mvo-reference.md §7.1).
#pragma once

#include <cstdint>
#include <cstddef>
#include <string_view>

namespace hsfanim::check {

enum class TargetType : std::uint8_t { none, spath, tob, anim, ssr, tid, hkey, unknown };

/// A target descriptor split into its parts. `none`: empty text.
/// `unknown`: no colon, or a prefix that is not one of the six.
struct TargetRef {
    TargetType type = TargetType::none;
    std::string_view prefix;      // "SPATH"
    std::string_view descriptor;  // after the colon, leading whitespace skipped
    std::size_t descriptor_pos = 0;  // index of descriptor in the text
};

[[nodiscard]] TargetRef parse_target(std::string_view text);
[[nodiscard]] const char* to_string(TargetType type);
/// SPATH, TOB, TID, HKEY: things an interpolator can animate.
[[nodiscard]] bool is_object(TargetType type);

}  // namespace hsfanim::check
