// The trailer's checksum. CRC-32C rather than zlib's CRC-32 because x86-64
// (SSE 4.2) and ARMv8 compute it in hardware: opening a file must cost about
// a memcpy of it (issue 7), and a byte-table CRC runs at a tenth of that.
// The software path (slicing by 8) gives the same values everywhere else.
//
// One stream of crc32 instructions runs at a third of their throughput (each
// waits 3 cycles for the previous one's result), which made the checksum alone
// cost a memcpy of the file. So the hardware path runs three independent
// streams over three adjacent blocks and joins them: by linearity over GF(2),
// the register after A then B is the register after A shifted through |B|
// zero bytes, xor the register after B from 0. Shifting by a fixed block
// length is a 32x32 bit matrix, applied a byte at a time through four tables
// built at compile time.
#include "hsfanim/rt/integrity.h"

#include <array>
#include <cstring>

#if defined(__x86_64__)
#include <cpuid.h>
#include <nmmintrin.h>
#endif

namespace hsfanim::rt {
namespace {

constexpr std::uint32_t kPoly = 0x82F63B78U;  // Castagnoli, reflected

using Tables = std::array<std::array<std::uint32_t, 256>, 8>;

constexpr Tables make_tables() {
    Tables t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
        std::uint32_t c = i;
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ ((c & 1U) != 0 ? kPoly : 0U);
        t[0][i] = c;
    }
    for (std::size_t i = 0; i < 256; ++i) {
        for (std::size_t s = 1; s < 8; ++s) t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFU];
    }
    return t;
}

constexpr Tables kTables = make_tables();

std::uint32_t load32(const std::uint8_t* p) {
    return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
           static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}

