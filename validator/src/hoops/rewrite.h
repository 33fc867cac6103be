// The semantic half of the migration: the changes that make HOOPS's
// meaning explicit where the format's differs (DECISIONS.md §3.4, §5; the
// reference's [Q] items), each reported as a MIGRATE_* note at the place it
// changes. See rewrite.cpp for the list.
#pragma once

#include "hsfanim/diag/sink.h"
#include "hsfanim/hoops/dialect.h"

namespace hsfanim::hoops {

/// Rewrites `doc` in place. Returns false after reporting HOOPS_SYNTAX for
/// what cannot be migrated (a second root, list items in an element that
/// holds none, a key without a number).
[[nodiscard]] bool rewrite(DialectDocument& doc, diag::DiagnosticSink& sink);

}  // namespace hsfanim::hoops
