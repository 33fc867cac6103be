// Quantized keys in runtime-min (rt/keys.h, Program::open's Q1-Q4): hand-built
// buffers, sealed like program_test.cpp's, decode to the values the schema's
// "Quantized keys" defines, and every broken rule is refused with its name.
#include <doctest/doctest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hsfanim/check/check.h"
#include "hsfanim/check/resolve.h"
#include "hsfanim/diag/sink.h"
#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/model/load.h"
#include "hsfanim/rt/integrity.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "sealed.h"

namespace rt = hsfanim::rt;
namespace fb = hsfanim::fb;

namespace {

using Kind = fb::InterpolatorKind;

// One interpolator's fields, as a test sets them.
struct Spec {
    Kind kind = Kind::Pos;
    std::uint32_t keys = 2;
    std::uint8_t bits = 0;
    std::optional<std::vector<float>> values;
    std::optional<std::vector<float>> min, step;
    std::optional<std::vector<std::uint8_t>> packed;
    std::optional<std::vector<std::uint32_t>> strings;
};

// A sealed 1.1 document: one target, a timeline of `keys` ticks, one
// animation playing the one interpolator on the target.
std::vector<std::uint8_t> build(const Spec& s) {
    flatbuffers::FlatBufferBuilder b;
    const fb::FormatVersion v(1, 1);
    std::vector<std::uint32_t> ticks;
    for (std::uint32_t k = 0; k < s.keys; ++k) ticks.push_back(k * 10);
    const auto tl = fb::CreateTimelineDirect(b, &ticks);
    const auto tls = b.CreateVector(std::vector<flatbuffers::Offset<fb::Timeline>>{tl});
    const auto target = fb::CreateTargetDirect(b, fb::TargetKind::Spath, "MODEL/x");
    const auto targets = b.CreateVector(std::vector<flatbuffers::Offset<fb::Target>>{target});
    const auto strings =
        b.CreateVector(std::vector<flatbuffers::Offset<flatbuffers::String>>{b.CreateString("a")});
    const auto values = s.values ? b.CreateVector(*s.values) : 0;
    const auto min = s.min ? b.CreateVector(*s.min) : 0;
    const auto step = s.step ? b.CreateVector(*s.step) : 0;
    const auto packed = s.packed ? b.CreateVector(*s.packed) : 0;
    const auto ip_strings = s.strings ? b.CreateVector(*s.strings) : 0;
    fb::InterpolatorBuilder ib(b);
    ib.add_kind(s.kind);
    ib.add_key_count(s.keys);
    if (s.values) ib.add_values(values);
    if (s.strings) ib.add_strings(ip_strings);
    ib.add_quant_bits(s.bits);
    if (s.min) ib.add_quant_min(min);
    if (s.step) ib.add_quant_step(step);
    if (s.packed) ib.add_quant_keys(packed);
    const auto ip = ib.Finish();
    const auto ips = b.CreateVector(std::vector<flatbuffers::Offset<fb::Interpolator>>{ip});
    fb::AnimationBuilder ab(b);
    ab.add_target(0);
    ab.add_timeline(0);
    ab.add_first_interpolator(0);
    ab.add_interpolator_count(1);
    const auto anim = ab.Finish();
    const auto anims = b.CreateVector(std::vector<flatbuffers::Offset<fb::Animation>>{anim});
    fb::DocumentBuilder db(b);
    db.add_format_version(&v);
    db.add_strings(strings);
    db.add_targets(targets);
    db.add_timelines(tls);
    db.add_interpolators(ips);
    db.add_animations(anims);
    b.Finish(db.Finish(), fb::DocumentIdentifier());
    return test_support::sealed(b);
}

// Appends the low `n` bits of `v` at bit `pos` (the schema's bit order).
void put(std::vector<std::uint8_t>& out, std::uint64_t pos, std::uint32_t v, unsigned n) {
    for (unsigned i = 0; i < n; ++i, ++pos) {
        if ((pos >> 3) >= out.size()) out.resize((pos >> 3) + 1, 0);
        if (((v >> i) & 1U) != 0)
            out[pos >> 3] = static_cast<std::uint8_t>(out[pos >> 3] | (1U << (pos & 7)));
    }
}

// A built document, opened; on success also played a little (nothing may
// crash). The program reads the bytes in place: not copyable, not movable.
struct Opened {
    explicit Opened(const Spec& s) : bytes(build(s)) {
        program = rt::Program::open(bytes.data(), bytes.size(), &error);
        if (program) {
            auto player = rt::Player::create(*program);
            REQUIRE(player.has_value());
            player->advance_ticks(5);
            player->seek(100);
        }
    }
    Opened(const Opened&) = delete;
    Opened& operator=(const Opened&) = delete;

