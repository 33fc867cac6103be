// Rotation as Euler angles (compiler/tool/plot/channels.h).
#include "plot/channels.h"

#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "hsfanim/rt/maths.h"

using namespace hsfanim;
using tool::plot::euler_degrees;
using tool::plot::unwrap_degrees;

TEST_CASE("euler_degrees: a turn about one axis is that angle alone") {
    const rt::Vec3 door = euler_degrees(rt::axis_angle({0, 1, 0}, 90));
    CHECK(door.x == doctest::Approx(0).epsilon(1e-4));
    CHECK(door.y == doctest::Approx(90).epsilon(1e-4));
    CHECK(door.z == doctest::Approx(0).epsilon(1e-4));
    const rt::Vec3 wheel = euler_degrees(rt::axis_angle({0, 0, 1}, -150));
    CHECK(wheel.x == doctest::Approx(0).epsilon(1e-4));
    CHECK(wheel.y == doctest::Approx(0).epsilon(1e-4));
    CHECK(wheel.z == doctest::Approx(-150).epsilon(1e-4));
    const rt::Vec3 nod = euler_degrees(rt::axis_angle({1, 0, 0}, 30));
    CHECK(nod.x == doctest::Approx(30).epsilon(1e-4));
    CHECK(nod.y == doctest::Approx(0).epsilon(1e-4));
    CHECK(nod.z == doctest::Approx(0).epsilon(1e-4));
    const rt::Vec3 none = euler_degrees(rt::Quat{});
    CHECK(none.x == 0);
    CHECK(none.y == 0);
    CHECK(none.z == 0);
}

TEST_CASE("euler_degrees: R = Ry Rx Rz comes back as its three angles") {
    // rt::mul(a, b) is a * b, b applied first: qy * qx * qz applies roll, pitch, then yaw.
    const rt::Quat q = rt::mul(rt::mul(rt::axis_angle({0, 1, 0}, 40), rt::axis_angle({1, 0, 0}, 20)),
                               rt::axis_angle({0, 0, 1}, 10));
    const rt::Vec3 e = euler_degrees(q);
    CHECK(e.x == doctest::Approx(20).epsilon(1e-4));
    CHECK(e.y == doctest::Approx(40).epsilon(1e-4));
    CHECK(e.z == doctest::Approx(10).epsilon(1e-4));
}

TEST_CASE("unwrap_degrees: steps over 180 degrees continue the turn") {
    std::vector<double> v{0, -150, 60, -90, std::numeric_limits<double>::quiet_NaN(), 120};
    unwrap_degrees(v);
    CHECK(v[0] == 0);
    CHECK(v[1] == -150);
    CHECK(v[2] == -300);
    CHECK(v[3] == -450);
    CHECK(std::isnan(v[4]));
    CHECK(v[5] == -600);
}
