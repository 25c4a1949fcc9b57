#include "math/transform.h"

#include <catch2/catch.hpp>

using namespace aether::rt;

namespace {

void CheckNear(Vec3f a, Vec3f b) {
    CHECK(a.x == Approx(b.x).margin(1e-5));
    CHECK(a.y == Approx(b.y).margin(1e-5));
    CHECK(a.z == Approx(b.z).margin(1e-5));
}

} // namespace

TEST_CASE("translate, scale and rotate act on points and vectors", "[math]") {
    const Transform t = Transform::Translate({1, 2, 3});
    CheckNear(t.ApplyPoint({0, 0, 0}), {1, 2, 3});
    CheckNear(t.ApplyVector({1, 0, 0}), {1, 0, 0});
    CheckNear(Transform::Scale({2, 3, 4}).ApplyPoint({1, 1, 1}), {2, 3, 4});
    // Counter-clockwise about +z: +x goes to +y.
    CheckNear(Transform::Rotate({0, 0, 1}, 90).ApplyVector({1, 0, 0}), {0, 1, 0});
    CheckNear(Transform::Rotate({1, 0, 0}, 90).ApplyVector({0, 1, 0}), {0, 0, 1});
}

TEST_CASE("composition applies the right-hand transform first", "[math]") {
    const Transform t = Transform::Translate({1, 0, 0}) * Transform::Scale({2, 2, 2});
    CheckNear(t.ApplyPoint({1, 1, 1}), {3, 2, 2});
    CheckNear(t.Inverse().ApplyPoint({3, 2, 2}), {1, 1, 1});
}

TEST_CASE("matrix inverse, and singular matrices are refused", "[math]") {
    const Mat4f m{{{2, 0, 0, 1}, {0, 0, -3, 2}, {0, 1, 0, 0}, {0, 0, 0, 1}}};
    const auto t = Transform::FromMatrix(m);
    REQUIRE(t);
    const Mat4f product = t->Matrix() * t->InverseMatrix();
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            CHECK(product.m[i][j] == Approx(i == j ? 1.0f : 0.0f).margin(1e-6));
        }
    }
    const Mat4f singular{{{1, 2, 3, 0}, {2, 4, 6, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}}};
    CHECK_FALSE(Transform::FromMatrix(singular));
}

TEST_CASE("normals stay perpendicular under non-uniform scale", "[math]") {
    const Transform t = Transform::Scale({1, 4, 1}) * Transform::Rotate({0, 0, 1}, 30);
    const Vec3f tangent{1, -1, 0}, normal{1, 1, 0};
    CHECK(Dot(t.ApplyVector(tangent), t.ApplyNormal(normal)) == Approx(0.0f).margin(1e-5));
    CHECK(Transform::Scale({-1, 1, 1}).SwapsHandedness());
    CHECK_FALSE(Transform::Rotate({0, 1, 0}, 40).SwapsHandedness());
}

TEST_CASE("lookat follows Mitsuba's camera convention", "[math]") {
    const auto t = Transform::LookAt({0, 0, 3.9f}, {0, 0, 0}, {0, 1, 0});
    REQUIRE(t);
    CheckNear(t->ApplyPoint({0, 0, 0}), {0, 0, 3.9f});
    CheckNear(t->ApplyVector({0, 0, 1}), {0, 0, -1}); // looks at the target
    CheckNear(t->ApplyVector({0, 1, 0}), {0, 1, 0});  // up stays up
    CheckNear(t->ApplyVector({1, 0, 0}), {-1, 0, 0}); // x = up x dir
    CHECK_FALSE(Transform::LookAt({0, 0, 0}, {0, 1, 0}, {0, 1, 0}));
    CHECK_FALSE(Transform::LookAt({1, 1, 1}, {1, 1, 1}, {0, 1, 0}));
}
