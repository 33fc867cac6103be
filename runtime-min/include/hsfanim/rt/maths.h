// The maths of playback (hoops-mvo-reference.md §6.5, §6.6, §6.8, §6.9), as
// plain functions over small value types, so that every formula can be
// tested on its own. No allocation, no exceptions, no state.
#pragma once

#include <cstdint>

namespace hsfanim::rt {

struct Vec3 {
    float x = 0;
    float y = 0;
    float z = 0;
};

/// A rotation as a quaternion, x y z w (w last). Unit length where a
/// function says so.
struct Quat {
    float x = 0;
    float y = 0;
    float z = 0;
    float w = 1;
};

/// A 4x4 matrix in HOOPS order: row vectors (point' = point * M), the
/// translation in m[12..14]; A * B applies A first.
struct Mat4 {
    float m[16] = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
};

// ---- curves (§6.5, §6.6) --------------------------------------------------------------

/// The ease in/out curve E(f) of §6.5 (trapezoidal velocity, phases 0.49,
/// 0.02, 0.49): E(0) = 0, E(0.5) = 0.5, E(1) = 1, C1, clamped to [0, 1].
[[nodiscard]] double ease(double f);

/// A trapezoidal velocity profile over [0, length] ticks: accelerating for
/// `accel` ticks, constant, decelerating for the last `decel` ticks, reaching
/// `length` at `length`. Returns the eased time for u in [0, length]; with
/// accel = decel = 0 (or length <= 0) it returns u. Precondition:
/// accel + decel <= length (otherwise both are scaled down to fit).
[[nodiscard]] double trapezoid(double u, double length, double accel, double decel);

/// Cubic Hermite basis: p0 at s = 0, p1 at s = 1, tangents t0 and t1.
[[nodiscard]] double hermite(double p0, double p1, double t0, double t1, double s);

/// Kochanek-Bartels tangents of the segment from key k (value p1) to key
/// k + 1 (value p2), with neighbours p0 (key k - 1) and p3 (key k + 2), the
/// TCB parameters of key k (a) and key k + 1 (b), and the timing correction
/// of §6.6 from the key durations d0 = t_k - t_{k-1}, d1 = t_{k+1} - t_k,
/// d2 = t_{k+2} - t_{k+1} (0 where there is no such key). With all TCB 0 these
/// are the Catmull-Rom tangents of §6.6; through two keys the curve is linear.
struct Tangents {
    double out = 0;  // at key k, leaving
    double in = 0;   // at key k + 1, arriving
};
struct TcbParams {
    double tension = 0;
    double continuity = 0;
    double bias = 0;
};
[[nodiscard]] Tangents kb_tangents(double p0, double p1, double p2, double p3, TcbParams a, TcbParams b,
                                   double d0, double d1, double d2, bool timing_correction);

// ---- quaternions (§6.9) ---------------------------------------------------------------

[[nodiscard]] double dot(const Quat& a, const Quat& b);
/// Hamilton product a * b (as rotations of column vectors: b first, then a).
[[nodiscard]] Quat mul(const Quat& a, const Quat& b);
[[nodiscard]] Quat normalized(const Quat& q);
[[nodiscard]] Quat negated(const Quat& q);
/// Rotation of `degrees` about the unit `axis` (right-handed).
[[nodiscard]] Quat axis_angle(Vec3 axis, double degrees);
/// SLERP from a to b by s, taking the short way (b is negated when
/// dot(a, b) < 0: the sign fix of §6.9); lerp when nearly equal.
[[nodiscard]] Quat slerp(const Quat& a, const Quat& b, double s);
/// A SLERP between two fixed quaternions, prepared once (the sign fix, the
/// angle and its sine) for evaluation at many s:
/// slerp(prepare_slerp(a, b), s) is exactly slerp(a, b, s).
struct Slerp {
    Quat a;
    Quat b;  // negated when dot(a, b) < 0
    double omega = 0;
    double sine = 0;
    bool lerp = true;
};
[[nodiscard]] Slerp prepare_slerp(const Quat& a, const Quat& b);
[[nodiscard]] Quat slerp(const Slerp& segment, double s);
/// SLERP without the hemisphere flip; normalised lerp when |dot| >= 0.95
/// (the inner slerps of squad, §6.9).
[[nodiscard]] Quat slerp_no_flip(const Quat& a, const Quat& b, double s);
/// Squad from q1 to q2 by s with neighbours q0 and q3 (§6.9); all unit and
/// already in one hemisphere (each dot with its neighbour >= 0).
[[nodiscard]] Quat squad(const Quat& q0, const Quat& q1, const Quat& q2, const Quat& q3, double s);
/// SLERP from a to b with `spins` extra turns (§6.9 [es N]); a when the two
/// are within 0.005 rad.
[[nodiscard]] Quat slerp_spins(const Quat& a, const Quat& b, double s, int spins);
/// The rotation that takes the unit vector `from` onto the unit vector `to`
/// by the shortest arc (identity when they are equal, a half turn about an
/// axis perpendicular to `from` when opposite).
[[nodiscard]] Quat rotation_between(Vec3 from, Vec3 to);
/// The angle of a unit quaternion's rotation, in degrees, in [0, 360).
[[nodiscard]] double angle_degrees(const Quat& q);

// ---- matrices (§6.8) --------------------------------------------------------------------

/// The local modelling matrix of a target, row vectors:
///   M = T(-C) * S(scale) * R(rotation) * T(C) * T(translation)
/// with C = pivot, the centre of rotation and scale (schema/README.md): a
/// point is moved so that the centre is at the origin, scaled, rotated, moved
/// back, then translated.
[[nodiscard]] Mat4 compose(Vec3 translation, const Quat& rotation, Vec3 scale, Vec3 pivot);
/// point * M (row vector, w = 1).
[[nodiscard]] Vec3 transform(const Mat4& m, Vec3 p);

}  // namespace hsfanim::rt
