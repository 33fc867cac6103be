// Reading ticks (hsfanim/rt/ticks.h; the encoding is schema/hsfanim.fbs's
// "Packed ticks"). Plain ticks are read in place; packed ones a 64-bit load
// each (inline, in ticks.h), the last few with the bit reader that quantized
// and decimal keys use.
#include "hsfanim/rt/ticks.h"

#include <cstring>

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
    t.front_ = t.empty() ? 0 : t[0];
    return t;
}

Ticks Ticks::packed(const std::uint8_t* keys, std::uint32_t count, std::uint32_t base, unsigned bits) {
    Ticks t;
    t.packed_ = keys;
    t.count_ = count;
    t.base_ = base;
    t.bits_ = bits;
    t.front_ = t.empty() ? 0 : t[0];
    return t;
}

std::uint32_t Ticks::packed_tail(std::uint64_t pos) const { return base_ + layout::read_bits(packed_, pos, bits_); }

// Packed ticks are decoded in a loop of their own rather than through
// operator[]: a profile of opening 64 MB put a third of Program::open's own
// instructions in that check, where each tick recomputed its bit position and
// mask and tested for the stream's tail. Here the position advances by the
// width, the mask is made once, and the tail test is the loop's bound; a tick
// is the same base + field (wrapping as operator[] does). Only the order is
// tested per tick: ticks that increase are all at most the last one, so
// testing the last against `max` answers for every tick.
bool Ticks::increase_up_to(std::uint32_t max) const {
    if (count_ == 0) return true;
    std::uint32_t prev = (*this)[0];
    std::uint32_t bad = 0;
    std::size_t k = 1;
    if (plain_ != nullptr) {
        for (; k < count_; ++k) {
            const std::uint32_t t = plain_[k];
            bad |= t <= prev ? 1U : 0U;
            prev = t;
        }
        return bad == 0 && prev <= max;
    }
    const std::uint64_t bytes = (std::uint64_t{count_} * bits_ + 7) / 8;
    const std::uint64_t mask = (std::uint64_t{1} << bits_) - 1U;
    std::uint64_t pos = bits_;
    for (; k < count_ && (pos >> 3) + 8 <= bytes; ++k, pos += bits_) {
        std::uint64_t word;
        std::memcpy(&word, packed_ + (pos >> 3), sizeof word);
        const std::uint32_t t = base_ + static_cast<std::uint32_t>((word >> (pos & 7U)) & mask);
        bad |= t <= prev ? 1U : 0U;
        prev = t;
    }
    for (; k < count_; ++k) {
        const std::uint32_t t = (*this)[k];
        bad |= t <= prev ? 1U : 0U;
        prev = t;
    }
    return bad == 0 && prev <= max;
}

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
