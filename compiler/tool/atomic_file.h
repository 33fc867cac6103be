// Writing an output file so that it is either entirely the new content or
// untouched: never partial, never truncated (reliability.md §5.1).
#pragma once

#include <sys/types.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>

namespace hsfanim::tool {

/// The mode a new file gets from open(2): 0666 & ~umask. Reads the umask,
/// which only umask(2) itself can do and which is process-wide: call it from
/// one thread, before starting others.
[[nodiscard]] mode_t default_file_mode();

/// Writes `bytes` to `path` atomically: into a temporary file
/// `.<name>.XXXXXX` beside it (mkstemp), then fsync, fchmod to `mode`,
/// rename over `path`, and fsync of the directory. If `path` is a symlink,
/// the link itself is replaced, not its target.
///
/// Returns nullopt on success, else the reason (strerror text, naming the
/// failed step when it is not the write). On failure the temporary file is
/// removed and an existing `path` is left as it was, except when only the
/// final directory fsync failed (the new file is then in place, possibly not
/// yet durable). Thread-safe for distinct paths.
[[nodiscard]] std::optional<std::string> write_file_atomically(const std::string& path,
                                                               std::span<const std::uint8_t> bytes,
                                                               mode_t mode);

}  // namespace hsfanim::tool
