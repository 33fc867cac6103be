// runtime-min time mapping (runtime-min/include/hsfanim/rt/clock.h): values by hand.
#include "hsfanim/rt/clock.h"
#include "hsfanim/rt/ticks.h"

#include <doctest/doctest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace rt = hsfanim::rt;
using doctest::Approx;

TEST_CASE("rt: tick to interval and fraction (reference 6.1)") {
    const std::array<std::uint32_t, 4> t_items{0, 2, 8, 12};
    const rt::Ticks t = rt::Ticks::plain(t_items);
    rt::TimelinePos p = rt::locate(t, 0);
    CHECK(!p.before);
    CHECK(p.k == 0);
    CHECK(p.f == Approx(0));
    p = rt::locate(t, 2);  // an exact tick: the previous interval, finished
    CHECK(p.k == 0);
    CHECK(p.f == Approx(1));
    p = rt::locate(t, 5);  // (5 - 2) / (8 - 2)
    CHECK(p.k == 1);
    CHECK(p.f == Approx(0.5));
    p = rt::locate(t, 12);
    CHECK(p.k == 2);
    CHECK(p.f == Approx(1));
    p = rt::locate(t, 14);  // past the end: the last interval (4 ticks) extended, x = 3 + 2/4
    CHECK(p.x() == Approx(3.5));
    const std::array<std::uint32_t, 2> late_items{5, 10};
    const rt::Ticks late = rt::Ticks::plain(late_items);
    CHECK(rt::locate(late, 3).before);
    // Any hint gives the same answer.
    for (std::uint32_t h = 0; h < 6; ++h) CHECK(rt::locate(t, 9, h).x() == Approx(2.25));
}

TEST_CASE("rt: timeline position to tick") {
    const std::array<std::uint32_t, 4> t_items{0, 2, 8, 12};
    const rt::Ticks t = rt::Ticks::plain(t_items);
    CHECK(rt::time_of(t, 0.5) == Approx(1));
    CHECK(rt::time_of(t, 1.5) == Approx(5));
    CHECK(rt::time_of(t, 3.5) == Approx(14));  // extended: 12 + 0.5 * 4
}

TEST_CASE("rt: keys per tick (DECISIONS 4)") {
    // 8 keys on 4 ticks: key j at position j / 2.
    rt::KeySegment s = rt::key_segment(0.5, 8, 2);  // key 1 exactly: segment 0 finished
    CHECK(s.k == 0);
    CHECK(s.s == Approx(1));
    s = rt::key_segment(0.75, 8, 2);  // y = 1.5
    CHECK(s.k == 1);
    CHECK(s.s == Approx(0.5));
    s = rt::key_segment(3.5, 8, 2);  // y = 7 = the last key
    CHECK(s.k == 6);
    CHECK(s.s == Approx(1));
    CHECK(rt::key_segment(3.6, 8, 2).last);
    // Fewer keys than ticks: clamps at the last key.
    CHECK(rt::key_segment(2.5, 3, 1).last);
    CHECK(rt::key_segment(0, 3, 1).k == 0);
}

// key_segment as it was written first, with libm's round and ceil: the
// player's faster one must give exactly this, bit for bit.
rt::KeySegment key_segment_with_libm(double x, std::uint32_t key_count, std::uint32_t keys_per_tick) {
    rt::KeySegment out;
    if (key_count <= 1) {
        out.last = true;
        return out;
    }
    double y = x * keys_per_tick;
    const double nearest = std::round(y);
    if (std::fabs(y - nearest) < 1e-9) y = nearest;
    if (y <= 0) return out;
    const double last = key_count - 1;
    if (y > last) {
        out.k = key_count - 1;
        out.last = true;
        out.s = 1;
        return out;
    }
    const double c = std::ceil(y) - 1;
    out.k = static_cast<std::uint32_t>(c);
    out.s = y - c;
    return out;
}

