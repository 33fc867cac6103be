// Timelines and interpolators as XML elements: ticks and keys with their
// modifiers, string keys, and each kind's attributes. Internal to
// hsfanim::raise.
#pragma once

#include <cstddef>

#include "hsfanim/fb/hsfanim_generated.h"
#include "why.h"
#include "writer.h"

namespace hsfanim::raise {

/// Writes timeline `index` of verified `doc` as a Timeline element. Fails
/// when its modifiers are not what lowering writes (modifiers.h).
[[nodiscard]] bool write_timeline(const fb::Document& doc, std::size_t index, XmlWriter& out, Why& why);

/// Writes interpolator `index` of verified `doc` as its element, adding 1 to
/// `decoded` when it is a quantized track (written with its decoded values).
/// Fails when its keys or modifiers are not what lowering writes, when it
/// has a field its kind does not have (or a default lowering would not
/// store), or when a string cannot be written.
[[nodiscard]] bool write_interpolator(const fb::Document& doc, std::size_t index, XmlWriter& out,
                                      std::size_t& decoded, Why& why);

}  // namespace hsfanim::raise
