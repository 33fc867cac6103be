// runtime-min: a compiled animation (.hsfa, schema/hsfanim.fbs), opened and
// verified.
//
// Contract:
//   - Program::open never reads a byte it has not verified, on any input: it
//     checks, in order, the size (20 bytes to 2 GiB - 1), the file identifier
//     "HSFA", the integrity trailer (integrity.h: length and CRC-32C), then
//     on the FlatBuffer before the trailer: format_version (a newer major is refused, any minor of a known
//     major accepted), flatbuffers::Verifier with explicit max_depth and
//     max_tables limits, then every invariant of the schema's header comment
//     (D1-Q4: indices, counts, strides, increasing ticks, finite floats, enum
//     ranges, the animation tree's shape, quantized keys' lengths, bits and
//     ranges), and the magnitudes below (max_key_value, max_tcb). The first
//     failure is returned as an
//     Error (code and message); nothing is opened.
//   - The bytes are not copied when `data` is 8-byte aligned: the caller's
//     buffer must then outlive the Program and stay unchanged. A misaligned
//     buffer is copied into aligned storage (the one allocation, here).
//   - An opened Program is immutable; any number of Players (on any threads)
//     may share it. Moving is allowed, copying is not.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <string_view>

namespace hsfanim::fb {
struct Document;
}

namespace hsfanim::rt {

/// The largest tick, time and Loop Program::open accepts (2^31 - 1): a
/// timeline tick, an animation's loop, delay, current_tick, accel_time and
/// decel_time, a sensor's and an action's delay and value_delay.
/// hsfanim/check/limits.h's kMaxTime and kMaxLoop are the same (kept equal
/// by a static_assert in compiler/src/lower/refusal.cpp).
inline constexpr std::uint32_t max_time = 0x7fffffff;

/// The largest magnitude of a key value (every component of every numeric
/// key, exact or quantized) and of a target's pivot and scale; and of a TCB
/// parameter (tension, continuity, bias of keys and timeline entries).
/// Program::open refuses a file with a value beyond them (an `invariant`
/// error): with them, every value a Player samples is finite (program.cpp
/// works the bound out). hsfanim/check/limits.h has the same limits for
/// documents (kMaxKeyValue, kMaxTcb); a static_assert where both are seen
/// (compiler/src/lower/refusal.cpp) keeps them equal. Both are floats exactly.
inline constexpr float max_key_value = 1e10F;
inline constexpr float max_tcb = 10.0F;

/// Whether `v` is within max_key_value (false for NaN and infinities): the
/// one check of a key value, whatever form it is stored in.
[[nodiscard]] constexpr bool key_value_in_range(float v) { return v >= -max_key_value && v <= max_key_value; }
/// Whether `v` is within max_tcb (false for NaN and infinities).
[[nodiscard]] constexpr bool tcb_in_range(float v) { return v >= -max_tcb && v <= max_tcb; }

/// The most targets, sub-targets (of all targets), sensors, conditions and
/// actions (of all sensors) a program may have, each (2^20); and the most
/// animations, channels (the interpolators of every animation, an instance
/// counting its source's) and segment-switch keys (the keys of every
/// SegSwitch channel: each frame sets the visibility of every segment they
/// name), each (max_frame_count, 2^17).
/// A Player's state, sized once in Player::create, grows with all of them,
/// and one frame's work with the second three: at 2^17 channels a frame
/// takes about 8 ms on the 2-core CI machine (tests/bench play_frame_at_limit),
/// so that every file that opens plays at 60 Hz (reliability.md §7 B.7).
/// The FlatBuffers verifier bounds only the vectors' sizes (and by the
/// file's size), not these sums. Program::open refuses a file above any of
/// them (invariant C1). hsfanim/check/limits.h's kMaxPlayerCount and
/// kMaxFrameCount are the same (static_asserts in
/// compiler/src/lower/refusal.cpp keep them equal), so lint reports them
/// first (LIMIT_COUNT).
inline constexpr std::uint32_t max_count = std::uint32_t{1} << 20;
inline constexpr std::uint32_t max_frame_count = std::uint32_t{1} << 17;

/// The format version this runtime plays (major) and was written against (minor).
inline constexpr std::uint16_t known_major = 1;
inline constexpr std::uint16_t known_minor = 2;  // 1.1: quantized keys; 1.2: decimal keys, packed ticks (keys.h, ticks.h)

enum class ErrorCode : std::uint8_t {
    ok = 0,
    too_small,            // fewer bytes than a FlatBuffer can have
    too_large,            // 2 GiB or more (the verifier cannot take it)
    bad_identifier,       // not "HSFA" at offset 4
    truncated,            // no integrity trailer at the end: cut short, extended, or never sealed
    damaged,              // the trailer's checksum does not match the bytes
    unsupported_version,  // format_version.major is not one this runtime knows
    malformed,            // the FlatBuffers verifier refused the buffer
    invariant,            // a semantic invariant of the schema is broken (message names it)
    out_of_memory,        // the aligned copy could not be made
};

/// The name of a code, e.g. "bad_identifier".
[[nodiscard]] const char* to_string(ErrorCode code);

struct Error {
    ErrorCode code = ErrorCode::ok;
    char message[192] = {};  // NUL-terminated, English, one line
};

class Program {
public:
    /// Opens `size` bytes at `data` (see the contract above). On failure
    /// returns nullopt and, when `error` is not null, fills it in.
    [[nodiscard]] static std::optional<Program> open(const std::uint8_t* data, std::size_t size, Error* error);

    Program(Program&&) noexcept = default;
    Program& operator=(Program&&) noexcept = default;
    Program(const Program&) = delete;
    Program& operator=(const Program&) = delete;
    ~Program() = default;

    /// The verified document: every accessor of the generated header is safe
    /// on it, and every index in it is in range (the schema's invariants).
    [[nodiscard]] const fb::Document& document() const { return *doc_; }
    [[nodiscard]] std::uint32_t ticks_per_second() const;
    [[nodiscard]] std::uint16_t minor_version() const { return minor_; }

    [[nodiscard]] std::uint32_t target_count() const;
    [[nodiscard]] std::uint32_t animation_count() const;
    [[nodiscard]] std::uint32_t sensor_count() const;
    /// A target's resolved path as the tools print it: "SPATH:MODEL/door",
    /// "TID:5", "HKEY:-12" (a camera role appended as "/POSITION" ...), or
    /// "TOB:<name>" for a TargetObject without a Path. Written into `out`
    /// (NUL-terminated, truncated to fit); returns the full length.
    std::size_t target_path(std::uint32_t target, char* out, std::size_t capacity) const;
    /// An animation's hierarchical name ("door/hinge"), "" when unnamed.
    [[nodiscard]] std::string_view animation_name(std::uint32_t animation) const;
    /// The index of the animation named `name`, or -1.
    [[nodiscard]] std::int32_t find_animation(std::string_view name) const;
    /// A string of Document.strings (switch paths, morph ids ...); "" if out of range.
    [[nodiscard]] std::string_view string(std::uint32_t index) const;

private:
    Program() = default;
    std::unique_ptr<std::uint8_t[]> copy_;  // only when the caller's buffer was misaligned
    const fb::Document* doc_ = nullptr;
    std::uint16_t minor_ = 0;
};

}  // namespace hsfanim::rt