TEST_CASE("rt: key_segment is exactly the libm formula, at and near every key") {
    std::uint64_t mismatches = 0, cases = 0;
    for (const std::uint32_t keys : {2U, 3U, 50U, 1000U, 4000000U}) {
        for (const std::uint32_t per_tick : {1U, 2U, 3U, 7U}) {
            const double end = static_cast<double>(keys) / per_tick + 2;
            for (double base = -2; base < end; base += base < 60 ? 0.25 : end / 97) {
                for (const double d : {0.0, 1e-12, -1e-12, 5e-10, -5e-10, 1e-9, -1e-9, 2e-9, -2e-9, 1e-7, 0.5, 1.0 / 3}) {
                    const double x = base + d;
                    const rt::KeySegment a = rt::key_segment(x, keys, per_tick);
                    const rt::KeySegment b = key_segment_with_libm(x, keys, per_tick);
                    ++cases;
                    if (a.k != b.k || a.s != b.s || a.last != b.last) ++mismatches;
                }
            }
        }
    }
    CHECK(cases > 30000);
    CHECK(mismatches == 0);
    CHECK(rt::key_segment(1, 1, 1).last);
}

TEST_CASE("rt: loop, ping-pong and finishing") {
    const std::array<std::uint32_t, 2> t_items{0, 10};
    const rt::Ticks t = rt::Ticks::plain(t_items);
    // Once: finished at the end, resting there.
    rt::Phase p = rt::phase(5, t, 10, 0, false, 0, 0);
    CHECK(p.position == Approx(5));
    CHECK(!p.finished);
    p = rt::phase(10, t, 10, 0, false, 0, 0);
    CHECK(p.finished);
    CHECK(p.position == Approx(10));
    // Forever: 25 -> 5.
    p = rt::phase(25, t, 10, 1, false, 0, 0);
    CHECK(!p.finished);
    CHECK(p.position == Approx(5));
    // Twice: 15 -> 5, 20 finished.
    CHECK(rt::phase(15, t, 10, 2, false, 0, 0).position == Approx(5));
    CHECK(rt::phase(20, t, 10, 2, false, 0, 0).finished);
    // Ping-pong once: forward 0..10, backward 10..20; 15 -> 5, 20 finished at 0.
    CHECK(rt::phase(15, t, 10, 0, true, 0, 0).position == Approx(5));
    p = rt::phase(20, t, 10, 0, true, 0, 0);
    CHECK(p.finished);
    CHECK(p.position == Approx(0));
    // Ping-pong forever: 32 -> 12 in the cycle -> 8 on the way back.
    CHECK(rt::phase(32, t, 10, 1, true, 0, 0).position == Approx(8));
    // Not started before its start.
    CHECK(!rt::phase(-1, t, 10, 0, false, 0, 0).started);
    // AccelTime 2, DecelTime 2 on 10 ticks: 1 -> 0.3125 (see the trapezoid test).
    CHECK(rt::phase(1, t, 10, 0, false, 2, 2).position == Approx(0.3125));
}

TEST_CASE("rt: a cycle runs from the first tick, not from tick 0 (reference 6.3 [Q] not copied)") {
    // Timeline 5 15: a cycle is 10 ticks, 5..15; before 5 on the way in nothing applies.
    const std::array<std::uint32_t, 2> t_items{5, 15};
    const rt::Ticks t = rt::Ticks::plain(t_items);
    rt::Phase p = rt::phase(3, t, 15, 1, false, 0, 0);
    CHECK(!p.finished);
    CHECK(p.position == Approx(3));  // below t_0: locate says `before`
    CHECK(rt::phase(12, t, 15, 1, false, 0, 0).position == Approx(12));
    // 17 = 5 + 10 + 2: the second cycle, 2 ticks in: 7 (HOOPS: 17 mod 15 = 2, dead).
    CHECK(rt::phase(17, t, 15, 1, false, 0, 0).position == Approx(7));
    // Twice: finished at 5 + 2 * 10 = 25, resting at 15.
    CHECK(!rt::phase(24.5, t, 15, 2, false, 0, 0).finished);
    p = rt::phase(25, t, 15, 2, false, 0, 0);
    CHECK(p.finished);
    CHECK(p.position == Approx(15));
    // Ping-pong once: 5..15 forward, 15..5 back; 22 = 5 + 17 -> 17 into a 20-tick cycle -> 15 - 7 = 8.
    CHECK(rt::phase(22, t, 15, 0, true, 0, 0).position == Approx(8));
    p = rt::phase(25, t, 15, 0, true, 0, 0);
    CHECK(p.finished);
    CHECK(p.position == Approx(5));  // back at its start
    // One tick only: finished at it.
    const std::array<std::uint32_t, 1> one_items{4};
    const rt::Ticks one = rt::Ticks::plain(one_items);
    CHECK(!rt::phase(3, one, 4, 0, false, 0, 0).finished);
    CHECK(rt::phase(4, one, 4, 0, false, 0, 0).finished);
}

