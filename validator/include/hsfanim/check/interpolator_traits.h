// What each interpolator kind is: how many values a key has, whether keys
// are strings, and which modifiers it understands (rule K3). The checker
// judges keys by this table and the compiler lowers them by it, so the two
// can never disagree about what a key means.
#pragma once

#include <cstdint>

#include "hsfanim/model/document.h"

namespace hsfanim::check {

/// A set of model::ModKind values.
using ModSet = std::uint32_t;

[[nodiscard]] constexpr ModSet mod_bit(model::ModKind k) { return ModSet{1} << static_cast<unsigned>(k); }

struct InterpolatorTraits {
    std::uint16_t numbers;     // values per key; 0 for string kinds
    std::uint16_t strings;     // strings per key: 1, 3 for InstanceCreate ("a$$b$$c"); 0 for numeric kinds
    bool hold_may_be_empty;    // a '*' key may have no values
    ModSet key_modifiers;      // what a key understands
    ModSet default_modifiers;  // what the interpolator's Modifiers attribute understands
    const char* expected;      // the arity, as KEY_ARITY says it: "3 (x y z)"
};

[[nodiscard]] const InterpolatorTraits& traits(model::InterpKind kind);

/// What a Timeline entry and the Timeline's Modifiers understand.
inline constexpr ModSet kTimelineModifiers =
    mod_bit(model::ModKind::linear) | mod_bit(model::ModKind::tcb) | mod_bit(model::ModKind::hermite) |
    mod_bit(model::ModKind::discrete) | mod_bit(model::ModKind::ease);

}  // namespace hsfanim::check