void store32(std::uint8_t* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

std::uint32_t crc_software(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
    while (n >= 8) {
        const std::uint32_t lo = load32(p) ^ c;
        const std::uint32_t hi = load32(p + 4);
        c = kTables[7][lo & 0xFFU] ^ kTables[6][(lo >> 8) & 0xFFU] ^ kTables[5][(lo >> 16) & 0xFFU] ^
            kTables[4][lo >> 24] ^ kTables[3][hi & 0xFFU] ^ kTables[2][(hi >> 8) & 0xFFU] ^
            kTables[1][(hi >> 16) & 0xFFU] ^ kTables[0][hi >> 24];
        p += 8;
        n -= 8;
    }
    while (n-- > 0) c = (c >> 8) ^ kTables[0][(c ^ *p++) & 0xFFU];
    return c;
}

#if defined(__x86_64__)
// A linear map of CRC registers over GF(2): column i is the image of bit i.
struct Gf2Matrix {
    std::array<std::uint32_t, 32> col{};
};

constexpr std::uint32_t apply(const Gf2Matrix& m, std::uint32_t v) {
    std::uint32_t r = 0;
    for (unsigned i = 0; i < 32; ++i) {
        if (((v >> i) & 1U) != 0) r ^= m.col[i];
    }
    return r;
}

constexpr Gf2Matrix product(const Gf2Matrix& a, const Gf2Matrix& b) {
    Gf2Matrix r;
    for (unsigned i = 0; i < 32; ++i) r.col[i] = apply(a, b.col[i]);
    return r;
}

// The four byte tables of the map "run the register through `bytes` zero bytes".
using ShiftTables = std::array<std::array<std::uint32_t, 256>, 4>;

constexpr ShiftTables make_shift(std::size_t bytes) {
    Gf2Matrix bit;  // one zero bit: c >> 1, xor the polynomial when bit 0 was set
    bit.col[0] = kPoly;
    for (unsigned i = 1; i < 32; ++i) bit.col[i] = 1U << (i - 1);
    Gf2Matrix shift;  // identity, then bit^(8 * bytes) by squaring
    for (unsigned i = 0; i < 32; ++i) shift.col[i] = 1U << i;
    for (std::size_t n = 8 * bytes; n != 0; n >>= 1) {
        if ((n & 1U) != 0) shift = product(bit, shift);
        bit = product(bit, bit);
    }
    ShiftTables t{};
    for (unsigned k = 0; k < 4; ++k) {
        for (std::uint32_t b = 0; b < 256; ++b) t[k][b] = apply(shift, b << (8 * k));
    }
    return t;
}

std::uint32_t shifted(const ShiftTables& t, std::uint32_t c) {
    return t[0][c & 0xFFU] ^ t[1][(c >> 8) & 0xFFU] ^ t[2][(c >> 16) & 0xFFU] ^ t[3][c >> 24];
}

constexpr std::size_t kLong = 8192;  // bytes per stream of the three-stream loop
constexpr std::size_t kShort = 256;  // the same for what is left, above 3 * kShort
constexpr ShiftTables kShiftLong = make_shift(kLong);
constexpr ShiftTables kShiftShort = make_shift(kShort);

std::uint64_t load64(const std::uint8_t* p) {
    std::uint64_t v;
    std::memcpy(&v, p, sizeof v);
    return v;
}

// Three streams of `block` bytes each (a multiple of 8) while at least 3 blocks remain.
__attribute__((target("sse4.2"))) std::uint32_t crc_sse42_3way(std::uint32_t c, const std::uint8_t*& p,
                                                                std::size_t& n, std::size_t block,
                                                                const ShiftTables& shift) {
    while (n >= 3 * block) {
        std::uint64_t c0 = c, c1 = 0, c2 = 0;
        for (const std::uint8_t* end = p + block; p < end; p += 8) {
            c0 = _mm_crc32_u64(c0, load64(p));
            c1 = _mm_crc32_u64(c1, load64(p + block));
            c2 = _mm_crc32_u64(c2, load64(p + 2 * block));
        }
        c = shifted(shift, static_cast<std::uint32_t>(c0)) ^ static_cast<std::uint32_t>(c1);
        c = shifted(shift, c) ^ static_cast<std::uint32_t>(c2);
        p += 2 * block;
        n -= 3 * block;
    }
    return c;
}

__attribute__((target("sse4.2"))) std::uint32_t crc_sse42(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
    c = crc_sse42_3way(c, p, n, kLong, kShiftLong);
    c = crc_sse42_3way(c, p, n, kShort, kShiftShort);
    std::uint64_t c64 = c;
    while (n >= 8) {
        c64 = _mm_crc32_u64(c64, load64(p));
        p += 8;
        n -= 8;
    }
    c = static_cast<std::uint32_t>(c64);
    while (n-- > 0) c = _mm_crc32_u8(c, *p++);
    return c;
}

bool has_sse42() {
    unsigned a = 0, b = 0, c = 0, d = 0;
    return __get_cpuid(1, &a, &b, &c, &d) != 0 && (c & bit_SSE4_2) != 0;
}
#endif

}  // namespace

std::uint32_t crc32c(const std::uint8_t* data, std::size_t size) {
#if defined(__x86_64__)
    // cpuid costs ~100 cycles: asked on every call rather than cached in a
    // static, whose guard would pull in the C++ runtime's locking.
    if (has_sse42()) return ~crc_sse42(~0U, data, size);
#endif
    return ~crc_software(~0U, data, size);
}

void write_trailer(const std::uint8_t* payload, std::size_t size, std::uint8_t out[trailer_size]) {
    store32(out, static_cast<std::uint32_t>(size));
    store32(out + 4, crc32c(payload, size));
    std::memcpy(out + 8, trailer_magic, 4);
}

TrailerCheck check_trailer(const std::uint8_t* file, std::size_t size) {
    if (size < trailer_size) return TrailerCheck::missing;
    const std::uint8_t* t = file + size - trailer_size;
    const std::size_t payload = size - trailer_size;
    if (std::memcmp(t + 8, trailer_magic, 4) != 0 || load32(t) != payload) return TrailerCheck::missing;
    return load32(t + 4) == crc32c(file, payload) ? TrailerCheck::ok : TrailerCheck::damaged;
}

}  // namespace hsfanim::rt
