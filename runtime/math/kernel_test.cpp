#include "math/kernel.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using aether::kernel::InverseLength;

TEST_CASE("InverseLength leaves a vector unit to within rounding as it is", "[math]") {
    constexpr float eps = std::numeric_limits<float>::epsilon();
    // A float unit vector's squared length is within a few eps of 1: the factor is exactly 1,
    // so o = wo * factor is wo bit for bit.
    CHECK(InverseLength(1.0f) == 1.0f);
    CHECK(InverseLength(1.0f + 4 * eps) == 1.0f);
    CHECK(InverseLength(1.0f - 4 * eps) == 1.0f);
    // Beyond the band it is 1 / sqrt(s), in either precision.
    CHECK(InverseLength(1.0f + 8 * eps) == 1.0f / std::sqrt(1.0f + 8 * eps));
    CHECK(InverseLength(4.0f) == 0.5f);
    CHECK(InverseLength(0.25) == 2.0);
    constexpr double deps = std::numeric_limits<double>::epsilon();
    CHECK(InverseLength(1.0 + 2 * deps) == 1.0);
    CHECK(InverseLength(1.0 + 1e-9) == 1.0 / std::sqrt(1.0 + 1e-9));
}
