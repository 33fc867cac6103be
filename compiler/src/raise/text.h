// Text for XML: what XML 1.0 can carry, and escaping it. Internal to
// hsfanim::raise.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "hsfanim/fb/hsfanim_generated.h"
#include "why.h"

namespace hsfanim::raise {

/// Why `s` cannot be written as an attribute value or, with `quoted_key`, as
/// a quoted string key of an interpolator ("invalid UTF-8", "the control
/// character U+0001", ...); nullptr when it can.
[[nodiscard]] const char* unwritable(std::string_view s, bool quoted_key);

/// Appends `s` escaped for a double-quoted attribute value or for element
/// content. Precondition: unwritable(s, ...) is nullptr.
void append_escaped(std::string& out, std::string_view s);

/// An optional string of the binary: absent (`out` empty), or present, not
/// empty (lowering never stores an empty string) and writable as an
/// attribute value; fails naming `what` ("animation 3's name") otherwise.
[[nodiscard]] bool optional_text(const flatbuffers::String* s, const std::string& what,
                                 std::optional<std::string>& out, Why& why);

/// `s` with ASCII letters in capitals ("Position" -> "POSITION"), resp. in
/// small letters: the schema's enum names as the XML spells them.
[[nodiscard]] std::string upper(std::string_view s);
[[nodiscard]] std::string lower(std::string_view s);

/// `s` without leading and trailing XML whitespace (space, TAB, LF, CR), as
/// the compiler trims descriptors and references.
[[nodiscard]] std::string_view trim(std::string_view s);

}  // namespace hsfanim::raise
