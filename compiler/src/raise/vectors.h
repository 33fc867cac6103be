// Reading FlatBuffers vectors of a verified buffer, absent or present.
// Internal to hsfanim::raise.
#pragma once

#include <cstddef>

#include "hsfanim/fb/hsfanim_generated.h"

namespace hsfanim::raise {

/// The length of a vector field; 0 when it is absent.
template <class V>
[[nodiscard]] std::size_t len(const V* v) {
    return v == nullptr ? 0 : v->size();
}

/// Element `i` of a present vector. Precondition: i < len(v).
template <class V>
[[nodiscard]] auto at(const V* v, std::size_t i) {
    return v->Get(static_cast<flatbuffers::uoffset_t>(i));
}

}  // namespace hsfanim::raise
