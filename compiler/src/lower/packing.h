// Packing: the exact, compact default encodings of format 1.2, decimal keys
// and packed ticks (schema/hsfanim.fbs: "Decimal keys", "Packed ticks",
// P1-P3, T3), chosen between making the plan and quantizing it. Internal to
// hsfanim::lower.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "plan.h"

namespace hsfanim::lower {

/// Gives every numeric interpolator of `plan` decimal keys (dec_digits ..
/// dec_keys; `values` stay, and emit writes one or the other) where every
/// key decodes, with runtime-min's decoder, to exactly its float and the
/// decimal keys are smaller than the floats as the builder writes them.
/// Deterministic.
void encode_decimal(Plan& plan);

/// Packs the ticks of every timeline of `plan` (tick_base .. tick_keys;
/// `ticks` stay, and emit writes one or the other) where that is smaller.
void pack_ticks(Plan& plan);

/// The decimal keys and packed ticks of a plan's interpolators and timelines
/// (plan order), as encode_decimal and pack_ticks left them.
struct Packing {
    struct Keys {
        std::uint8_t digits = 0;
        std::vector<std::int32_t> base;
        std::vector<std::uint8_t> bits, keys;
    };
    struct Ticks {
        std::uint32_t base = 0;
        std::uint8_t bits = 0;
        std::vector<std::uint8_t> keys;
    };
    std::vector<Keys> interpolators;
    std::vector<Ticks> timelines;
};

/// Whether any interpolator of `plan` is written with decimal keys or any
/// timeline with packed ticks: if not, the plan is its own unpacked form.
[[nodiscard]] bool packed(const Plan& plan);

/// Undoes encode_decimal and pack_ticks, moving what they gave `plan` out:
/// every track and timeline as floats and plain ticks again.
[[nodiscard]] Packing unpack(Plan& plan);

/// Gives `plan` back what unpack() took from it.
void repack(Plan& plan, Packing&& packing);

/// What encode_decimal and pack_ticks saved in key and tick bytes, before
/// the wider vtables that their fields need (at most a few hundred bytes).
[[nodiscard]] std::size_t packing_saving(const Plan& plan);

/// The bytes the builder writes for the keys of `ip` as it stores them
/// without quantization (decimal keys, else floats), table slots included.
[[nodiscard]] std::size_t exact_keys_written(const PlanInterpolator& ip);

}  // namespace hsfanim::lower
