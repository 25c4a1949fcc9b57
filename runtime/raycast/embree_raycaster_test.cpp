#include "raycast/embree_raycaster.h"

#include <catch2/catch.hpp>

#include <array>

using namespace aether::rt;

namespace {

// The triangle (0,0,0), (1,0,0), (0,1,0) in the z = 0 plane.
const std::array<Vec3f, 3> kPositions = {Vec3f{0, 0, 0}, Vec3f{1, 0, 0}, Vec3f{0, 1, 0}};
const std::array<Triangle, 1> kTriangles = {Triangle{0, 1, 2}};

} // namespace

TEST_CASE("a ray through a triangle hits it with its distance and barycentrics", "[raycast]") {
    EmbreeRaycaster rc;
    REQUIRE(rc.AddTriangleMesh(kPositions, kTriangles) == 0);
    rc.Commit();
    auto hit = rc.Intersect({{0.25f, 0.5f, 2.0f}, {0, 0, -1}});
    REQUIRE(hit);
    CHECK(hit->t == Approx(2.0f));
    CHECK(hit->b1 == Approx(0.25f));
    CHECK(hit->b2 == Approx(0.5f));
    CHECK(hit->geometryId == 0);
    CHECK(hit->primitiveId == 0);
    CHECK(Normalize(hit->ng).z == Approx(1.0f));
}

