// runtime-min maths (runtime-min/include/hsfanim/rt/maths.h): every expected
// value is worked out by hand in the comment above its check.
#include "hsfanim/rt/maths.h"

#include <doctest/doctest.h>

#include <cmath>
#include <initializer_list>

namespace rt = hsfanim::rt;
using doctest::Approx;

TEST_CASE("rt: ease curve E(0) = 0, E(0.5) = 0.5, E(1) = 1") {
    CHECK(rt::ease(0) == Approx(0));
    CHECK(rt::ease(0.5) == Approx(0.5));
    CHECK(rt::ease(1) == Approx(1));
    // f = 0.25 is in the acceleration phase: m f^2 / (2a), m = 2 / 1.02 = 1.9607843,
    // 1.9607843 * 0.0625 / 0.98 = 0.1250500.
    CHECK(rt::ease(0.25) == Approx(0.12505).epsilon(1e-4));
    // Symmetric: E(0.75) = 1 - E(0.25).
    CHECK(rt::ease(0.75) == Approx(1 - 0.12505).epsilon(1e-4));
}

TEST_CASE("rt: trapezoidal velocity profile of AccelTime/DecelTime") {
    // length 10, accel 2, decel 2: peak v = 10 / (10 - 1 - 1) = 1.25.
    CHECK(rt::trapezoid(0, 10, 2, 2) == Approx(0));
    CHECK(rt::trapezoid(1, 10, 2, 2) == Approx(0.3125));  // v u^2 / (2a) = 1.25 / 4
    CHECK(rt::trapezoid(5, 10, 2, 2) == Approx(5));       // v (u - a/2) = 1.25 * 4
    CHECK(rt::trapezoid(9, 10, 2, 2) == Approx(9.6875));  // 10 - v w^2 / (2d) = 10 - 0.3125
    CHECK(rt::trapezoid(10, 10, 2, 2) == Approx(10));
    CHECK(rt::trapezoid(3, 10, 0, 0) == Approx(3));
}

TEST_CASE("rt: Hermite through two keys is linear") {
    // p_prev = p_k, p_next = p_{k+1} at the ends; Catmull-Rom gives 5 and 5,
    // the timing correction 2 * 5 / (0 + 5) = 2 makes both the chord, 10.
    const rt::Tangents t = rt::kb_tangents(0, 0, 10, 10, {}, {}, 0, 5, 0, true);
    CHECK(t.out == Approx(10));
    CHECK(t.in == Approx(10));
    for (double s : {0.0, 0.1, 0.3, 0.5, 0.9, 1.0}) CHECK(rt::hermite(0, 10, t.out, t.in, s) == Approx(10 * s));
}

TEST_CASE("rt: Catmull-Rom tangents with the timing correction of reference 6.6") {
    // Keys 0, 10, 30 at ticks 0, 10, 20; segment 0: T1 = (10 - 0) / 2 * 2*10/(0+10) = 10,
    // T2 = (30 - 0) / 2 * 2*10/(10+10) = 15; at s = 0.5: 0.5*0 + 0.5*10 + 0.125*10 - 0.125*15 = 4.375.
    const rt::Tangents t = rt::kb_tangents(0, 0, 10, 30, {}, {}, 0, 10, 10, true);
    CHECK(t.out == Approx(10));
    CHECK(t.in == Approx(15));
    CHECK(rt::hermite(0, 10, t.out, t.in, 0.5) == Approx(4.375));
}

TEST_CASE("rt: Kochanek-Bartels tension, continuity, bias") {
    // Tension 1 zeroes both tangents: smoothstep, 3s^2 - 2s^3 = 0.15625 at 0.25.
    const rt::Tangents tight = rt::kb_tangents(0, 0, 10, 30, {1, 0, 0}, {1, 0, 0}, 0, 10, 10, false);
    CHECK(tight.out == Approx(0));
    CHECK(tight.in == Approx(0));
    CHECK(rt::hermite(0, 10, tight.out, tight.in, 0.25) == Approx(1.5625));
    // Bias 1 at key k: out = (1+1)/2 (p1 - p0) + 0 = p1 - p0 = 10 (with p0 = -10).
    const rt::Tangents biased = rt::kb_tangents(-10, 0, 10, 30, {0, 0, 1}, {}, 10, 10, 10, false);
    CHECK(biased.out == Approx(10));
    // Continuity 1 at key k+1: in = 0 * (p2 - p1) + 2/2 * (p3 - p2) = 20.
    const rt::Tangents cont = rt::kb_tangents(-10, 0, 10, 30, {}, {0, 1, 0}, 10, 10, 10, false);
    CHECK(cont.in == Approx(20));
    // 0 0 0 is Catmull-Rom: (10 - -10) / 2 = 10, (30 - 0) / 2 = 15.
    const rt::Tangents cr = rt::kb_tangents(-10, 0, 10, 30, {}, {}, 10, 10, 10, true);
    CHECK(cr.out == Approx(10));
    CHECK(cr.in == Approx(15));
}

TEST_CASE("rt: slerp halfway between identity and 90 degrees about z is 45 degrees") {
    const rt::Quat id{0, 0, 0, 1};
    const rt::Quat z90{0, 0, static_cast<float>(std::sqrt(0.5)), static_cast<float>(std::sqrt(0.5))};
    const rt::Quat h = rt::slerp(id, z90, 0.5);
    // 45 degrees about z: (0, 0, sin 22.5, cos 22.5) = (0, 0, 0.3826834, 0.9238795).
    CHECK(h.x == Approx(0));
    CHECK(h.y == Approx(0));
    CHECK(h.z == Approx(0.3826834));
    CHECK(h.w == Approx(0.9238795));
    // The sign fix: the negated key gives the same rotation.
    const rt::Quat n = rt::slerp(id, rt::negated(z90), 0.5);
    CHECK(n.z == Approx(0.3826834));
    CHECK(n.w == Approx(0.9238795));
}

