// --quantize over the whole corpus: every corpus/valid case compiles
// quantized (as shipped, and with every eligible track quantized whatever its
// size, at several bit counts and error bounds), opens, plays, every key
// decodes within its reported error of the exact file's, and the played
// state stays close to the exact file's at every tick 0..120 (so at every
// keyframe: the corpus's keys lie on integer ticks).
#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/lower/lower.h"
#include "hsfanim/rt/keys.h"
#include "hsfanim/rt/player.h"
#include "hsfanim/rt/program.h"
#include "quantize_support.h"

namespace {

namespace fs = std::filesystem;
namespace fb = hsfanim::fb;
using namespace quantize_test;  // compile, open, quantizing, rotation_degrees; rt, lower

std::vector<fs::path> corpus_cases() {
    // Relative to the source root, where ctest runs every unit test
    // (hsfanim_add_test); __FILE__ is relative too under ccache's base_dir.
    const fs::path root = fs::path("corpus") / "valid";
    std::vector<fs::path> out;
    for (const auto& e : fs::recursive_directory_iterator(root)) {
        if (e.is_regular_file() && e.path().extension() == ".xml") out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::string read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

bool is_rotation(fb::InterpolatorKind k) {
    return k == fb::InterpolatorKind::QuatRot || k == fb::InterpolatorKind::AxisRot;
}

// The largest reported error of the file's quantized tracks: in units
// (positions, scales, colours) and in degrees (rotations).
struct Bounds {
    double units = 0;
    double degrees = 0;
};

// Every key of every interpolator decodes within its track's reported error
// (exact tracks: bit for bit); returns the file's largest errors.
Bounds check_keys(const rt::Program& exact, const rt::Program& quantized, const lower::LowerReport& report) {
    Bounds b;
    const auto* ips = exact.document().interpolators();
    const std::uint32_t n = ips == nullptr ? 0 : ips->size();
    REQUIRE(
        n ==
        (quantized.document().interpolators() == nullptr ? 0 : quantized.document().interpolators()->size()));
    std::vector<const lower::TrackReport*> by_index(n, nullptr);
    for (const lower::TrackReport& t : report.tracks) by_index[t.interpolator] = &t;
    for (std::uint32_t i = 0; i < n; ++i) {
        const fb::Interpolator* ip = ips->Get(i);
        const std::uint32_t stride = rt::key_stride(exact, i);
        const lower::TrackReport* t = by_index[i];
        const bool q = t != nullptr && t->outcome == lower::TrackReport::Outcome::quantized;
        CHECK(quantized.document().interpolators()->Get(i)->quant_bits() == (q ? t->bits : 0));
        if (q)
            (is_rotation(ip->kind()) ? b.degrees : b.units) =
                std::max(is_rotation(ip->kind()) ? b.degrees : b.units, t->max_error);
        float a[rt::max_key_floats], c[rt::max_key_floats];
        for (std::uint32_t k = 0; stride > 0 && k < ip->key_count(); ++k) {
            REQUIRE(rt::key_value(exact, i, k, a));
            REQUIRE(rt::key_value(quantized, i, k, c));
            double e = 0;
            if (ip->kind() == fb::InterpolatorKind::QuatRot) {
                e = rotation_degrees(a, c);
            } else {
                for (std::uint32_t x = 0; x < stride; ++x)
                    e = std::max(e, std::fabs(double{a[x]} - double{c[x]}));
            }
            if (q) {
                CHECK(e <= t->max_error * (1 + 1e-9) + 1e-9);
            } else {
                CHECK(std::equal(a, a + stride, c));  // exact: the same floats
            }
        }
    }
    return b;
}

bool close(double a, double b, double bound) {
    return std::fabs(a - b) <= 2 * bound + 1e-5 * (1 + std::fabs(a));
}

// Plays both and compares what the player shows at every tick 0..120.
// Splines weigh each key's error by their basis (Catmull-Rom at most 1.25),
// hence twice the bound. (Rotations that follow a path or spin come from
// exact keys: such tracks are never quantized.)
void check_playback(const rt::Program& exact, const rt::Program& quantized, const Bounds& b,
                    const std::string& name) {
    auto pe = rt::Player::create(exact);
    auto pq = rt::Player::create(quantized);
    REQUIRE(pe.has_value());
    REQUIRE(pq.has_value());
    for (int tick = 0; tick <= 120; ++tick) {
        pe->advance_ticks(tick == 0 ? 0 : 1);
        pq->advance_ticks(tick == 0 ? 0 : 1);
        for (std::uint32_t t = 0; t < pe->target_count(); ++t) {
            const rt::TargetState& x = pe->target(t);
            const rt::TargetState& y = pq->target(t);
            INFO(name << " tick " << tick << " target " << t);
            CHECK(close(x.translation.x, y.translation.x, b.units));
            CHECK(close(x.translation.y, y.translation.y, b.units));
            CHECK(close(x.translation.z, y.translation.z, b.units));
            CHECK(close(x.scale.x, y.scale.x, b.units));
            CHECK(close(x.scale.y, y.scale.y, b.units));
            CHECK(close(x.scale.z, y.scale.z, b.units));
            const float qa[4] = {x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w};
            const float qb[4] = {y.rotation.x, y.rotation.y, y.rotation.z, y.rotation.w};
            CHECK(rotation_degrees(qa, qb) <= 2 * b.degrees + 1e-3);
            CHECK(x.visible == y.visible);
            CHECK(x.matrix_key == y.matrix_key);
            const auto ca = pe->colors(x), cb = pq->colors(y);
            REQUIRE(ca.size() == cb.size());
            for (std::size_t c = 0; c < ca.size(); ++c) {
                CHECK(close(ca[c].rgb.x, cb[c].rgb.x, b.units));
                CHECK(close(ca[c].rgb.y, cb[c].rgb.y, b.units));
                CHECK(close(ca[c].rgb.z, cb[c].rgb.z, b.units));
            }
            const auto ta = pe->trails(x), tb = pq->trails(y);
            REQUIRE(ta.size() == tb.size());
            for (std::size_t r = 0; r < ta.size(); ++r) {
                CHECK(ta[r].first == tb[r].first);
                CHECK(ta[r].last == tb[r].last);
                for (std::uint32_t p = 0; p + ta[r].first < ta[r].last; ++p) {
                    const rt::Vec3 u = pe->trail_point(ta[r], p), v = pq->trail_point(tb[r], p);
                    CHECK(close(u.x, v.x, b.units));
                    CHECK(close(u.y, v.y, b.units));
                    CHECK(close(u.z, v.z, b.units));
                }
            }
        }
    }
}

}  // namespace

TEST_CASE("quantize: every corpus case compiles quantized, opens, plays and stays within its bound") {
    const std::vector<fs::path> cases = corpus_cases();
    REQUIRE(cases.size() > 50);
    std::size_t quantized_tracks = 0, shipped_tracks = 0;
    for (const fs::path& path : cases) {
        const std::string xml = read(path);
        const std::string name = path.filename().string();
        const Compiled exact = compile(xml, lower::LowerOptions{});
        const rt::Program pe = open(exact.bytes);
        struct Mode {
            unsigned bits;
            std::optional<double> max_error;
            bool even_if_larger;
        };
        for (const Mode m : {Mode{16, std::nullopt, false}, Mode{16, std::nullopt, true},
                             Mode{8, std::nullopt, true}, Mode{16, 0.01, true}, Mode{4, 0.5, true}}) {
            INFO(name << " bits " << m.bits << " max error " << m.max_error.value_or(-1) << " even if larger "
                      << m.even_if_larger);
            const Compiled q = compile(xml, quantizing(m.bits, m.max_error, m.even_if_larger));
            CHECK(q.report.sections.total() == q.bytes.size());
            const rt::Program pq = open(q.bytes);
            const Bounds b = check_keys(pe, pq, q.report);
            if (m.max_error) {
                CHECK(b.units <= *m.max_error);
                CHECK(b.degrees <= *m.max_error);
            }
            for (const lower::TrackReport& t : q.report.tracks) {
                const bool done = t.outcome == lower::TrackReport::Outcome::quantized;
                if (m.even_if_larger && m.bits == 16 && !m.max_error) quantized_tracks += done ? 1 : 0;
                if (!m.even_if_larger) shipped_tracks += done ? 1 : 0;
                if (m.even_if_larger && !m.max_error) {  // every eligible track, but those kept exact by kind
                    CHECK(done != (t.outcome == lower::TrackReport::Outcome::follows_path ||
                                   t.outcome == lower::TrackReport::Outcome::spins));
                }
            }
            check_playback(pe, pq, b, name);
            if (!m.even_if_larger) CHECK(q.bytes.size() <= exact.bytes.size());
        }
    }
    CHECK(quantized_tracks > 50);
    CHECK(shipped_tracks > 0);  // the corpus's tracks are short: most are smaller as floats
}
