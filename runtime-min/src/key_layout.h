// How keys are laid out per interpolator kind, and the bit stream of
// quantized keys (schema/hsfanim.fbs: I2, Q1-Q4). Shared by the verifier
// (program.cpp) and the decoder (keys.cpp), so that both read one layout.
// Internal to runtime-min.
#pragma once

#include <cstdint>
#include <cstring>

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

/// `n` bits (0..32) of `data` starting at bit `pos`, least significant first
/// (schema: "Quantized keys", "Decimal keys"). Reads only the (at most 5)
/// bytes those bits lie in; 0 bits read nothing and give 0.
inline std::uint32_t read_bits(const std::uint8_t* data, std::uint64_t pos, unsigned n) {
    if (n == 0) return 0;
    const std::uint64_t last = (pos + n - 1) >> 3;
    std::uint64_t word = 0;
    unsigned shift = 0;
    for (std::uint64_t b = pos >> 3; b <= last; ++b, shift += 8) word |= std::uint64_t{data[b]} << shift;
    return static_cast<std::uint32_t>((word >> (pos & 7U)) & ((std::uint64_t{1} << n) - 1U));
}

/// read_bits with one 64-bit load: the same value when data[pos / 8 ..
/// pos / 8 + 8) is readable (the caller knows) and n <= 32 (57 bits follow
/// any bit of the first byte). Little-endian hosts (runtime-min's
/// requirement, state.h).
inline std::uint32_t read_bits_word(const std::uint8_t* data, std::uint64_t pos, unsigned n) {
    std::uint64_t word;
    std::memcpy(&word, data + (pos >> 3), sizeof word);
    return static_cast<std::uint32_t>((word >> (pos & 7U)) & ((std::uint64_t{1} << n) - 1U));
}

/// P1: the largest dec_digits, so that 10^d is an exact double.
inline constexpr unsigned max_dec_digits = 22;

/// 10^d for d in 0..max_dec_digits, exact in double.
inline double pow10(unsigned d) {
    static constexpr double table[max_dec_digits + 1] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,
                                                         1e8,  1e9,  1e10, 1e11, 1e12, 1e13, 1e14, 1e15,
                                                         1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};
    return table[d];
}

}  // namespace hsfanim::rt::layout