    std::vector<std::uint8_t> bytes;
    rt::Error error;
    std::optional<rt::Program> program;
};

// Opening must fail with an invariant whose message names `rule`.
void refused(const Spec& s, const char* rule) {
    const Opened o(s);
    CHECK_FALSE(o.program.has_value());
    CHECK(o.error.code == rt::ErrorCode::invariant);
    CHECK_MESSAGE(std::string(o.error.message).find(rule) == 0, o.error.message);
}

// Opening must succeed.
const rt::Program& opens(const Opened& o) {
    REQUIRE_MESSAGE(o.program.has_value(), o.error.message);
    return *o.program;
}

// A valid quantized Pos track: 2 keys, 4 bits, min (0, -1, 10), step (1, 0.5, 0).
Spec pos_track() {
    Spec s;
    s.bits = 4;
    s.min = std::vector<float>{0, -1, 10};
    s.step = std::vector<float>{1, 0.5F, 0};
    std::vector<std::uint8_t> packed;
    const std::uint32_t q[6] = {3, 15, 0, 0, 4, 0};
    for (std::uint32_t i = 0; i < 6; ++i) put(packed, i * 4, q[i], 4);
    s.packed = packed;  // 24 bits: 3 bytes
    return s;
}

constexpr std::uint32_t kHalf15 = 1U << 14;

// Smallest-three records of 15 bits: (largest, negative, three integers).
std::vector<std::uint8_t> quat_records(const std::vector<std::array<std::uint32_t, 5>>& records,
                                       unsigned bits = 15) {
    std::vector<std::uint8_t> packed;
    std::uint64_t pos = 0;
    for (const auto& r : records) {
        put(packed, pos, r[0], 2);
        put(packed, pos + 2, r[1], 1);
        for (unsigned c = 0; c < 3; ++c) put(packed, pos + 3 + c * bits, r[2 + c], bits);
        pos += 3 + 3 * bits;
    }
    packed.resize((pos + 7) / 8, 0);
    return packed;
}

}  // namespace

TEST_CASE("rt keys: quantized vector components decode to min + step * q") {
    const Opened o(pos_track());
    const rt::Program* p = &opens(o);
    CHECK(p->minor_version() == 1);
    CHECK(rt::key_stride(*p, 0) == 3);
    float k[rt::max_key_floats];
    REQUIRE(rt::key_value(*p, 0, 0, k));
    CHECK(k[0] == 3);
    CHECK(k[1] == 6.5F);
    CHECK(k[2] == 10);
    REQUIRE(rt::key_value(*p, 0, 1, k));
    CHECK(k[0] == 0);
    CHECK(k[1] == 1);
    CHECK(k[2] == 10);
    CHECK_FALSE(rt::key_value(*p, 0, 2, k));
    CHECK_FALSE(rt::key_value(*p, 1, 0, k));
    // The player plays the decoded keys: at the first key, the first value.
    auto player = rt::Player::create(*p);
    REQUIRE(player.has_value());
    CHECK(player->target(0).translation.y == 6.5F);
    player->seek(10);
    CHECK(player->target(0).translation.x == 0);
    CHECK(player->target(0).translation.y == 1);
    player->seek(5);
    CHECK(player->target(0).translation.x == doctest::Approx(1.5));
}

TEST_CASE("rt keys: smallest-three quaternions") {
    Spec s;
    s.kind = Kind::QuatRot;
    s.keys = 3;
    s.bits = 15;
    const std::uint32_t top = 2 * kHalf15 - 1;
    s.packed = quat_records({{3, 0, kHalf15, kHalf15, kHalf15},  // identity
                             {1, 1, top, kHalf15, kHalf15},      // y largest, negative; x = +1/sqrt(2)
                             {0, 0, 1, kHalf15, kHalf15}});      // x largest; y = -1/sqrt(2)
    CHECK(s.packed->size() == 18);                               // 48 bits a key
    const Opened o(s);
    const rt::Program* p = &opens(o);
    float q[rt::max_key_floats];
    REQUIRE(rt::key_value(*p, 0, 0, q));
    CHECK(q[0] == 0);
    CHECK(q[1] == 0);
    CHECK(q[2] == 0);
    CHECK(q[3] == 1);
    REQUIRE(rt::key_value(*p, 0, 1, q));
    CHECK(q[0] == doctest::Approx(std::numbers::sqrt2 / 2));
    CHECK(q[1] == doctest::Approx(-std::numbers::sqrt2 / 2));
    CHECK(q[2] == 0);
    CHECK(q[3] == 0);
    REQUIRE(rt::key_value(*p, 0, 2, q));
    CHECK(q[0] == doctest::Approx(std::numbers::sqrt2 / 2));
    CHECK(q[1] == doctest::Approx(-std::numbers::sqrt2 / 2));
    // KeyReader from parts reads the same stream.
    const rt::KeyReader r = rt::KeyReader::quaternions(s.packed->data(), 15);
    float again[4];
    r.read(2, again);
    CHECK(std::memcmp(again, q, sizeof again) == 0);
    CHECK(r.stride() == 4);
    CHECK(r.bits() == 15);
}

