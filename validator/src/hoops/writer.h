// The syntactic half of the migration: a dialect tree written as
// well-formed XML 1.0 (UTF-8, two-space indentation, one element per line,
// list items on the element's line separated by one space, attributes in
// their order, values and text escaped so that they mean the same
// characters: '&', '<', '>', '"' and tabs and line breaks in values).
#pragma once

#include <string>

#include "hsfanim/hoops/dialect.h"

namespace hsfanim::hoops {

/// The XML text of `doc` (its roots; comments and declarations are not kept).
[[nodiscard]] std::string write_xml(const DialectDocument& doc);

}  // namespace hsfanim::hoops
