// What a player holds: the counts that rule C1 (check.h) bounds at
// kMaxPlayerCount and kMaxFrameCount (hsfanim/check/limits.h), for the checker, which reports
// each count above it as LIMIT_COUNT, and for the compiler's lowering, which
// refuses the same counts with the same diagnostic when that error was
// ignored. runtime-min refuses a compiled file above any of them
// (rt::max_count, rt::max_frame_count); these counts bound the compiled ones from above, so a
// document that passes them compiles to a file that opens.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hsfanim/check/resolve.h"
#include "hsfanim/model/document.h"

namespace hsfanim::check {

/// One count above its limit (kMaxPlayerCount or kMaxFrameCount), and the element that went past it.
struct CountExcess {
    std::uint64_t count = 0;
    const char* what = "";  // "animations", "channels", "targets", ...
    std::uint64_t limit = 0;
    model::Offset at = 0;
    std::string path;

    /// LIMIT_COUNT's arguments: the count, what, the limit.
    [[nodiscard]] std::vector<std::string> args() const;
};

/// Every count of `doc` above the limit, in a fixed order (animations,
/// channels, segment-switch keys, targets, sub-targets, sensors, conditions,
/// actions); empty for every document a player holds.
[[nodiscard]] std::vector<CountExcess> player_count_excesses(const model::Document& doc, const Resolved& resolved);

}  // namespace hsfanim::check