TEST_CASE("rt keys: exact keys read through the same decoder") {
    Spec s;
    s.values = std::vector<float>{1, 2, 3, 4, 5, 6};
    const Opened o(s);
    const rt::Program* p = &opens(o);
    float k[rt::max_key_floats];
    REQUIRE(rt::key_value(*p, 0, 1, k));
    CHECK(k[0] == 4);
    CHECK(k[2] == 6);
    const rt::KeyReader r = rt::KeyReader::exact(s.values->data(), 3);
    r.read(0, k);
    CHECK(k[1] == 2);
    CHECK(r.bits() == 0);
}

TEST_CASE("rt keys: broken quantized keys are refused with their rule") {
    SUBCASE("Q1: kinds that are never quantized") {
        Spec m;
        m.kind = Kind::Matrix;
        m.bits = 8;
        m.packed = std::vector<std::uint8_t>(32, 0);
        m.min = m.step = std::vector<float>(16, 0);
        refused(m, "Q1");
        Spec sw;
        sw.kind = Kind::SegSwitch;
        sw.bits = 1;
        sw.strings = std::vector<std::uint32_t>{0, 0};
        refused(sw, "Q1");
    }
    SUBCASE("Q1: bits out of range") {
        Spec s = pos_track();
        s.bits = 17;
        refused(s, "Q1");
        Spec q;
        q.kind = Kind::QuatRot;
        q.keys = 1;
        for (const unsigned bits : {1U, 16U, 255U}) {
            q.bits = static_cast<std::uint8_t>(bits);
            q.packed = std::vector<std::uint8_t>((3 + 3 * std::size_t{bits} + 7) / 8, 0);
            refused(q, "Q1");
        }
    }
    SUBCASE("Q1: exact values beside quantized ones, quantized fields without bits") {
        Spec s = pos_track();
        s.values = std::vector<float>(6, 0);
        refused(s, "Q1");
        Spec t = pos_track();
        t.bits = 0;
        t.values = std::vector<float>(6, 0);
        refused(t, "Q1");
        Spec u;
        u.values = std::vector<float>(6, 0);
        u.packed = std::vector<std::uint8_t>{};
        refused(u, "Q1");
    }
    SUBCASE("Q2: the stream's length, and bits past the last key") {
        Spec s = pos_track();
        s.packed->push_back(0);
        refused(s, "Q2");
        s.packed->resize(2);
        refused(s, "Q2");
        Spec absent = pos_track();
        absent.packed.reset();
        refused(absent, "Q2");
        Spec odd = pos_track();
        odd.bits = 3;  // 2 keys * 3 * 3 = 18 bits: 3 bytes, 6 spare bits
        odd.packed = std::vector<std::uint8_t>{0, 0, 0x04};
        refused(odd, "Q2");
        odd.packed = std::vector<std::uint8_t>{0xff, 0xff, 0x03};
        const Opened o(odd);
        CHECK_MESSAGE(o.program.has_value(), o.error.message);
    }
    SUBCASE("Q3: ranges") {
        Spec s = pos_track();
        s.min = std::vector<float>{0, 0};
        refused(s, "Q3");
        s = pos_track();
        s.step.reset();
        refused(s, "Q3");
        s = pos_track();
        s.min = std::vector<float>{0, std::numeric_limits<float>::infinity(), 0};
        refused(s, "Q3");
        s = pos_track();
        s.step = std::vector<float>{1, std::numeric_limits<float>::quiet_NaN(), 0};
        refused(s, "Q3");
        s = pos_track();
        s.step = std::vector<float>{1, -0.5F, 0};
        refused(s, "Q3");
        s = pos_track();
        s.min = std::vector<float>{3e38F, 0, 0};
        s.step = std::vector<float>{1e37F, 0, 0};  // 3e38 + 15e37 overflows
        refused(s, "Q3");
        Spec q;
        q.kind = Kind::QuatRot;
        q.keys = 1;
        q.bits = 15;
        q.packed = quat_records({{3, 0, kHalf15, kHalf15, kHalf15}});
        q.min = q.step = std::vector<float>{0, 0, 0, 0};
        refused(q, "Q3");
    }
    SUBCASE("Q4: smallest-three components") {
        Spec q;
        q.kind = Kind::QuatRot;
        q.keys = 1;
        q.bits = 15;
        q.packed = quat_records({{3, 0, 0, kHalf15, kHalf15}});  // integer 0 is no value
        refused(q, "Q4");
        const std::uint32_t top = 2 * kHalf15 - 1;
        q.packed = quat_records({{3, 0, top, top, top}});  // 3 * 1/2 > 1
        refused(q, "Q4");
        q.packed = quat_records({{3, 0, top, top, kHalf15}});  // exactly 1: the largest is 0, still unit
        const Opened o(q);
        CHECK_MESSAGE(o.program.has_value(), o.error.message);
    }
}

