// Axis-aligned bounding boxes; an empty box has min > max so that Union() needs no special case.
#pragma once

#include "math/vector.h"

#include <limits>

namespace aether::rt {

struct Bounds3f {
    Vec3f min{std::numeric_limits<float>::infinity(), std::numeric_limits<float>::infinity(),
              std::numeric_limits<float>::infinity()};
    Vec3f max{-std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
              -std::numeric_limits<float>::infinity()};

    constexpr bool IsEmpty() const { return min.x > max.x || min.y > max.y || min.z > max.z; }
    constexpr Vec3f Diagonal() const { return max - min; }
    constexpr Vec3f Center() const { return (min + max) * 0.5f; }
    constexpr void Extend(Vec3f p) {
        min = Min(min, p);
        max = Max(max, p);
    }
    constexpr void Extend(const Bounds3f& b) {
        min = Min(min, b.min);
        max = Max(max, b.max);
    }
};

} // namespace aether::rt
