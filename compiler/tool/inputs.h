// Turning the command line's paths into the list of files to process.
#pragma once

#include <string>
#include <vector>

namespace hsfanim::tool {

/// Expands `paths`: a directory becomes every file below it whose name ends
/// in `extension` (recursively, sorted, so runs are deterministic); files and
/// "-" (standard input) are kept as given, in order. Paths that do not exist
/// are kept too, so that reading them reports the error in its place.
[[nodiscard]] std::vector<std::string> expand_inputs(const std::vector<std::string>& paths,
                                                     const std::string& extension);

/// Whether `a` and `b` name the same file, whether or not it exists yet
/// (an output must never be written over its own input).
[[nodiscard]] bool same_file(const std::string& a, const std::string& b);

}  // namespace hsfanim::tool
