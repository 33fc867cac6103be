// Writing the bit streams of packed keys (schema/hsfanim.fbs: "Decimal keys",
// "Quantized keys"); runtime-min's key_layout.h reads them. Internal to
// hsfanim::lower.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

namespace hsfanim::lower {

/// Writes the low `n` (0..32) bits of `v` at bit `pos` of `out`, least
/// significant first; those bits of `out` must still be 0.
inline void put_bits(std::vector<std::uint8_t>& out, std::uint64_t pos, std::uint32_t v, unsigned n) {
    for (unsigned done = 0; done < n;) {
        const unsigned offset = static_cast<unsigned>(pos & 7U);
        const unsigned take = std::min(8 - offset, n - done);
        const std::uint32_t chunk = (v >> done) & ((1U << take) - 1U);
        out[static_cast<std::size_t>(pos >> 3)] |= static_cast<std::uint8_t>(chunk << offset);
        pos += take;
        done += take;
    }
}

}  // namespace hsfanim::lower
