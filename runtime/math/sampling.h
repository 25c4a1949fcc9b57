// Warps of uniform samples shared by BSDF and camera sampling (pbrt-v4's util/sampling.h).
#pragma once

#include "math/vector.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aether::rt {

// Shirley and Chiu's concentric map of [0,1)^2 onto the unit disk (Mitsuba's
// square_to_uniform_disk_concentric, the same formula, so sampled points agree with it).
inline Vec2f SampleUniformDiskConcentric(Vec2f u) {
    constexpr float kPi = std::numbers::pi_v<float>;
    const float x = 2 * u.x - 1, y = 2 * u.y - 1;
    if (x == 0 && y == 0) {
        return {0, 0};
    }
    const bool steep = std::abs(x) < std::abs(y);
    const float r = steep ? y : x;
    const float rp = steep ? x : y;
    float phi = 0.25f * kPi * rp / r;
    if (steep) {
        phi = 0.5f * kPi - phi;
    }
    return {r * std::cos(phi), r * std::sin(phi)};
}

// Uniform directions on the unit sphere (density 1 / (4π)).
inline Vec3f SampleUniformSphere(Vec2f u) {
    constexpr float kPi = std::numbers::pi_v<float>;
    const float z = 1 - 2 * u.x;
    const float r = std::sqrt(std::max(0.0f, 1 - z * z));
    const float phi = 2 * kPi * u.y;
    return {r * std::cos(phi), r * std::sin(phi), z};
}

} // namespace aether::rt
