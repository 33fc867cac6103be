// Reading a binary input (a .hsfa, or an .xml that a command compiles in
// memory) whole, with a size cap.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace hsfanim::tool {

/// Reads the whole file, or standard input for "-". Returns nullopt and sets
/// `err` when it cannot be read or is larger than `max` bytes. The vector's
/// storage comes from operator new, so it is aligned for every scalar of the
/// format: the FlatBuffers verifier checks alignment relative to the buffer
/// start, so the start itself must be aligned (reliability.md §3.3).
[[nodiscard]] std::optional<std::vector<std::uint8_t>> read_bytes(const std::string& path, std::size_t max,
                                                                  std::string& err);

}  // namespace hsfanim::tool
