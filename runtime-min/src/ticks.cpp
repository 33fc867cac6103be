// Reading ticks (hsfanim/rt/ticks.h; the encoding is schema/hsfanim.fbs's
// "Packed ticks"). Plain ticks are read in place; packed ones a 64-bit load
// each (inline, in ticks.h), the last few with the bit reader that quantized
// and decimal keys use.
#include "hsfanim/rt/ticks.h"

#include "hsfanim/fb/hsfanim_generated.h"
#include "key_layout.h"

namespace hsfanim::rt {

Ticks::Ticks(const fb::Timeline& timeline) {
    if (timeline.tick_count() != 0) {
        *this = packed(timeline.tick_keys()->data(), timeline.tick_count(), timeline.tick_base(),
                       timeline.tick_bits());
        return;
    }
    *this = plain(std::span<const std::uint32_t>(timeline.ticks()->data(), timeline.ticks()->size()));
}

Ticks Ticks::plain(std::span<const std::uint32_t> ticks) {
    Ticks t;
    t.plain_ = ticks.data();
    t.count_ = static_cast<std::uint32_t>(ticks.size());
    return t;
}

Ticks Ticks::packed(const std::uint8_t* keys, std::uint32_t count, std::uint32_t base, unsigned bits) {
    Ticks t;
    t.packed_ = keys;
    t.count_ = count;
    t.base_ = base;
    t.bits_ = bits;
    return t;
}

std::uint32_t Ticks::packed_tail(std::uint64_t pos) const { return base_ + layout::read_bits(packed_, pos, bits_); }

std::size_t Ticks::lower_bound(std::size_t first, double r) const {
    std::size_t lo = first, hi = count_;
    while (lo < hi) {
        const std::size_t mid = lo + (hi - lo) / 2;
        if ((*this)[mid] < r) {
            lo = mid + 1;
        } else {
            hi = mid;
        }
    }
    return lo;
}

}  // namespace hsfanim::rt