TEST_CASE("rt: AccelTime and DecelTime shape the first and the last interval only (DECISIONS 5.3)") {
    // Ticks 0 10 20 30, AccelTime 4, DecelTime 10.
    const std::array<std::uint32_t, 4> t_items{0, 10, 20, 30};
    const rt::Ticks t = rt::Ticks::plain(t_items);
    // First interval, 10 ticks, accelerating for 4: peak speed v = 10 / (10 - 2) = 1.25;
    // at u = 2 (accelerating): v u^2 / (2 * 4) = 1.25 * 4 / 8 = 0.625;
    // at u = 6 (cruising): v (u - 2) = 1.25 * 4 = 5.
    CHECK(rt::ease_ends(2, t, 30, 4, 10) == Approx(0.625));
    CHECK(rt::ease_ends(6, t, 30, 4, 10) == Approx(5));
    CHECK(rt::ease_ends(10, t, 30, 4, 10) == Approx(10));
    // The middle interval is untouched.
    CHECK(rt::ease_ends(15, t, 30, 4, 10) == Approx(15));
    // Last interval 20..30, decelerating over all of it: v = 10 / (10 - 5) = 2;
    // at u = 5 (w = 5 left): 10 - 2 * 25 / 20 = 7.5, so tick 27.5.
    CHECK(rt::ease_ends(25, t, 30, 4, 10) == Approx(27.5));
    // Longer than its interval: clamped to it (DecelTime 40 acts as 10).
    CHECK(rt::ease_ends(25, t, 30, 0, 40) == Approx(27.5));
    // phase applies it within the cycle (the old whole-cycle profile gave 30 / 23 * 13 = 16.96 at 15).
    CHECK(rt::phase(15, t, 30, 0, false, 4, 10).position == Approx(15));
    CHECK(rt::phase(2, t, 30, 0, false, 4, 10).position == Approx(0.625));
}

TEST_CASE("rt: packed ticks read and search as plain ones (schema: Packed ticks)") {
    // 0 2 8 12 from base 100 in 4 bits: 100 102 108 112; records 0, 2, 8, 12.
    const std::array<std::uint8_t, 2> packed{0x20, 0xc8};
    const rt::Ticks t = rt::Ticks::packed(packed.data(), 4, 100, 4);
    REQUIRE(t.size() == 4);
    CHECK(t[0] == 100);
    CHECK(t[1] == 102);
    CHECK(t[2] == 108);
    CHECK(t.back() == 112);
    CHECK(t.lower_bound(1, 105) == 2);
    CHECK(t.lower_bound(1, 102) == 1);
    CHECK(t.lower_bound(0, 200) == 4);
    const std::array<std::uint32_t, 4> plain_items{100, 102, 108, 112};
    const rt::Ticks plain = rt::Ticks::plain(plain_items);
    for (const double r : {99.0, 100.0, 101.0, 105.5, 112.0, 130.0}) {
        const rt::TimelinePos a = rt::locate(t, r), b = rt::locate(plain, r);
        CHECK(a.before == b.before);
        CHECK(a.k == b.k);
        CHECK(a.f == b.f);
    }
    CHECK(rt::time_of(t, 1.5) == rt::time_of(plain, 1.5));
}

TEST_CASE("rt: packed ticks of every width read as their bits, up to the stream's last byte") {
    // A stream of exactly ceil(count * bits / 8) bytes, as T3 requires: the
    // reader loads 8 bytes at a time where they lie inside it, bytes at the end.
    for (unsigned bits = 1; bits <= 32; ++bits) {
        const std::uint32_t count = 37;
        std::vector<std::uint8_t> packed((std::uint64_t{count} * bits + 7) / 8);
        std::vector<std::uint32_t> want(count);
        std::uint64_t x = 0x9e3779b97f4a7c15ULL * bits;
        for (std::uint32_t j = 0; j < count; ++j) {
            x = x * 6364136223846793005ULL + 1442695040888963407ULL;
            const std::uint32_t v = static_cast<std::uint32_t>(x >> 32) & static_cast<std::uint32_t>((std::uint64_t{1} << bits) - 1);
            want[j] = 5 + v;
            for (unsigned b = 0; b < bits; ++b) {
                const std::uint64_t at = std::uint64_t{j} * bits + b;
                if (((v >> b) & 1U) != 0) packed[at / 8] = static_cast<std::uint8_t>(packed[at / 8] | (1U << (at % 8)));
            }
        }
        const rt::Ticks t = rt::Ticks::packed(packed.data(), count, 5, bits);
        for (std::uint32_t j = 0; j < count; ++j) CHECK_MESSAGE(t[j] == want[j], "bits " << bits << " tick " << j);
    }
}