TEST_CASE("rt: a prepared slerp gives exactly what slerp gives") {
    const rt::Quat a{0.1F, -0.7F, 0.2F, 0.68F};
    const rt::Quat far{-0.5F, 0.5F, 0.5F, -0.5F};         // dot < 0: the sign fix
    const rt::Quat near{0.1001F, -0.7F, 0.2F, 0.6799F};  // dot >= 0.9995: the normalised lerp
    for (const rt::Quat& b : {far, near, a}) {
        const rt::Slerp p = rt::prepare_slerp(a, b);
        for (const double s : {0.0, 0.125, 1.0 / 3, 0.5, 0.999, 1.0}) {
            const rt::Quat x = rt::slerp(p, s), y = rt::slerp(a, b, s);
            CHECK(x.x == y.x);
            CHECK(x.y == y.y);
            CHECK(x.z == y.z);
            CHECK(x.w == y.w);
        }
    }
}

TEST_CASE("rt: axis-angle and extra spins") {
    const rt::Quat q = rt::axis_angle({0, 0, 1}, 90);
    CHECK(q.z == Approx(std::sqrt(0.5)));
    CHECK(q.w == Approx(std::sqrt(0.5)));
    // [es 1] from identity to 90 degrees at s = 0.5: Omega = pi/4, phi = pi/2;
    // weights sin(pi/8 - pi/2)/sin(pi/4) = -1.3065630, sin(5pi/8)/sin(pi/4) = 1.3065630:
    // w = -1.3065630 + 1.3065630 * 0.7071068 = -0.3826834, z = 0.9238795: 225 degrees.
    const rt::Quat s = rt::slerp_spins({0, 0, 0, 1}, q, 0.5, 1);
    CHECK(s.z == Approx(0.9238795));
    CHECK(s.w == Approx(-0.3826834));
    CHECK(rt::angle_degrees(s) == Approx(225));
    // Identical keys: spins do nothing (reference 6.9).
    CHECK(rt::slerp_spins(q, q, 0.3, 2).w == Approx(q.w));
}

TEST_CASE("rt: squad passes through its keys") {
    const rt::Quat a{0, 0, 0, 1};
    const rt::Quat b = rt::axis_angle({0, 0, 1}, 90);
    const rt::Quat c = rt::axis_angle({0, 0, 1}, 180);
    const rt::Quat s0 = rt::squad(a, a, b, c, 0);
    const rt::Quat s1 = rt::squad(a, a, b, c, 1);
    CHECK(s0.w == Approx(1));
    CHECK(s1.z == Approx(b.z));
    CHECK(s1.w == Approx(b.w));
    // Evenly spaced keys about one axis: squad stays on the axis and is monotonic.
    const rt::Quat m = rt::squad(a, a, b, c, 0.5);
    CHECK(m.x == Approx(0));
    CHECK(m.y == Approx(0));
    CHECK(rt::angle_degrees(m) > 0);
    CHECK(rt::angle_degrees(m) < 90);
}

TEST_CASE("rt: composed matrix rotates and scales about the pivot") {
    const rt::Quat z90 = rt::axis_angle({0, 0, 1}, 90);
    const rt::Mat4 m = rt::compose({0, 0, 0}, z90, {1, 1, 1}, {1, 0, 0});
    // The centre stays; (2,0,0) is 1 right of it and turns to 1 above it: (1,1,0).
    const rt::Vec3 c = rt::transform(m, {1, 0, 0});
    CHECK(c.x == Approx(1));
    CHECK(c.y == Approx(0));
    const rt::Vec3 p = rt::transform(m, {2, 0, 0});
    CHECK(p.x == Approx(1));
    CHECK(p.y == Approx(1));
    // Scale 2 about the centre first, then rotate, then translate by (0,0,5): (1,2,5).
    const rt::Mat4 s = rt::compose({0, 0, 5}, z90, {2, 2, 2}, {1, 0, 0});
    const rt::Vec3 q = rt::transform(s, {2, 0, 0});
    CHECK(q.x == Approx(1));
    CHECK(q.y == Approx(2));
    CHECK(q.z == Approx(5));
    // Row-vector layout: translation in 12..14.
    const rt::Mat4 t = rt::compose({3, 4, 5}, {0, 0, 0, 1}, {1, 1, 1}, {7, 8, 9});
    CHECK(t.m[12] == Approx(3));
    CHECK(t.m[13] == Approx(4));
    CHECK(t.m[14] == Approx(5));
}

TEST_CASE("rt: rotation between two directions") {
    const rt::Quat q = rt::rotation_between({0, 1, 0}, {1, 0, 0});
    // +Y onto +X is -90 degrees about z: (0, 0, -sin 45, cos 45).
    CHECK(q.z == Approx(-std::sqrt(0.5)));
    CHECK(q.w == Approx(std::sqrt(0.5)));
    const rt::Quat o = rt::rotation_between({0, 1, 0}, {0, -1, 0});
    CHECK(rt::angle_degrees(o) == Approx(180));
}
