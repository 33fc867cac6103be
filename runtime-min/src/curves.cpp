// Scalar curves: ease (§6.5), the trapezoidal velocity profile of
// AccelTime/DecelTime (DECISIONS §5.3), Hermite and Kochanek-Bartels (§6.6).
//
// Kochanek-Bartels: the standard tangent formulas
//   out_k = (1-t)(1+c)(1+b)/2 * (p_k - p_{k-1}) + (1-t)(1-c)(1-b)/2 * (p_{k+1} - p_k)
//   in_k+1 = (1-t)(1-c)(1+b)/2 * (p_{k+1} - p_k) + (1-t)(1+c)(1-b)/2 * (p_{k+2} - p_{k+1})
// (t c b of the key the tangent belongs to), then the timing correction of
// §6.6: out *= 2 d1 / (d0 + d1), in *= 2 d1 / (d1 + d2), durations 0 outside
// the keys, so that at the ends the tangent is the chord (two keys: linear).
#include <algorithm>
#include <cmath>

#include "hsfanim/rt/maths.h"

namespace hsfanim::rt {

double ease(double f) {
    constexpr double a = 0.49;
    constexpr double b = 0.02;
    constexpr double c = 0.49;
    constexpr double m = 2.0 / (a + 2 * b + c);
    double e = 0;
    if (f <= 0) return 0;
    if (f <= a) {
        e = m * f * f / (2 * a);
    } else if (f <= a + b) {
        e = m * a / 2 + m * (f - a);
    } else {
        const double u = f - a - b;
        e = m * a / 2 + m * b + m * u * (1 - u / (2 * c));
    }
    return std::min(e, 1.0);
}

double trapezoid(double u, double length, double accel, double decel) {
    if (length <= 0 || (accel <= 0 && decel <= 0)) return u;
    if (accel + decel > length) {
        const double k = length / (accel + decel);
        accel *= k;
        decel *= k;
    }
    // Peak velocity v such that the area under the profile is `length`.
    const double v = length / (length - accel / 2 - decel / 2);
    u = std::clamp(u, 0.0, length);
    if (u < accel) return v * u * u / (2 * accel);
    const double cruise_end = length - decel;
    if (u <= cruise_end) return v * (u - accel / 2);
    const double w = length - u;  // time left
    return length - v * w * w / (2 * decel);
}

double hermite(double p0, double p1, double t0, double t1, double s) {
    const double s2 = s * s;
    const double s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (-2 * s3 + 3 * s2) * p1 + (s3 - 2 * s2 + s) * t0 + (s3 - s2) * t1;
}

Tangents kb_tangents(double p0, double p1, double p2, double p3, TcbParams a, TcbParams b, double d0, double d1,
                     double d2, bool timing_correction) {
    Tangents t;
    t.out = (1 - a.tension) * (1 + a.continuity) * (1 + a.bias) / 2 * (p1 - p0) +
            (1 - a.tension) * (1 - a.continuity) * (1 - a.bias) / 2 * (p2 - p1);
    t.in = (1 - b.tension) * (1 - b.continuity) * (1 + b.bias) / 2 * (p2 - p1) +
           (1 - b.tension) * (1 + b.continuity) * (1 - b.bias) / 2 * (p3 - p2);
    if (timing_correction && d1 > 0) {
        t.out *= 2 * d1 / (d0 + d1);
        t.in *= 2 * d1 / (d1 + d2);
    }
    return t;
}

}  // namespace hsfanim::rt
