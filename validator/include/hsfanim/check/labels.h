// How diagnostics name things: one definition for the checker's rules and
// for the compiler's lowering, which reports the same codes with the same
// arguments when it refuses a document (compiler/src/lower/refusal.h).
#pragma once

#include <string>

#include "hsfanim/check/resolve.h"
#include "hsfanim/model/document.h"

namespace hsfanim::check {

/// "door/hinge", or for an unnamed animation "at line 12".
[[nodiscard]] std::string animation_label(const model::Document& doc, const ResolvedAnimation& a);
/// The same, ready to follow the word "animation": "'door/hinge'" or "at line 12".
[[nodiscard]] std::string animation_ref(const model::Document& doc, const ResolvedAnimation& a);
/// "PosInterpolator 'p'" or "PosInterpolator".
[[nodiscard]] std::string interpolator_label(const model::Interpolator& ip);
/// A keyframe item as written, on one line, at most 60 characters.
[[nodiscard]] std::string item_text(const model::Document& doc, const model::Key& key);

}  // namespace hsfanim::check
