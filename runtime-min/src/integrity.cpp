// The trailer's checksum. CRC-32C rather than zlib's CRC-32 because x86-64
// (SSE 4.2) and ARMv8 compute it in hardware: opening a file must cost about
// a memcpy of it (issue 7), and a byte-table CRC runs at a tenth of that.
// The software path (slicing by 8) gives the same values everywhere else.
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
__attribute__((target("sse4.2"))) std::uint32_t crc_sse42(std::uint32_t c, const std::uint8_t* p, std::size_t n) {
    std::uint64_t c64 = c;
    while (n >= 8) {
        std::uint64_t v;
        std::memcpy(&v, p, 8);
        c64 = _mm_crc32_u64(c64, v);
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
