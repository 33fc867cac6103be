// Reading a binary input (a .hsfa, or an .xml that a command compiles in
// memory) whole, with a size cap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsfanim::tool {

class Options;

/// The size cap of a command that reads binaries: --max-file-size BYTES
/// (default 256 MiB), at most 2 GiB - 1, which the FlatBuffers verifier
/// cannot exceed. nullopt when the value is not a number of bytes.
[[nodiscard]] std::optional<std::size_t> binary_size_cap(const Options& o);

/// Reads the whole file, or standard input for "-". Returns nullopt and sets
/// `err` when it cannot be read or is larger than `max` bytes. The vector's
/// storage comes from operator new, so it is aligned for every scalar of the
/// format: the FlatBuffers verifier checks alignment relative to the buffer
/// start, so the start itself must be aligned (reliability.md §3.3).
[[nodiscard]] std::optional<std::vector<std::uint8_t>> read_bytes(const std::string& path, std::size_t max,
                                                                  std::string& err);

}  // namespace hsfanim::tool
