// How keys are laid out per interpolator kind, and the bit stream of
// quantized keys (schema/hsfanim.fbs: I2, Q1-Q4). Shared by the verifier
// (program.cpp) and the decoder (keys.cpp), so that both read one layout.
// Internal to runtime-min.
#pragma once

#include <cstdint>

#include "hsfanim/fb/hsfanim_generated.h"

namespace hsfanim::rt::layout {

/// Items per key: floats for the numeric kinds, string indices for the others.
inline std::uint32_t stride(fb::InterpolatorKind k) {
    switch (k) {
        case fb::InterpolatorKind::QuatRot:
            return 4;
        case fb::InterpolatorKind::AxisRot:
            return 1;
        case fb::InterpolatorKind::Matrix:
            return 16;
        case fb::InterpolatorKind::InstanceCreate:
            return 3;
        case fb::InterpolatorKind::SegSwitch:
        case fb::InterpolatorKind::AttSwitch:
        case fb::InterpolatorKind::SegMove:
        case fb::InterpolatorKind::VertexMorph:
        case fb::InterpolatorKind::ColorMorph:
            return 1;
        default:
            return 3;  // Pos, Trail, Scale, Color
    }
}

inline bool string_keys(fb::InterpolatorKind k) {
    switch (k) {
        case fb::InterpolatorKind::SegSwitch:
        case fb::InterpolatorKind::AttSwitch:
        case fb::InterpolatorKind::SegMove:
        case fb::InterpolatorKind::VertexMorph:
        case fb::InterpolatorKind::ColorMorph:
        case fb::InterpolatorKind::InstanceCreate:
            return true;
        default:
            return false;
    }
}

/// Q1: the kinds whose keys may be quantized, and their range of bits.
inline bool quantizable(fb::InterpolatorKind k, unsigned bits) {
    switch (k) {
        case fb::InterpolatorKind::Pos:
        case fb::InterpolatorKind::Trail:
        case fb::InterpolatorKind::Scale:
        case fb::InterpolatorKind::Color:
        case fb::InterpolatorKind::AxisRot:
            return bits >= 1 && bits <= 16;
        case fb::InterpolatorKind::QuatRot:
            return bits >= 2 && bits <= 15;
        default:
            return false;
    }
}

/// `n` bits (1..16) of `data` starting at bit `pos`, least significant first
/// (schema: "Quantized keys"). Reads only the (at most 3) bytes those bits
/// lie in.
inline std::uint32_t read_bits(const std::uint8_t* data, std::uint64_t pos, unsigned n) {
    const std::uint64_t last = (pos + n - 1) >> 3;
    std::uint32_t word = 0;
    unsigned shift = 0;
    for (std::uint64_t b = pos >> 3; b <= last; ++b, shift += 8) word |= std::uint32_t{data[b]} << shift;
    return (word >> (pos & 7U)) & ((1U << n) - 1U);
}

}  // namespace hsfanim::rt::layout