TEST_CASE("rays beside, behind or short of a triangle miss it", "[raycast]") {
    EmbreeRaycaster rc;
    rc.AddTriangleMesh(kPositions, kTriangles);
    rc.Commit();
    CHECK_FALSE(rc.Intersect({{0.75f, 0.75f, 1.0f}, {0, 0, -1}})); // outside the hypotenuse
    CHECK_FALSE(rc.Intersect({{0.25f, 0.25f, 1.0f}, {0, 0, 1}}));  // pointing away
    CHECK_FALSE(rc.Intersect({{0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0, 0.5f})); // tMax before the plane
    CHECK_FALSE(rc.Occluded({{0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0, 0.5f}));
    CHECK(rc.Occluded({{0.25f, 0.25f, 1.0f}, {0, 0, -1}, 0, 1.5f}));
}

TEST_CASE("an empty scene commits and every ray misses", "[raycast]") {
    EmbreeRaycaster rc;
    rc.Commit();
    CHECK_FALSE(rc.Intersect({{0, 0, 0}, {0, 0, 1}}));
    CHECK_FALSE(rc.Occluded({{0, 0, 0}, {0, 0, 1}}));
}

TEST_CASE("misuse of the raycaster is reported, not undefined", "[raycast]") {
    EmbreeRaycaster rc;
    const std::array<Triangle, 1> outOfRange = {Triangle{0, 1, 3}};
    CHECK_THROWS_AS(rc.AddTriangleMesh(kPositions, outOfRange), EmbreeError);
    CHECK_THROWS_AS(rc.Intersect({{0, 0, 0}, {0, 0, 1}}), EmbreeError);
    rc.Commit();
    CHECK_THROWS_AS(rc.AddTriangleMesh(kPositions, kTriangles), EmbreeError);
}

TEST_CASE("a moved raycaster keeps its scene", "[raycast]") {
    EmbreeRaycaster built;
    built.AddTriangleMesh(kPositions, kTriangles);
    built.Commit();
    EmbreeRaycaster moved(std::move(built));
    CHECK(moved.Intersect({{0.25f, 0.25f, 1.0f}, {0, 0, -1}}));
    EmbreeRaycaster assigned;
    assigned = std::move(moved);
    CHECK(assigned.Occluded({{0.25f, 0.25f, 1.0f}, {0, 0, -1}}));
}

TEST_CASE("axis-aligned rays from a coordinate plane hit", "[raycast]") {
    // A horizontal square at y = 1; rays along +y from points with x = 0 or z = 0 exactly.
    const std::array<Vec3f, 4> square = {Vec3f{-1, 1, -1}, Vec3f{1, 1, -1}, Vec3f{1, 1, 1},
                                         Vec3f{-1, 1, 1}};
    const std::array<Triangle, 2> triangles = {Triangle{0, 1, 2}, Triangle{2, 3, 0}};
    EmbreeRaycaster rc;
    rc.AddTriangleMesh(square, triangles);
    rc.Commit();
    for (Vec3f o : {Vec3f{0, 0, 0}, Vec3f{0, 0, 0.5f}, Vec3f{0.5f, 0, 0}}) {
        const auto hit = rc.Intersect({o, {0, 1, 0}});
        REQUIRE(hit);
        CHECK(hit->t == Approx(1.0f));
        CHECK(rc.Occluded({o, {0, 1, 0}}));
    }
}

TEST_CASE("rays with zero direction components from coordinate planes hit a cube", "[raycast]") {
    // The cube [-1, 1]^3 as 12 triangles; rays from its inside and outside whose origins and
    // directions have components that are exactly 0 (Embree's box test divides by them), in
    // both traversals.
    const Traversal traversal = GENERATE(Traversal::Robust, Traversal::Fast);
    std::array<Vec3f, 8> corners;
    for (int i = 0; i < 8; ++i) {
        corners[static_cast<size_t>(i)] = {i & 1 ? 1.0f : -1.0f, i & 2 ? 1.0f : -1.0f,
                                           i & 4 ? 1.0f : -1.0f};
    }
    const std::array<Triangle, 12> faces = {
        Triangle{0, 1, 3}, Triangle{0, 3, 2}, Triangle{4, 6, 7}, Triangle{4, 7, 5},
        Triangle{0, 4, 5}, Triangle{0, 5, 1}, Triangle{2, 3, 7}, Triangle{2, 7, 6},
        Triangle{0, 2, 6}, Triangle{0, 6, 4}, Triangle{1, 5, 7}, Triangle{1, 7, 3}};
    EmbreeRaycaster rc(traversal);
    rc.AddTriangleMesh(corners, faces);
    rc.Commit();
    for (float a : {0.0f, 0.5f, -0.25f}) {
        for (float b : {0.0f, -0.5f}) {
            for (int axis = 0; axis < 3; ++axis) {
                for (float sign : {1.0f, -1.0f}) {
                    // From inside: the origin on the planes through 0, the direction an axis.
                    Vec3f o{a, b, 0}, d{0, 0, 0};
                    (axis == 0 ? d.x : axis == 1 ? d.y : d.z) = sign;
                    const float along = axis == 0 ? o.x : axis == 1 ? o.y : o.z;
                    const auto hit = rc.Intersect({o, d});
                    REQUIRE(hit);
                    CHECK(hit->t == Approx(1 - sign * along));
                    // From outside, towards the cube along the same axis.
                    const Vec3f outside = o - d * 3.0f;
                    const auto in = rc.Intersect({outside, d});
                    REQUIRE(in);
                    CHECK(in->t == Approx(2 - sign * along));
                    CHECK(rc.Occluded({outside, d}));
                    // A diagonal in the plane of the axis and the next one (third component 0).
                    Vec3f diagonal = d;
                    (axis == 0 ? diagonal.y : axis == 1 ? diagonal.z : diagonal.x) = sign;
                    CHECK(rc.Intersect({o, Normalize(diagonal)}));
                }
            }
        }
    }
}

TEST_CASE("robust traversal hits a ray exactly through the edge two triangles share", "[raycast]") {
    // The Cornell box's light: a rectangle at y = 0.99 split along a diagonal through its centre
    // (0, 0.01), and a vertical ray through that centre: the robust traversal hits one of the
    // two triangles (the fast one passes between them with Embree 3.13; not asserted, since
    // that is Embree's rounding, not a contract).
    const std::array<Vec3f, 4> light = {Vec3f{-0.23f, 0.99f, -0.18f}, Vec3f{0.23f, 0.99f, -0.18f},
                                        Vec3f{0.23f, 0.99f, 0.2f}, Vec3f{-0.23f, 0.99f, 0.2f}};
    const std::array<Triangle, 2> triangles = {Triangle{0, 1, 2}, Triangle{2, 3, 0}};
    EmbreeRaycaster rc(Traversal::Robust);
    rc.AddTriangleMesh(light, triangles);
    rc.Commit();
    const auto hit = rc.Intersect({{0, -0.99f, 0.01f}, {0, 1, 0}});
    REQUIRE(hit);
    CHECK(hit->t == Approx(1.98f));
    CHECK(rc.Occluded({{0, -0.99f, 0.01f}, {0, 1, 0}}));
}

TEST_CASE("analytic spheres are hit from outside and inside", "[raycast]") {
    EmbreeRaycaster rc;
    const std::array<Sphere, 2> spheres = {Sphere{{0, 0, 0}, 1}, Sphere{{5, 0, 0}, 0.5f}};
    REQUIRE(rc.AddSpheres(spheres) == 0);
    rc.Commit();
    const auto outside = rc.Intersect({{0, 0, 3}, {0, 0, -1}});
    REQUIRE(outside);
    CHECK(outside->t == Approx(2.0f));
    CHECK(outside->primitiveId == 0);
    CHECK(Normalize(outside->ng).z == Approx(1.0f));
    const auto inside = rc.Intersect({{0, 0, 0}, {1, 0, 0}});
    REQUIRE(inside);
    CHECK(inside->t == Approx(1.0f));
    const auto second = rc.Intersect({{5, 0, 3}, {0, 0, -1}});
    REQUIRE(second);
    CHECK(second->primitiveId == 1);
    CHECK(second->t == Approx(2.5f));
    CHECK_FALSE(rc.Intersect({{0, 2, 3}, {0, 0, -1}}));
    CHECK(rc.Occluded({{0, 0, 3}, {0, 0, -1}, 0, 2.5f}));
    CHECK_FALSE(rc.Occluded({{0, 0, 3}, {0, 0, -1}, 0, 1.5f}));
    // A small sphere far away keeps its near root (computed in double precision).
    EmbreeRaycaster far;
    const std::array<Sphere, 1> tiny = {Sphere{{0, 0, -1e4f}, 1e-3f}};
    far.AddSpheres(tiny);
    far.Commit();
    const auto hit = far.Intersect({{0, 0, 0}, {0, 0, -1}});
    REQUIRE(hit);
    CHECK(hit->t == Approx(1e4f - 1e-3f).epsilon(1e-7));
}
