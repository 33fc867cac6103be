// "Did you mean": the nearest of a set of names to a misspelt one.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::check {

/// The candidate closest to `name` by edit distance (case differences count
/// half), when close enough to be a plausible misspelling; else "".
[[nodiscard]] std::string nearest(std::string_view name, const std::vector<std::string>& candidates);

/// "; did you mean 'X'?" for the nearest candidate, or "" — the form the
/// catalogue's messages append.
[[nodiscard]] std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace hsfanim::check
