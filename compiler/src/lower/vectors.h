// Doubles of the model to the floats of the format, and unit vectors.
// Internal to hsfanim::lower.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>

#include "hsfanim/fb/hsfanim_generated.h"
#include "hsfanim/model/document.h"

namespace hsfanim::lower {

/// `v` scaled to unit length, as floats. A vector that is already unit to
/// float precision is kept as given, not divided again: a compiled unit vector
/// written back as text (decompile) then compiles to the same floats, where
/// dividing by a length of 1 +- 1e-8 could move a component by one ulp.
/// Precondition: `v` is not zero.
template <std::size_t N>
[[nodiscard]] std::array<float, N> unit(const double* v) {
    double sq = 0;
    for (std::size_t i = 0; i < N; ++i) sq += v[i] * v[i];
    const double len = std::sqrt(sq);
    // Rounding each component of a unit vector to float moves its length by
    // less than 2^-23; 2^-22 leaves room for the decimal text in between.
    constexpr double tolerance = 1.0 / (1 << 22);
    const double scale = std::fabs(len - 1.0) <= tolerance ? 1.0 : 1.0 / len;
    std::array<float, N> out{};
    for (std::size_t i = 0; i < N; ++i) out[i] = static_cast<float>(v[i] * scale);
    return out;
}

[[nodiscard]] inline fb::Vec3 to_vec3(const model::Vec3& v) {
    return {static_cast<float>(v[0]), static_cast<float>(v[1]), static_cast<float>(v[2])};
}

[[nodiscard]] inline fb::Vec3 unit_vec3(const model::Vec3& v) {
    const std::array<float, 3> u = unit<3>(v.data());
    return {u[0], u[1], u[2]};
}

[[nodiscard]] inline fb::Quat unit_quat(const double* q) {
    const std::array<float, 4> u = unit<4>(q);
    return {u[0], u[1], u[2], u[3]};
}

}  // namespace hsfanim::lower
