// What lowering stores once and in which order: Timelines (equal ones
// shared, in order of first use), interpolator ranges (in animation
// pre-order, instances using their source's) and the string table (each
// string once, in order of first use). Internal to hsfanim::raise.
#pragma once

#include "hsfanim/fb/hsfanim_generated.h"
#include "why.h"

namespace hsfanim::raise {

/// Checks that verified `doc` shares and orders these as lowering does, so
/// that writing each animation's own Timeline and interpolators, in tree
/// order, compiles back to the same tables. Fails naming the first
/// difference: a table entry used out of order, or never, or stored twice.
[[nodiscard]] bool check_sharing(const fb::Document& doc, Why& why);

}  // namespace hsfanim::raise
