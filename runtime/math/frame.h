// An orthonormal frame (s, t, n): shading frames, with n the local +z axis.
#pragma once

#include "math/vector.h"

#include <cmath>

namespace aether::rt {

struct Frame {
    Vec3f s{1, 0, 0}, t{0, 1, 0}, n{0, 0, 1};

    constexpr Frame() = default;
    constexpr Frame(Vec3f s_, Vec3f t_, Vec3f n_) : s(s_), t(t_), n(n_) {}

    // A frame around the unit vector n, continuous everywhere except across n.z = 0's sign
    // (Duff et al. 2017, "Building an Orthonormal Basis, Revisited"): no branch on a threshold,
    // so no discontinuity that a derived density would have to know about.
    static Frame FromZ(Vec3f n) {
        const float sign = std::copysign(1.0f, n.z);
        const float a = -1.0f / (sign + n.z);
        const float b = n.x * n.y * a;
        return {
            {1 + sign * n.x * n.x * a, sign * b, -sign * n.x}, {b, sign + n.y * n.y * a, -n.y}, n};
    }

    constexpr Vec3f ToLocal(Vec3f v) const { return {Dot(v, s), Dot(v, t), Dot(v, n)}; }
    constexpr Vec3f ToWorld(Vec3f v) const { return s * v.x + t * v.y + n * v.z; }
};

} // namespace aether::rt
