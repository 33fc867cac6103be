// The reasons for each kind's modifiers are at the top of rules_keys.cpp.
#include "hsfanim/check/interpolator_traits.h"

#include <array>

namespace hsfanim::check {
namespace {

using model::ModKind;

constexpr ModSet kL = mod_bit(ModKind::linear), kT = mod_bit(ModKind::tcb), kB = mod_bit(ModKind::hermite),
                 kD = mod_bit(ModKind::discrete), kF = mod_bit(ModKind::follow),
                 kFl = mod_bit(ModKind::follow_linear), kEa = mod_bit(ModKind::ease),
                 kHold = mod_bit(ModKind::hold), kEs = mod_bit(ModKind::spins), kR = mod_bit(ModKind::relative),
                 kV = mod_bit(ModKind::axis), kC = mod_bit(ModKind::constant);

// A Modifiers attribute understands what a key does, except '*' (which only
// means something on a key), plus the axis on AxisRot.
constexpr InterpolatorTraits numeric(std::uint16_t n, bool hold, ModSet keys, const char* expected,
                                     ModSet extra_default = 0) {
    return {n, 0, hold, keys, (keys & ~kHold) | extra_default, expected};
}
constexpr InterpolatorTraits text(std::uint16_t fields, ModSet keys) { return {0, fields, false, keys, keys, ""}; }

// Indexed by model::InterpKind.
constexpr std::array<InterpolatorTraits, 13> kTraits = {{
    numeric(3, true, kL | kT | kB | kD | kF | kFl | kEa | kHold, "3 (x y z)"),     // pos
    numeric(4, true, kL | kB | kD | kEs | kHold | kR | kEa, "4 (x y z w)"),        // quat_rot
    numeric(1, false, kL | kT | kB | kD | kEa, "1 angle in degrees", kV),         // axis_rot
    numeric(3, false, kL | kT | kB | kD | kEa | kC, "3 (sx sy sz)"),               // scale
    numeric(3, false, kL | kT | kB | kD | kEa | kC, "3 (r g b)"),                  // color
    text(1, kD),                                                                   // seg_switch
    text(1, kD),                                                                   // att_switch
    text(1, kL | kD),                                                              // vertex_morph
    text(1, kL | kD),                                                              // color_morph
    numeric(3, true, kL | kT | kB | kD | kEa | kHold, "3 (x y z)"),                // trail
    numeric(16, false, kD, "16"),                                                  // matrix
    text(1, kD),                                                                   // seg_move
    text(3, kD),                                                                   // instance_create
}};

static_assert(static_cast<int>(model::InterpKind::instance_create) == 12, "kTraits follows InterpKind");

}  // namespace

const InterpolatorTraits& traits(model::InterpKind kind) { return kTraits[static_cast<std::size_t>(kind)]; }

}  // namespace hsfanim::check
