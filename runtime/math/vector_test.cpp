#include "math/bounds.h"
#include "math/rgb.h"
#include "math/vector.h"

#include <catch2/catch.hpp>

using namespace aether::rt;

TEST_CASE("vector arithmetic, dot and cross products", "[math]") {
    const Vec3f a{1, 2, 3}, b{-2, 0.5f, 4};
    CHECK(a + b == Vec3f{-1, 2.5f, 7});
    CHECK(a - b == Vec3f{3, 1.5f, -1});
    CHECK(2.0f * a == Vec3f{2, 4, 6});
    CHECK(Mul(a, b) == Vec3f{-2, 1, 12});
    CHECK(Dot(a, b) == Approx(11.0f));
    CHECK(Cross(Vec3f{1, 0, 0}, Vec3f{0, 1, 0}) == Vec3f{0, 0, 1});
    CHECK(Dot(Cross(a, b), a) == Approx(0.0f).margin(1e-6));
    CHECK(Length(Normalize(b)) == Approx(1.0f));
    CHECK(a[0] == 1);
    CHECK(a[2] == 3);
    CHECK(MaxComponent(b) == 4);
    CHECK(FaceForward(Vec3f{0, 0, 1}, Vec3f{0, 0, -1}) == Vec3f{0, 0, -1});
    CHECK(Vec2f{1, 2} + Vec2f{3, 4} == Vec2f{4, 6});
}

TEST_CASE("bounds grow from empty and report their extent", "[math]") {
    Bounds3f b;
    CHECK(b.IsEmpty());
    b.Extend(Vec3f{1, -1, 2});
    b.Extend(Vec3f{-1, 3, 2});
    CHECK_FALSE(b.IsEmpty());
    CHECK(b.min == Vec3f{-1, -1, 2});
    CHECK(b.max == Vec3f{1, 3, 2});
    CHECK(b.Center() == Vec3f{0, 1, 2});
}

TEST_CASE("rgb arithmetic and luminance", "[math]") {
    const Rgb c{0.5f, 1, 2};
    CHECK(c * Rgb(2) == Rgb{1, 2, 4});
    CHECK(Rgb(1).Luminance() == Approx(1.0f).epsilon(1e-5));
    CHECK(Rgb(0).IsBlack());
    CHECK_FALSE(c.IsBlack());
    CHECK(c.MaxComponent() == 2);
}
