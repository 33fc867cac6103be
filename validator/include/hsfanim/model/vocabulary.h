// The format's vocabulary as data (DECISIONS.md §2): element names, the
// attributes of each, and where each element belongs. The reader binds
// attributes to typed fields; a test checks that every name listed here
// binds, so this table and the reader cannot drift apart.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace hsfanim::model {

/// Every element name of the format, HOOPS's extra interpolators included.
[[nodiscard]] std::span<const std::string_view> element_names();

/// The attributes of element `element`; empty for unknown elements.
[[nodiscard]] std::span<const std::string_view> attribute_names(std::string_view element);

/// Where `element` belongs, as a phrase: "it belongs directly inside an Animation".
[[nodiscard]] std::string_view placement_hint(std::string_view element);

/// Helpers for suggestions.
[[nodiscard]] std::vector<std::string> to_strings(std::span<const std::string_view> names);

}  // namespace hsfanim::model
