// runtime-min opening (runtime-min/include/hsfanim/rt/program.h): every
// invalid input is refused with a code and never crashes (run under ASan and
// UBSan in the sanitizer build).
#include "hsfanim/rt/program.h"

#include <doctest/doctest.h>

#include <cstring>
#include <string>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/player.h"
#include "rt_compile.h"
#include "sealed.h"

namespace rt = hsfanim::rt;
namespace fb = hsfanim::fb;

namespace {

const char* kDoc =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"10\">\n"
    "<TargetObject Name=\"d\" Path=\"SPATH:MODEL/door\" Pivot=\"1 0 0\"/>\n"
    "<Animation Name=\"a\" Target=\"TOB:d\" Loop=\"1\"><Timeline>0 [b 5] 10</Timeline>"
    "<PosInterpolator Name=\"p\">[0 0 0] [b 1 2 3] [4 5 6]</PosInterpolator>"
    "<QuatRotInterpolator Name=\"q\">[0 0 0 1] [b 0 0 1 0] [0 1 0 0]</QuatRotInterpolator>"
    "<SegSwitchInterpolator Name=\"s\">\"SPATH:MODEL/a\" \"SPATH:MODEL/b\"</SegSwitchInterpolator></Animation>\n"
    "<Sensor Name=\"s\"><Condition Target=\"TOB:d\" Event=\"ONLCLICK\"/>"
    "<Action Target=\"ANIM:a\" Type=\"RESTART\"/><Action Type=\"$beep\" Value=\"x\"/></Sensor>\n"
    "</Animdef>\n";

// Opens and, when it opens, plays a little: nothing may crash either way.
rt::ErrorCode try_open(const std::vector<std::uint8_t>& bytes) {
    rt::Error e;
    auto p = rt::Program::open(bytes.data(), bytes.size(), &e);
    if (!p) {
        CHECK(e.code != rt::ErrorCode::ok);
        CHECK(std::strlen(e.message) > 0);
        return e.code;
    }
    auto player = rt::Player::create(*p);
    REQUIRE(player.has_value());
    for (int i = 0; i < 5; ++i) player->advance_ticks(3.7);
    for (std::uint32_t t = 0; t < p->target_count(); ++t) player->post(rt::InputEvent::click, t);
    player->seek(1000);
    return rt::ErrorCode::ok;
}

using test_support::sealed;

// The same file with its FlatBuffer changed and the trailer recomputed: what
// the verifier behind the checksum sees (and what the fuzz targets feed it).
std::vector<std::uint8_t> resealed(const std::vector<std::uint8_t>& file) {
    return sealed(file.data(), file.size() - rt::trailer_size);
}

std::vector<std::uint8_t> with_version(std::uint16_t major, std::uint16_t minor) {
    flatbuffers::FlatBufferBuilder b;
    const fb::FormatVersion v(major, minor);
    b.Finish(fb::CreateDocument(b, &v), fb::DocumentIdentifier());
    return sealed(b);
}

// CRC-32C bit by bit, the definition the fast paths must agree with.
std::uint32_t crc32c_reference(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = ~0U;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ ((c & 1U) != 0 ? 0x82F63B78U : 0U);
    }
    return ~c;
}

}  // namespace

TEST_CASE("rt: a compiled document opens") {
    const auto bytes = rt_test::compile(kDoc);
    CHECK(try_open(bytes) == rt::ErrorCode::ok);
    rt::Error e;
    auto p = rt::Program::open(bytes.data(), bytes.size(), &e);
    REQUIRE(p.has_value());
    char path[64];
    p->target_path(0, path, sizeof path);
    CHECK(std::string(path) == "SPATH:MODEL/door");
    CHECK(p->find_animation("a") == 0);
}

TEST_CASE("rt: a misaligned buffer is copied and opens") {
    const auto bytes = rt_test::compile(kDoc);
    std::vector<std::uint8_t> shifted(bytes.size() + 1);
    std::memcpy(shifted.data() + 1, bytes.data(), bytes.size());
    rt::Error e;
    auto p = rt::Program::open(shifted.data() + 1, bytes.size(), &e);
    CHECK_MESSAGE(p.has_value(), e.message);
}

TEST_CASE("rt: wrong identifier, too small, versions") {
    auto bytes = rt_test::compile(kDoc);
    auto wrong = bytes;
    wrong[4] = 'X';
    CHECK(try_open(wrong) == rt::ErrorCode::bad_identifier);
    CHECK(try_open({}) == rt::ErrorCode::too_small);
    CHECK(try_open(std::vector<std::uint8_t>(11, 0)) == rt::ErrorCode::too_small);
    rt::Error e;
    const auto newer = with_version(2, 0);
    CHECK(!rt::Program::open(newer.data(), newer.size(), &e).has_value());
    CHECK(e.code == rt::ErrorCode::unsupported_version);
    CHECK(std::string(e.message).find("newer") != std::string::npos);
    CHECK(try_open(with_version(0, 3)) == rt::ErrorCode::unsupported_version);
    const auto minor = with_version(1, 7);  // a newer minor plays
    auto p = rt::Program::open(minor.data(), minor.size(), &e);
    REQUIRE_MESSAGE(p.has_value(), e.message);
    CHECK(p->minor_version() == 7);
}

