// Test helper: a FlatBuffer followed by its integrity trailer
// (hsfanim/rt/integrity.h), that is, an .hsfa file as the compiler writes it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <flatbuffers/flatbuffers.h>

#include "hsfanim/rt/integrity.h"

namespace test_support {

inline std::vector<std::uint8_t> sealed(const std::uint8_t* data, std::size_t size) {
    std::vector<std::uint8_t> out(data, data + size);
    out.resize(size + hsfanim::rt::trailer_size);
    hsfanim::rt::write_trailer(out.data(), size, out.data() + size);
    return out;
}

/// The finished buffer of `b`, sealed.
inline std::vector<std::uint8_t> sealed(const flatbuffers::FlatBufferBuilder& b) {
    return sealed(b.GetBufferPointer(), b.GetSize());
}

}  // namespace test_support
