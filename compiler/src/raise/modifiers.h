// The modifiers of timeline entries and keys: read back from the binary's
// resolved per-item vectors, checked against what lowering writes, and
// written as XML (each item's own words, with what all items share as the
// Modifiers attribute). Internal to hsfanim::raise.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hsfanim/check/interpolator_traits.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "why.h"

namespace hsfanim::raise {

/// One item's resolved modifiers (schema: Modifier, Tcb, spins).
struct ItemModifiers {
    fb::Curve curve = fb::Curve::Default;
    fb::Tcb tcb{0, 0, 0};
    bool ease = false;
    bool hold = false;
    bool relative = false;
    bool spins = false;
    std::int32_t spin_count = 0;
};

/// Reads the modifiers of `n` items from their vectors (each may be absent).
/// Fails (naming `what`, e.g. "interpolator 3") when lowering could not have
/// written them: a modifier outside `accepted` (the kind's key modifiers,
/// hsfanim/check/interpolator_traits.h), an unknown flag, TCB parameters
/// on an item whose curve is not Tcb, a spin count without the Spins flag,
/// or a vector that lowering would have left out (all default) or written
/// (spins present exactly when some item has Spins).
[[nodiscard]] bool read_modifiers(const flatbuffers::Vector<const fb::Modifier*>* modifiers,
                                  const flatbuffers::Vector<const fb::Tcb*>* tcb,
                                  const flatbuffers::Vector<std::int32_t>* spins, std::size_t n,
                                  check::ModSet accepted, const std::string& what,
                                  std::vector<ItemModifiers>& out, Why& why);

/// Modifiers as XML words: `shared` for the Modifiers attribute ("" when
/// none), `own[i]` for item i ("" when none; else words such as "b ea" to be
/// written before the item's values). Lowering resolves each item's words
/// over `shared` (the item's curve, else the shared one; ea and r from
/// either; [es N] the item's, else the shared; * the item's) back to
/// exactly the items given.
struct ModifierWords {
    std::string shared;
    std::vector<std::string> own;
};
[[nodiscard]] ModifierWords modifier_words(const std::vector<ItemModifiers>& items);

}  // namespace hsfanim::raise
