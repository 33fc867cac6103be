// What the binary format can hold of the numbers a document writes
// (schema/hsfanim.fbs): one definition for the checker, which reports a
// value outside these ranges, and for the compiler's lowering, which refuses
// it with the same code and arguments (compiler/src/lower/refusal.h). So a
// document that lints without error always lowers.
#pragma once

#include <bit>
#include <charconv>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>

namespace hsfanim::check {

/// The largest tick, and the largest time in ticks: Timeline entries, Delay
/// (Animdef, Animation, Sensor, Action), CurrentTick, AccelTime, DecelTime and
/// the Value of ACTIVATE and CONTINUE. Times are stored as uint32 and stay
/// below 2^31: runtime-min refuses 2^31 or more (rt::max_time, which a
/// static_assert in compiler/src/lower/refusal.cpp keeps equal). Above:
/// TICK_RANGE; below 0: TICK_NEGATIVE for ticks, TIME_NEGATIVE for times,
/// VALUE_NOT_NUMBER for a Value.
inline constexpr std::int64_t kMaxTime = 2147483647;

/// The largest count stored as uint32: TicksPerSecond and SubTarget Indices.
/// Above: NUMBER_INVALID ("... must be below 2^32").
inline constexpr std::int64_t kMaxCount = std::numeric_limits<std::uint32_t>::max();

/// The largest Loop. It is stored as uint32, but runtime-min refuses a Loop
/// of 2^31 or more, as it refuses such a time (Program::open: "a time of
/// 2^31 ticks or more"), so the checker bounds it as a time. Above:
/// NUMBER_INVALID ("... Loop must be below 2^31").
inline constexpr std::int64_t kMaxLoop = kMaxTime;

/// "2^31" for kMaxTime and kMaxLoop, "2^32" for kMaxCount: the bound that a
/// count up to `max` stays below, as messages state it.
[[nodiscard]] inline std::string below_bound(std::int64_t max) {
    const auto above = static_cast<std::uint64_t>(max) + 1;
    if ((above & (above - 1)) == 0) return "2^" + std::to_string(std::countr_zero(above));
    return std::to_string(above);
}

/// The most targets, sub-targets, sensors, conditions and actions a document
/// may have, each (2^20), and the most animations, channels and
/// segment-switch keys, each (2^17, which one frame's work grows with): what
/// one runtime-min Player holds (rt::max_count and rt::max_frame_count, which
/// static_asserts in compiler/src/lower/refusal.cpp keep equal). Above:
/// LIMIT_COUNT.
inline constexpr std::int64_t kMaxPlayerCount = std::int64_t{1} << 20;
inline constexpr std::int64_t kMaxFrameCount = std::int64_t{1} << 17;

/// The largest magnitude of a key value: every number of a key of Pos,
/// Trail, Scale, Color, AxisRot (degrees) and Matrix, and of a TargetObject's
/// Pivot and Scale (QuatRot keys and Rotation are normalised to unit length,
/// so every finite one fits). Outside: NUMBER_INVALID with kKeyValueRange.
/// 1e10 is exactly a float, so a value within it stays within it as the
/// float the format stores. runtime-min mirrors it (rt::max_key_value in
/// hsfanim/rt/program.h; a static_assert in compiler/src/lower/refusal.cpp
/// keeps the two equal) and refuses a file whose values exceed it.
inline constexpr double kMaxKeyValue = 1e10;

/// The largest magnitude of a Kochanek-Bartels parameter ([t T C B] on keys,
/// in Modifiers and on Timeline entries). Outside: NUMBER_INVALID with
/// kTcbRange. Mirrored as rt::max_tcb. With both limits every value a player
/// samples stays finite: runtime-min/src/program.cpp works the bound out.
inline constexpr double kMaxTcb = 10;

/// The second argument of those NUMBER_INVALID diagnostics.
inline constexpr const char* kKeyValueRange = "; key values must lie within -1e10..1e10";
inline constexpr const char* kTcbRange = "; tension, continuity and bias must lie within -10..10";

/// Whether `v` is a key value the format holds (|v| <= kMaxKeyValue; false
/// for NaN and infinities).
[[nodiscard]] constexpr bool key_value_in_range(double v) { return v >= -kMaxKeyValue && v <= kMaxKeyValue; }

/// Whether `v` is a TCB parameter the format holds (|v| <= kMaxTcb).
[[nodiscard]] constexpr bool tcb_in_range(double v) { return v >= -kMaxTcb && v <= kMaxTcb; }

/// `v` as those diagnostics show it: the shortest text that reads back as
/// `v` ("1e+11", "-25000000000").
[[nodiscard]] inline std::string number_text(double v) {
    char buf[32];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    return std::string(buf, r.ptr);
}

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
