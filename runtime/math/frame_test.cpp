#include "math/frame.h"

#include <catch2/catch.hpp>

#include <array>

using namespace aether::rt;

TEST_CASE("frames built from a normal are orthonormal and right-handed", "[math]") {
    const std::array<Vec3f, 6> normals = {Vec3f{0, 0, 1},           Vec3f{0, 0, -1},
                                          Normalize({1, 2, 3}),     Normalize({-1, 0.2f, -1e-4f}),
                                          Normalize({0, 1, 1e-7f}), Vec3f{1, 0, 0}};
    for (Vec3f n : normals) {
        const Frame f = Frame::FromZ(n);
        CHECK(Length(f.s) == Approx(1.0f).epsilon(1e-5));
        CHECK(Length(f.t) == Approx(1.0f).epsilon(1e-5));
        CHECK(Dot(f.s, f.t) == Approx(0.0f).margin(1e-6));
        CHECK(Dot(f.s, f.n) == Approx(0.0f).margin(1e-6));
        CHECK(Dot(Cross(f.s, f.t), f.n) == Approx(1.0f).epsilon(1e-5));
    }
}

TEST_CASE("frame local and world coordinates round-trip", "[math]") {
    const Frame f = Frame::FromZ(Normalize({0.3f, -0.4f, 0.5f}));
    const Vec3f v{0.1f, 0.7f, -0.2f};
    const Vec3f back = f.ToWorld(f.ToLocal(v));
    CHECK(back.x == Approx(v.x));
    CHECK(back.y == Approx(v.y));
    CHECK(back.z == Approx(v.z));
    CHECK(f.ToLocal(f.n).z == Approx(1.0f));
}
