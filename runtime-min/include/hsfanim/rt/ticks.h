// runtime-min: the ticks of a timeline, stored plain or packed
// (schema/hsfanim.fbs: "Packed ticks", invariants T1-T3).
//
// Contract:
//   - Ticks is the one reader of a timeline's ticks: the player, the tools
//     and the verifier read them through it, whichever way they are stored.
//   - Reading a tick is O(1), allocates nothing, throws nothing; a Ticks is
//     two pointers and three integers, cheap to copy.
//   - A Ticks made from a timeline of an opened Program (or from parts that
//     satisfy T1-T3) reads every index below size(); it points into the
//     buffer, which must outlive it.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>

namespace hsfanim::fb {
struct Timeline;
}

namespace hsfanim::rt {

class Ticks {
public:
    Ticks() = default;
    /// The ticks of `timeline`, which satisfies T3 (packed or plain).
    explicit Ticks(const fb::Timeline& timeline);

    /// Plain ticks (a view, for tests and hosts that build timelines).
    [[nodiscard]] static Ticks plain(std::span<const std::uint32_t> ticks);
    /// Packed ticks: tick j is base + the `bits` (1..32) bits at j * bits.
    [[nodiscard]] static Ticks packed(const std::uint8_t* keys, std::uint32_t count, std::uint32_t base,
                                      unsigned bits);

    [[nodiscard]] std::size_t size() const { return count_; }
    [[nodiscard]] bool empty() const { return count_ == 0; }
    /// Tick j. Precondition: j < size(). Inline: the player's locate and the
    /// verifier read ticks one by one, millions of them in a large program.
    [[nodiscard]] std::uint32_t operator[](std::size_t j) const {
        if (plain_ != nullptr) return plain_[j];
        // One 64-bit load where 8 bytes remain in the stream (T3: exactly
        // ceil(size() * bits / 8) bytes; bits <= 32 from a bit within a byte
        // fit in 39 bits), a byte reader for the last few ticks.
        const std::uint64_t pos = std::uint64_t{j} * bits_;
        if ((pos >> 3) + 8 > (std::uint64_t{count_} * bits_ + 7) / 8) return packed_tail(pos);
        std::uint64_t word;
        std::memcpy(&word, packed_ + (pos >> 3), sizeof word);
        return base_ + static_cast<std::uint32_t>((word >> (pos & 7U)) & ((std::uint64_t{1} << bits_) - 1U));
    }
    /// Whether every tick is at most `max` and above the one before it (T1
    /// with max = max_time): one pass, O(size()), for Program::open, which
    /// checks millions of ticks in a large program.
    [[nodiscard]] bool increase_up_to(std::uint32_t max) const;
    /// The smallest j in [first, size()) with tick j >= r, or size(): a
    /// binary search, O(log size()).
    [[nodiscard]] std::size_t lower_bound(std::size_t first, double r) const;
    /// Tick 0, kept in the view (the player reads it for every animation of
    /// every frame). Precondition: !empty().
    [[nodiscard]] std::uint32_t front() const { return front_; }
    [[nodiscard]] std::uint32_t back() const { return (*this)[count_ - 1]; }

private:
    [[nodiscard]] std::uint32_t packed_tail(std::uint64_t pos) const;  // the tick at bit `pos`, byte by byte

    const std::uint32_t* plain_ = nullptr;
    const std::uint8_t* packed_ = nullptr;
    std::uint32_t count_ = 0;
    std::uint32_t base_ = 0;
    unsigned bits_ = 0;
    std::uint32_t front_ = 0;
};

}  // namespace hsfanim::rt
