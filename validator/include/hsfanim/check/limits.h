// What the binary format can hold of the numbers a document writes
// (schema/hsfanim.fbs): one definition for the checker, which reports a
// value outside these ranges, and for the compiler's lowering, which refuses
// it with the same code and arguments (compiler/src/lower/refusal.h). So a
// document that lints without error always lowers.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>

namespace hsfanim::check {

/// The largest tick, and the largest time in ticks: Timeline entries, Delay
/// (Animdef, Animation, Sensor, Action), CurrentTick, AccelTime, DecelTime and
/// the Value of ACTIVATE and CONTINUE. Times are stored as uint32 and stay
/// below 2^31. Above: TICK_RANGE; below 0: TICK_NEGATIVE for ticks,
/// TIME_NEGATIVE for times, VALUE_NOT_NUMBER for a Value.
inline constexpr std::int64_t kMaxTime = 2147483647;

/// The largest count stored as uint32: Loop, TicksPerSecond and SubTarget
/// Indices. Above: NUMBER_INVALID ("... must be below 2^32").
inline constexpr std::int64_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

/// A TrailInterpolator's Weight, stored as int32. Outside: NUMBER_INVALID.
inline constexpr std::int64_t kMinWeight = std::numeric_limits<std::int32_t>::min();
inline constexpr std::int64_t kMaxWeight = std::numeric_limits<std::int32_t>::max();

/// True when the `n` components of `v` have no length to normalise: all are
/// zero, or their squares underflow to a sum of 0 (1e-200 0 0 0), which the
/// compiler could only divide into infinities. The format stores quaternions,
/// axes and directions as unit vectors; such a vector is KEY_QUAT_ZERO,
/// AXIS_ZERO or DIRECTION_ZERO.
[[nodiscard]] constexpr bool zero_length(const double* v, std::size_t n) {
    double sq = 0;
    for (std::size_t i = 0; i < n; ++i) sq += v[i] * v[i];
    return sq == 0;
}

}  // namespace hsfanim::check