namespace {

// `values` packed in `bits` each, as T3 lays them out (exactly ceil(n * bits / 8) bytes).
std::vector<std::uint8_t> pack_ticks(const std::vector<std::uint32_t>& values, unsigned bits) {
    std::vector<std::uint8_t> packed((values.size() * bits + 7) / 8);
    for (std::size_t j = 0; j < values.size(); ++j) {
        for (unsigned b = 0; b < bits; ++b) {
            const std::uint64_t at = std::uint64_t{j} * bits + b;
            if (((values[j] >> b) & 1U) != 0) packed[at / 8] = static_cast<std::uint8_t>(packed[at / 8] | (1U << (at % 8)));
        }
    }
    return packed;
}

// T1 read tick by tick through operator[]: what increase_up_to must answer.
bool increase_by_index(const rt::Ticks& t, std::uint32_t max) {
    for (std::size_t k = 0; k < t.size(); ++k) {
        if (t[k] > max || (k > 0 && t[k] <= t[k - 1])) return false;
    }
    return true;
}

}  // namespace

TEST_CASE("rt: increase_up_to answers T1 as the ticks read one by one do, at every width and position") {
    for (unsigned bits = 2; bits <= 32; ++bits) {
        const std::uint64_t top = (std::uint64_t{1} << bits) - 1;
        const auto n = static_cast<std::uint32_t>(std::min<std::uint64_t>(29, top + 1));
        std::vector<std::uint32_t> fields(n);  // increasing from 0 to top
        for (std::uint32_t j = 0; j < n; ++j) fields[j] = static_cast<std::uint32_t>(j * top / (n - 1));
        const std::vector<std::uint8_t> packed = pack_ticks(fields, bits);
        const std::uint32_t base = bits == 32 ? 0 : 7;  // 7 + a 32-bit top would wrap
        const rt::Ticks t = rt::Ticks::packed(packed.data(), n, base, bits);
        const std::uint32_t last = t.back();
        CHECK_MESSAGE(t.increase_up_to(last), "bits " << bits);
        CHECK_MESSAGE(!t.increase_up_to(last - 1), "bits " << bits);
        CHECK(t.increase_up_to(last) == increase_by_index(t, last));
        // A tick equal to the one before, at every position: the 64-bit loads and the tail alike.
        for (std::uint32_t j = 1; j < n; ++j) {
            std::vector<std::uint32_t> broken = fields;
            broken[j] = broken[j - 1];
            const std::vector<std::uint8_t> bytes = pack_ticks(broken, bits);
            const rt::Ticks b = rt::Ticks::packed(bytes.data(), n, base, bits);
            CHECK_MESSAGE(!b.increase_up_to(0xffffffffU), "bits " << bits << " tick " << j);
            CHECK(b.increase_up_to(0xffffffffU) == increase_by_index(b, 0xffffffffU));
        }
    }
    // A base that wraps: base + field is taken modulo 2^32, as operator[] takes it.
    const std::vector<std::uint8_t> wrap = pack_ticks({0, 1, 2}, 8);
    const rt::Ticks w = rt::Ticks::packed(wrap.data(), 3, 0xffffffffU, 8);
    CHECK(w.increase_up_to(0xffffffffU) == increase_by_index(w, 0xffffffffU));
    CHECK(!w.increase_up_to(0xffffffffU));
    // Plain ticks: the same answers.
    const std::array<std::uint32_t, 4> up{1, 5, 9, 12}, flat{1, 5, 5, 12};
    CHECK(rt::Ticks::plain(up).increase_up_to(12));
    CHECK(!rt::Ticks::plain(up).increase_up_to(11));
    CHECK(!rt::Ticks::plain(flat).increase_up_to(100));
    CHECK(rt::Ticks::plain(std::span<const std::uint32_t>()).increase_up_to(0));
}