namespace {

// `xml` compiled as hsfanim compile does, with every track quantized at
// `bits` even where that is larger (0: not quantized).
std::optional<std::vector<std::uint8_t>> compile_quantized(std::string_view xml, unsigned bits,
                                                           hsfanim::lower::LowerReport* report = nullptr) {
    hsfanim::diag::DiagnosticSink sink(hsfanim::diag::SinkOptions{});
    auto doc = hsfanim::model::load(xml, "t.xml", hsfanim::model::LoadOptions{}, sink);
    REQUIRE(doc.has_value());
    (void)hsfanim::check::check(*doc, hsfanim::check::CheckOptions{}, sink);
    REQUIRE(!sink.has_errors());
    hsfanim::lower::LowerOptions options;
    options.quantize.enabled = bits != 0;
    options.quantize.bits = bits;
    options.quantize.even_if_larger = true;
    auto bytes = hsfanim::lower::lower(*doc, hsfanim::check::resolve(*doc), options, sink, report);
    REQUIRE(bytes.has_value());
    return bytes;
}

}  // namespace

TEST_CASE(
    "rt keys: behind the checksum, every single-bit flip of a quantized file is refused or plays safely") {
    const char* xml =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Animdef TicksPerSecond=\"10\">\n"
        "<Animation Name=\"a\" Target=\"SPATH:MODEL/x\"><Timeline>0 [b 5] 10 20</Timeline>"
        "<PosInterpolator>[0 0 0] [b 1 2 3] [4 5 6] [7 -8 9]</PosInterpolator>"
        "<QuatRotInterpolator>[0 0 0 1] [b 0 0.7071068 0 0.7071068] [0 1 0 0] [0.5 0.5 -0.5 "
        "0.5]</QuatRotInterpolator>"
        "<ScaleInterpolator>[1 1 1] [2 2 2] [1 0.5 1]</ScaleInterpolator>"
        "<ColorInterpolator>[0 0 0] [1 0.5 0.25]</ColorInterpolator>"
        "<AxisRotInterpolator>0 90 180 720</AxisRotInterpolator>"
        "<TrailInterpolator>[0 0 0] [1 1 1] [2 0 2]</TrailInterpolator></Animation>\n</Animdef>\n";
    hsfanim::lower::LowerReport report;
    const auto bytes = compile_quantized(xml, 7, &report);  // records that straddle bytes
    for (const auto& t : report.tracks) CHECK(t.bits != 0);
    std::size_t refused = 0, played = 0;
    const std::size_t n = bytes->size() - rt::trailer_size;
    for (std::size_t i = 0; i < n; ++i) {
        for (int bit = 0; bit < 8; ++bit) {
            std::vector<std::uint8_t> flipped(bytes->begin(),
                                              bytes->begin() + static_cast<std::ptrdiff_t>(n));
            flipped[i] = static_cast<std::uint8_t>(flipped[i] ^ (1U << bit));
            flipped.resize(n + rt::trailer_size);
            rt::write_trailer(flipped.data(), n, flipped.data() + n);
            rt::Error e;
            auto p = rt::Program::open(flipped.data(), flipped.size(), &e);
            if (!p) {
                ++refused;
                continue;
            }
            ++played;
            auto player = rt::Player::create(*p);
            REQUIRE(player.has_value());
            for (int f = 0; f < 4; ++f) player->advance_ticks(6.3);
            float key[rt::max_key_floats];
            for (std::uint32_t ip = 0; ip < 8; ++ip) {
                for (std::uint32_t k = 0; k < 5; ++k) (void)rt::key_value(*p, ip, k, key);
            }
        }
    }
    CHECK(refused > 0);
    CHECK(played > 0);
}