TEST_CASE("rt: CRC-32C") {
    const std::string check = "123456789";  // the catalogued check value
    CHECK(rt::crc32c(reinterpret_cast<const std::uint8_t*>(check.data()), check.size()) == 0xE3069283U);
    CHECK(rt::crc32c(nullptr, 0) == 0);
    std::vector<std::uint8_t> bytes(100);
    for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 37 + 11);
    for (std::size_t start = 0; start < 9; ++start) {  // every alignment and every tail length
        for (std::size_t n = 0; start + n <= bytes.size(); n += 7) {
            CHECK(rt::crc32c(bytes.data() + start, n) == crc32c_reference(bytes.data() + start, n));
        }
    }
}

TEST_CASE("rt: CRC-32C of lengths that the joined streams split (3 x 256 and 3 x 8192 bytes)") {
    std::vector<std::uint8_t> bytes(2 * 3 * 8192 + 3 * 256 + 100);
    std::uint32_t x = 1;
    for (std::uint8_t& b : bytes) b = static_cast<std::uint8_t>((x = x * 1664525U + 1013904223U) >> 24);
    for (const std::size_t n : {std::size_t{767}, std::size_t{768}, std::size_t{769}, std::size_t{3 * 256 + 8 * 5 + 3},
                                std::size_t{3 * 8192 - 1}, std::size_t{3 * 8192}, std::size_t{3 * 8192 + 3 * 256 + 1},
                                bytes.size() - 1, bytes.size()}) {
        const std::size_t start = n < bytes.size() ? 1 : 0;  // one unaligned start
        CHECK_MESSAGE(rt::crc32c(bytes.data() + start, n) == crc32c_reference(bytes.data() + start, n), n);
    }
}

TEST_CASE("rt: every truncation and every appended byte is refused before the verifier") {
    const auto bytes = rt_test::compile(kDoc);
    for (std::size_t n = 0; n < bytes.size(); ++n) {
        const std::vector<std::uint8_t> cut(bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(n));
        const rt::ErrorCode code = try_open(cut);
        CHECK_MESSAGE((code == rt::ErrorCode::too_small || code == rt::ErrorCode::bad_identifier ||
                       code == rt::ErrorCode::truncated),
                      "a cut at " << n << " of " << bytes.size() << " gave " << rt::to_string(code));
    }
    auto longer = bytes;
    longer.push_back(0);
    CHECK(try_open(longer) == rt::ErrorCode::truncated);
    const std::vector<std::uint8_t> unsealed(bytes.begin(), bytes.end() - rt::trailer_size);
    CHECK(try_open(unsealed) == rt::ErrorCode::truncated);
}

TEST_CASE("rt: every single-bit flip is refused before the verifier") {
    const auto bytes = rt_test::compile(kDoc);
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            auto flipped = bytes;
            flipped[i] = static_cast<std::uint8_t>(flipped[i] ^ (1U << bit));
            const rt::ErrorCode code = try_open(flipped);
            // The identifier is checked first; a flip in the trailer's length
            // or magic is a missing trailer, anywhere else a bad checksum.
            const std::size_t n = bytes.size() - rt::trailer_size;  // where the trailer starts
            const bool in_length_or_magic = (i >= n && i < n + 4) || i >= n + 8;
            const rt::ErrorCode expected = i >= 4 && i < 8  ? rt::ErrorCode::bad_identifier
                                           : in_length_or_magic ? rt::ErrorCode::truncated
                                                                : rt::ErrorCode::damaged;
            CHECK_MESSAGE(code == expected, "flip of bit " << bit << " of byte " << i << " gave "
                                                            << rt::to_string(code));
        }
    }
}

TEST_CASE("rt: behind the checksum, every single-bit flip is refused or plays safely") {
    const auto bytes = rt_test::compile(kDoc);
    std::size_t refused = 0;
    for (std::size_t i = 0; i + rt::trailer_size < bytes.size(); ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            auto flipped = bytes;
            flipped[i] = static_cast<std::uint8_t>(flipped[i] ^ (1U << bit));
            if (try_open(resealed(flipped)) != rt::ErrorCode::ok) ++refused;
        }
    }
    CHECK(refused > 0);
}

TEST_CASE("rt: broken invariants are refused with their rule") {
    // Ticks that do not increase (T1), built by hand.
    flatbuffers::FlatBufferBuilder b;
    const fb::FormatVersion v(1, 0);
    const std::vector<std::uint32_t> ticks{0, 10, 5};
    auto tl = fb::CreateTimelineDirect(b, &ticks);
    std::vector<flatbuffers::Offset<fb::Timeline>> tls{tl};
    auto tv = b.CreateVector(tls);
    fb::DocumentBuilder db(b);
    db.add_format_version(&v);
    db.add_timelines(tv);
    b.Finish(db.Finish(), fb::DocumentIdentifier());
    const std::vector<std::uint8_t> bytes = sealed(b);
    rt::Error e;
    CHECK(!rt::Program::open(bytes.data(), bytes.size(), &e).has_value());
    CHECK(e.code == rt::ErrorCode::invariant);
    CHECK(std::string(e.message).find("T1") != std::string::npos);
}
