// Timelines and interpolators: ticks, keys and their modifiers, as the format
// stores them (schema/hsfanim.fbs). Internal to hsfanim::lower.
//
// Modifier resolution, property by property (DECISIONS §3.3: the keyframe,
// then the interpolator's Modifiers; for timeline entries the entry, then the
// Timeline's Modifiers):
//   - curve (l t b d f fl): the item's own, else the default's, else Default;
//     TCB parameters come with the curve that was chosen;
//   - ea and r: set when the item or the default sets them;
//   - [es N]: the item's own, else the default's;
//   - *: the item's own only (lint: no effect in a Modifiers attribute).
// A modifier that lint reports as without effect on the interpolator
// (MODIFIER_NOT_APPLICABLE; the table is that of validator/src/check/
// rules_keys.cpp, K3) is dropped before resolving, so it has no effect here
// either; 'c' never has one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "plan.h"

namespace hsfanim::lower {

/// The shared table of string keys, each distinct string once, in order of
/// first use.
class StringTable {
public:
    [[nodiscard]] std::uint32_t add(std::string_view s);
    [[nodiscard]] std::vector<std::string> take() { return std::move(strings_); }

private:
    std::map<std::string, std::uint32_t, std::less<>> index_;
    std::vector<std::string> strings_;
};

/// Lowers a Timeline; refuses (and returns nullopt) when it has no ticks,
/// a tick outside 0..2^31-1, ticks that do not increase, or content the item
/// parser could not read.
[[nodiscard]] std::optional<PlanTimeline> lower_timeline(const model::Timeline& t, Refusal& refusal);

/// Lowers an interpolator of an animation whose Timeline has `ticks` entries;
/// refuses (and returns nullopt) what the format cannot hold: no keys, m > n
/// keys that are not a multiple of n, keys of the wrong arity or kind, a zero
/// quaternion, axis or direction, an instance key without its three fields,
/// a Weight beyond 32 bits, content the item parser could not read.
[[nodiscard]] std::optional<PlanInterpolator> lower_interpolator(const model::Interpolator& ip,
                                                                 std::size_t ticks, StringTable& strings,
                                                                 Refusal& refusal);

}  // namespace hsfanim::lower