TEST_CASE("rt keys: an interpolator's reader (64-bit loads where 8 bytes remain) reads what the byte reader reads") {
    // 40 keys a track: most are read with one load per field, the last few
    // byte by byte; decimal keys (the default), then quantized at 7 bits
    // (fields straddling bytes) and at 16.
    std::string body;
    const auto track = [&](const char* element, int stride, double scale) {
        body += std::string("<") + element + ">";
        for (int k = 0; k < 40; ++k) {
            body += "[";
            for (int i = 0; i < stride; ++i) body += (i ? " " : "") + std::to_string((k * 37 + i * 11) % 23 * scale - 1);
            body += "] ";
        }
        body += std::string("</") + element + ">";
    };
    track("PosInterpolator", 3, 0.125);
    track("ScaleInterpolator", 3, 0.01);
    track("AxisRotInterpolator", 1, 7.5);
    body += "<QuatRotInterpolator>";
    for (int k = 0; k < 40; ++k) {
        const double a = k * 0.3;
        body += "[0 " + std::to_string(std::sin(a)) + " 0 " + std::to_string(std::cos(a)) + "] ";
    }
    body += "</QuatRotInterpolator>";
    std::string ticks;
    for (int k = 0; k < 40; ++k) ticks += std::to_string(k * 3) + " ";
    const std::string xml = "<Animdef TicksPerSecond=\"10\"><Animation Name=\"a\" Target=\"SPATH:MODEL/x\"><Timeline>" +
                            ticks + "</Timeline>" + body + "</Animation></Animdef>";
    for (const unsigned bits : {0U, 7U, 16U}) {
        const auto bytes = compile_quantized(xml, bits);
        const auto program = rt::Program::open(bytes->data(), bytes->size(), nullptr);
        REQUIRE(program.has_value());
        std::size_t compared = 0;
        for (const hsfanim::fb::Interpolator* ip : *program->document().interpolators()) {
            const rt::KeyReader reader(*ip);
            rt::KeyReader bytewise;
            if (ip->dec_base() != nullptr) {
                REQUIRE(bits == 0);
                bytewise = rt::KeyReader::decimal(ip->dec_keys() ? ip->dec_keys()->data() : nullptr, ip->dec_base()->data(),
                                                  ip->dec_bits()->data(), reader.stride(), ip->dec_digits());
            } else if (ip->quant_bits() != 0 && ip->kind() == hsfanim::fb::InterpolatorKind::QuatRot) {
                bytewise = rt::KeyReader::quaternions(ip->quant_keys()->data(), ip->quant_bits());
            } else if (ip->quant_bits() != 0) {
                bytewise = rt::KeyReader::quantized(ip->quant_keys()->data(), ip->quant_min()->data(),
                                                    ip->quant_step()->data(), reader.stride(), ip->quant_bits());
            } else {
                continue;  // floats: no bit fields
            }
            // The bound: the last word key's last field starts at most at bit
            // word_keys * R, and 8 bytes from that byte are inside the vector.
            const std::size_t size = ip->dec_base() != nullptr ? ip->dec_keys()->size() : ip->quant_keys()->size();
            const std::uint64_t record = reader.records().bits;
            CHECK(reader.word_keys() > 0);  // the 64-bit path is what is compared
            CHECK(reader.word_keys() <= ip->key_count());
            CHECK(std::uint64_t{reader.word_keys()} * record / 8 + 8 <= size);
            CHECK((reader.word_keys() == ip->key_count() ||
                   (std::uint64_t{reader.word_keys()} + 1) * record > 8 * (size - 8)));  // and no fewer than may be
            for (std::uint32_t k = 0; k < ip->key_count(); ++k) {
                float a[rt::max_key_floats], b[rt::max_key_floats];
                reader.read(k, a);
                bytewise.read(k, b);
                CHECK(std::memcmp(a, b, reader.stride() * sizeof(float)) == 0);
                ++compared;
            }
        }
        CHECK(compared >= (bits == 0 ? 120U : 160U));
    }
}
