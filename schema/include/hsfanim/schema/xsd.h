// The project's XSD (schema/hsfanim.xsd), embedded at build time.
#pragma once

#include <string_view>

namespace hsfanim::schema {

/// The text of schema/hsfanim.xsd as it was when the program was built.
[[nodiscard]] std::string_view xsd();

}  // namespace hsfanim::schema
