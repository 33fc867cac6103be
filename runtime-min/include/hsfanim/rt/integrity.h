// runtime-min: the integrity trailer of an .hsfa file.
//
// An .hsfa file is a finished FlatBuffer (schema/hsfanim.fbs, identifier
// "HSFA") followed by a 12-byte trailer:
//
//   offset  size  content
//   0       N     the FlatBuffer (its root offset at 0, "HSFA" at 4)
//   N       4     N, little-endian
//   N + 4   4     CRC-32C (Castagnoli, reflected 0x82F63B78, initial and final
//                 XOR 0xFFFFFFFF) of bytes [0, N), little-endian
//   N + 8   4     "HSFZ"
//
// Standard FlatBuffers tools read the file as it is (they find the root from
// offset 0 and never look at the end). Program::open checks the trailer
// before anything else reads the buffer, so every truncation, every appended
// byte and every single-bit flip is refused before the FlatBuffers verifier
// runs (CRC-32C detects every error of at most three bits in a file below
// 256 MiB, and every burst of at most 32 bits). It is a check against damage, not against
// forgery: anyone can recompute it, which is why the verifier and the
// semantic checks still run behind it. Fuzz targets reseal their mutated
// payloads with write_trailer so that the fuzzer reaches those checks.
#pragma once

#include <cstddef>
#include <cstdint>

namespace hsfanim::rt {

inline constexpr std::size_t trailer_size = 12;
inline constexpr char trailer_magic[4] = {'H', 'S', 'F', 'Z'};

/// CRC-32C of `size` bytes (hardware instructions where the CPU has them).
[[nodiscard]] std::uint32_t crc32c(const std::uint8_t* data, std::size_t size);

/// Writes the trailer of the `size`-byte FlatBuffer at `payload` into `out`.
/// Requires size < 2^32.
void write_trailer(const std::uint8_t* payload, std::size_t size, std::uint8_t out[trailer_size]);

enum class TrailerCheck : std::uint8_t {
    ok,
    missing,   // no magic at the end, or the length field disagrees: truncated, extended or not sealed
    damaged,   // the magic and length are right but the checksum is not
};

/// Checks the trailer of a whole file of `size` bytes; on ok the FlatBuffer
/// is the first size - trailer_size bytes.
[[nodiscard]] TrailerCheck check_trailer(const std::uint8_t* file, std::size_t size);

}  // namespace hsfanim::rt
