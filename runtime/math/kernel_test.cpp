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

TEST_CASE("UnitExcess and HalfVectorSum keep the rounding of unit vectors' lengths", "[math]") {
    using aether::kernel::HalfVectorSum;
    using aether::kernel::UnitExcess;
    // A float sample near the mirror direction of o at grazing incidence (cos theta_o = 0.01).
    const float x[3] = {-0.999627054f, -5.82497432e-06f, 0.0273077656f};
    const float o[3] = {float(std::sqrt((1 - 0.01) * (1 + 0.01))), 0.0f, 0.01f};
    // Products of floats are exact in double: these are the true excesses to ~1e-16.
    const auto excess = [](const float* v) {
        return double(v[0]) * v[0] + double(v[1]) * v[1] + double(v[2]) * v[2] - 1;
    };
    const double ex = excess(x), eo = excess(o);
    REQUIRE(std::abs(ex) > 1e-8); // the lengths' rounding that plain float arithmetic loses
    // Two roundings of partial sums of the size of v_max^2 - 1, half an ulp each.
    const auto bound = [](float largest) {
        return 0x1p-23 * std::abs(double(largest) * largest - 1);
    };
    CHECK(std::abs(UnitExcess(x[0], x[1], x[2]) - ex) <= bound(x[0]));
    CHECK(std::abs(UnitExcess(o[0], o[1], o[2]) - eo) <= bound(o[0]));
    // Whichever component is largest.
    CHECK(std::abs(UnitExcess(x[2], x[0], x[1]) - ex) <= bound(x[0]));
    CHECK(std::abs(UnitExcess(x[1], x[2], x[0]) - ex) <= bound(x[0]));
    // x / |x| + o / |o| in double against the float sums: the plain sum is off by the lengths'
    // rounding (2e-8 here, of a component of 3e-4), HalfVectorSum by float rounding of the
    // 3e-4 (3e-11).
    const float fx = UnitExcess(x[0], x[1], x[2]), fo = UnitExcess(o[0], o[1], o[2]);
    const double nx = 1 / std::sqrt(1 + ex), no = 1 / std::sqrt(1 + eo);
    const double exact = x[0] * nx + o[0] * no;
    CHECK(std::abs((x[0] + o[0]) - exact) > 1e-8);
    CHECK(std::abs(HalfVectorSum(x[0], o[0], fx, fo) - exact) <= 1e-10);
}
