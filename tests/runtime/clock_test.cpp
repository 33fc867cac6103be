// runtime-min time mapping (runtime-min/include/hsfanim/rt/clock.h): values by hand.
#include "hsfanim/rt/clock.h"

#include <doctest/doctest.h>

#include <array>
#include <cstdint>

namespace rt = hsfanim::rt;
using doctest::Approx;

TEST_CASE("rt: tick to interval and fraction (reference 6.1)") {
    const std::array<std::uint32_t, 4> t{0, 2, 8, 12};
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
    const std::array<std::uint32_t, 2> late{5, 10};
    CHECK(rt::locate(late, 3).before);
    // Any hint gives the same answer.
    for (std::uint32_t h = 0; h < 6; ++h) CHECK(rt::locate(t, 9, h).x() == Approx(2.25));
}

TEST_CASE("rt: timeline position to tick") {
    const std::array<std::uint32_t, 4> t{0, 2, 8, 12};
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

TEST_CASE("rt: loop, ping-pong and finishing") {
    // Once: finished at the end, resting there.
    rt::Phase p = rt::phase(5, 10, 0, false, 0, 0);
    CHECK(p.position == Approx(5));
    CHECK(!p.finished);
    p = rt::phase(10, 10, 0, false, 0, 0);
    CHECK(p.finished);
    CHECK(p.position == Approx(10));
    // Forever: 25 -> 5.
    p = rt::phase(25, 10, 1, false, 0, 0);
    CHECK(!p.finished);
    CHECK(p.position == Approx(5));
    // Twice: 15 -> 5, 20 finished.
    CHECK(rt::phase(15, 10, 2, false, 0, 0).position == Approx(5));
    CHECK(rt::phase(20, 10, 2, false, 0, 0).finished);
    // Ping-pong once: forward 0..10, backward 10..20; 15 -> 5, 20 finished at 0.
    CHECK(rt::phase(15, 10, 0, true, 0, 0).position == Approx(5));
    p = rt::phase(20, 10, 0, true, 0, 0);
    CHECK(p.finished);
    CHECK(p.position == Approx(0));
    // Ping-pong forever: 32 -> 12 in the cycle -> 8 on the way back.
    CHECK(rt::phase(32, 10, 1, true, 0, 0).position == Approx(8));
    // Not started before its start.
    CHECK(!rt::phase(-1, 10, 0, false, 0, 0).started);
    // AccelTime 2, DecelTime 2 on 10 ticks: 1 -> 0.3125 (see the trapezoid test).
    CHECK(rt::phase(1, 10, 0, false, 2, 2).position == Approx(0.3125));
}
