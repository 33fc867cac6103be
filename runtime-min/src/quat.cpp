// Quaternions (§6.9) and the modelling matrix (§6.8).
//
// Computed in double and stored in float. The rotation matrix of a unit
// quaternion is the standard one for column vectors, transposed for HOOPS's
// row vectors. squad follows §6.9 exactly: inner slerps without the
// hemisphere flip, normalised lerp when |dot| >= 0.95.
#include <cmath>
#include <numbers>

#include "hsfanim/rt/maths.h"

namespace hsfanim::rt {
namespace {

struct Qd {
    double x, y, z, w;
};

Qd d(const Quat& q) { return {q.x, q.y, q.z, q.w}; }
Quat f(const Qd& q) {
    return {static_cast<float>(q.x), static_cast<float>(q.y), static_cast<float>(q.z), static_cast<float>(q.w)};
}
Qd add(const Qd& a, const Qd& b) { return {a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w}; }
Qd scaled(const Qd& a, double k) { return {a.x * k, a.y * k, a.z * k, a.w * k}; }
double dotd(const Qd& a, const Qd& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
Qd muld(const Qd& a, const Qd& b) {
    return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
            a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}
Qd normd(const Qd& q) {
    const double l = std::sqrt(dotd(q, q));
    return l > 0 ? scaled(q, 1 / l) : Qd{0, 0, 0, 1};
}
Qd conj(const Qd& q) { return {-q.x, -q.y, -q.z, q.w}; }

// log of a unit quaternion: (theta * v, 0), theta = acos w.
Qd logq(const Qd& q) {
    const double w = std::fmax(-1.0, std::fmin(1.0, q.w));
    const double theta = std::acos(w);
    const double s = std::sin(theta);
    if (std::fabs(s) < 1e-12) return {0, 0, 0, 0};
    const double k = theta / s;
    return {q.x * k, q.y * k, q.z * k, 0};
}

Qd expq(const Qd& q) {
    const double theta = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    if (theta < 1e-12) return {0, 0, 0, 1};
    const double k = std::sin(theta) / theta;
    return {q.x * k, q.y * k, q.z * k, std::cos(theta)};
}

// A slerp is prepared once per pair of quaternions (the flip, the angle and
// its sine) and evaluated per s; slerpd is the two together, so a prepared
// segment gives exactly what slerp gives.
struct Prepared {
    Qd a, b;
    double omega = 0, sine = 0;
    bool lerp = true;
};

Prepared prepare(const Qd& a, Qd b, bool flip, double lerp_above) {
    double c = dotd(a, b);
    if (flip && c < 0) {
        b = scaled(b, -1);
        c = -c;
    }
    Prepared p{a, b};
    p.lerp = std::fabs(c) >= lerp_above;
    if (!p.lerp) {
        p.omega = std::acos(std::fmax(-1.0, std::fmin(1.0, c)));
        p.sine = std::sin(p.omega);
    }
    return p;
}

Qd at(const Prepared& p, double s) {
    if (p.lerp) return normd(add(scaled(p.a, 1 - s), scaled(p.b, s)));
    return add(scaled(p.a, std::sin((1 - s) * p.omega) / p.sine), scaled(p.b, std::sin(s * p.omega) / p.sine));
}

Qd slerpd(const Qd& a, const Qd& b, double s, bool flip, double lerp_above) { return at(prepare(a, b, flip, lerp_above), s); }

}  // namespace

double dot(const Quat& a, const Quat& b) { return dotd(d(a), d(b)); }
Quat mul(const Quat& a, const Quat& b) { return f(muld(d(a), d(b))); }
Quat normalized(const Quat& q) { return f(normd(d(q))); }
Quat negated(const Quat& q) { return {-q.x, -q.y, -q.z, -q.w}; }

Quat axis_angle(Vec3 axis, double degrees) {
    const double h = degrees * std::numbers::pi / 360.0;
    const double s = std::sin(h);
    return f({axis.x * s, axis.y * s, axis.z * s, std::cos(h)});
}

// The ends of a public Slerp are floats: the doubles of floats, and their
// negation, convert back exactly, so storing them as floats changes nothing.
Slerp prepare_slerp(const Quat& a, const Quat& b) {
    const Prepared p = prepare(d(a), d(b), true, 0.9995);
    return {a, f(p.b), p.omega, p.sine, p.lerp};
}
Quat slerp(const Slerp& segment, double s) {
    return f(at(Prepared{d(segment.a), d(segment.b), segment.omega, segment.sine, segment.lerp}, s));
}
Quat slerp(const Quat& a, const Quat& b, double s) { return slerp(prepare_slerp(a, b), s); }
Quat slerp_no_flip(const Quat& a, const Quat& b, double s) { return f(slerpd(d(a), d(b), s, false, 0.95)); }

Quat squad(const Quat& q0, const Quat& q1, const Quat& q2, const Quat& q3, double s) {
    const Qd a0 = d(q0), a1 = d(q1), a2 = d(q2), a3 = d(q3);
    auto control = [](const Qd& prev, const Qd& q, const Qd& next) {
        const Qd inv = conj(q);
        const Qd sum = add(logq(muld(inv, prev)), logq(muld(inv, next)));
        return muld(q, expq(scaled(sum, -0.25)));
    };
    const Qd c1 = control(a0, a1, a2);
    const Qd c2 = control(a1, a2, a3);
    const Qd outer = slerpd(a1, a2, s, false, 0.95);
    const Qd inner = slerpd(c1, c2, s, false, 0.95);
    return f(slerpd(outer, inner, 2 * s * (1 - s), false, 0.95));
}

Quat slerp_spins(const Quat& a, const Quat& b, double s, int spins) {
    const Qd qa = d(a), qb = d(b);
    const double omega = std::acos(std::fmax(-1.0, std::fmin(1.0, dotd(qa, qb))));
    if (std::fabs(omega) < 0.005) return a;
    const double phi = std::numbers::pi * spins * s;
    const double sn = std::sin(omega);
    return f(add(scaled(qa, std::sin((1 - s) * omega - phi) / sn), scaled(qb, std::sin(s * omega + phi) / sn)));
}

Quat rotation_between(Vec3 from, Vec3 to) {
    const double c = double{from.x} * to.x + double{from.y} * to.y + double{from.z} * to.z;
    const double cx = double{from.y} * to.z - double{from.z} * to.y;
    const double cy = double{from.z} * to.x - double{from.x} * to.z;
    const double cz = double{from.x} * to.y - double{from.y} * to.x;
    if (c < -0.999999) {
        // Opposite: half a turn about any axis perpendicular to `from`.
        Qd axis = std::fabs(from.x) < 0.9 ? Qd{0, from.z, -from.y, 0} : Qd{-from.z, 0, from.x, 0};
        axis = normd({axis.x, axis.y, axis.z, 0});
        return f({axis.x, axis.y, axis.z, 0});
    }
    return f(normd({cx, cy, cz, 1 + c}));
}

double angle_degrees(const Quat& q) {
    const double w = std::fmax(-1.0, std::fmin(1.0, double{q.w}));
    return 2 * std::acos(w) * 180.0 / std::numbers::pi;
}

Mat4 compose(Vec3 t, const Quat& q, Vec3 s, Vec3 c) {
    const double x = q.x, y = q.y, z = q.z, w = q.w;
    // Column-vector rotation matrix r[i][j]; rows of the row-vector form are its columns.
    const double r[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                            {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                            {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
    const double sc[3] = {s.x, s.y, s.z};
    const double cc[3] = {c.x, c.y, c.z};
    const double tt[3] = {t.x, t.y, t.z};
    Mat4 m;
    // Linear part L = S * R^T (row vectors): L[i][j] = s_i * r[j][i].
    double l[3][3];
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) l[i][j] = sc[i] * r[j][i];
    }
    for (int i = 0; i < 3; ++i) {
        for (int j = 0; j < 3; ++j) m.m[i * 4 + j] = static_cast<float>(l[i][j]);
    }
    // Translation: -C * L + C + t.
    for (int j = 0; j < 3; ++j) {
        double v = cc[j] + tt[j];
        for (int i = 0; i < 3; ++i) v -= cc[i] * l[i][j];
        m.m[12 + j] = static_cast<float>(v);
    }
    return m;
}

Vec3 transform(const Mat4& m, Vec3 p) {
    const double v[3] = {p.x, p.y, p.z};
    double o[3];
    for (int j = 0; j < 3; ++j) {
        o[j] = m.m[12 + j];
        for (int i = 0; i < 3; ++i) o[j] += v[i] * m.m[i * 4 + j];
    }
    return {static_cast<float>(o[0]), static_cast<float>(o[1]), static_cast<float>(o[2])};
}

}  // namespace hsfanim::rt
