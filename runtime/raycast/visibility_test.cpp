#include "raycast/geometry_term.h"
#include "raycast/visibility.h"
#include "sampler/pcg32.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <optional>
#include <string>
#include <utility>

using namespace aether::rt;

namespace {

// A floor rectangle [-s, s]^2 at height h (normal +y) and, when asked, a cube of half-size 0.25
// floating above its centre (centre y = h + 1).
SceneRaycaster Floor(float s, float h, bool blocker) {
    const std::string size = std::to_string(s), height = std::to_string(h);
    std::string xml = R"(<scene version="3.0.0">
        <shape type="rectangle">
            <transform name="to_world">
                <rotate x="1" angle="-90"/>
                <scale value=")"
                      + size + R"("/>
                <translate y=")"
                      + height + R"("/>
            </transform>
        </shape>)";
    if (blocker) {
        xml += R"(<shape type="cube">
            <transform name="to_world">
                <scale value="0.25"/>
                <translate y=")"
               + std::to_string(h + 1) + R"("/>
            </transform>
        </shape>)";
    }
    xml += "</scene>";
    return SceneRaycaster(LoadSceneDescriptionFromString(xml, "visibility.xml"));
}

// A 100 x 100 rectangle tilted off the axes and moved to (offset, offset, offset), so that
// points computed on it round to either side of it.
SceneRaycaster TiltedPlane(float offset) {
    const std::string o = std::to_string(offset);
    return SceneRaycaster(LoadSceneDescriptionFromString(
        R"(<scene version="3.0.0"><shape type="rectangle"><transform name="to_world">
            <scale value="50"/><rotate x="1" angle="-80"/><rotate z="1" angle="23"/>
            <translate x=")"
            + o + R"(" y=")" + o + R"(" z=")" + o + R"("/>
        </transform></shape></scene>)",
        "tilted.xml"));
}

} // namespace

TEST_CASE("the geometry term is the cosines over the squared distance", "[raycast]") {
    // Facing points two apart: 1 / 4.
    CHECK(GeometryTerm({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 0, -1}) == Approx(0.25f));
    // Normals of either orientation count (|cos|).
    CHECK(GeometryTerm({0, 0, 0}, {0, 0, -1}, {0, 0, 2}, {0, 0, 1}) == Approx(0.25f));
    // 60 degrees at the receiver: cos = 1/2.
    const float s = std::sqrt(3.0f) / 2;
    CHECK(GeometryTerm({0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {s, 0, 0.5f}) == Approx(0.125f));
    // A point light's zero normal counts as cos = 1.
    CHECK(GeometryTerm({1, 1, 1}, {0, 0, 0}, {1, 1, 3}, {0, 0, 1}) == Approx(0.25f));
    // Grazing: both points on one plane, the connection in it.
    CHECK(GeometryTerm({0, 0, 0}, {0, 1, 0}, {3, 0, 1}, {0, 1, 0}) == Approx(0).margin(1e-8));
    // Coincident points carry nothing rather than infinity.
    CHECK(GeometryTerm({1, 2, 3}, {0, 1, 0}, {1, 2, 3}, {0, 1, 0}) == 0);
}

TEST_CASE("the ray origin moves off the surface to the side the ray leaves", "[raycast]") {
    const Vec3f p{1000, 0, -1000}, n{0, 1, 0};
    const Vec3f up = OffsetRayOrigin(p, PointError(p), n, {0.3f, 1, 0});
    const Vec3f down = OffsetRayOrigin(p, PointError(p), n, {0.3f, -1, 0});
    const Vec3f along = OffsetRayOrigin(p, PointError(p), n, {1, 0, 0});
    // The offset is 2^-17 of the magnitude (7.6e-3 here), along the normal only.
    CHECK(up.y == Approx(1000 * 0x1p-17f).epsilon(1e-3));
    CHECK(down.y == -up.y);
    CHECK(along.y == up.y);
    CHECK(up.x == p.x); // nothing moves across the normal
    CHECK(up.z == p.z);
    CHECK(OffsetRayOrigin(p, PointError(p), {0, 0, 0}, n) == p);
    // The normal's length does not matter. Tilted 45 degrees, the error's extent along it is
    // (|nx| + |ny|) e = sqrt(2) e for the unit normal, which moves x and y by e = 2^-17 · 1000
    // each (at x = y = 0, where a float resolves that exactly).
    const Vec3f q{0, 0, -1000};
    const Vec3f tilted = OffsetRayOrigin(q, PointError(q), {3, 3, 0}, {0, 1, 0});
    CHECK(tilted.x == Approx(1000 * 0x1p-17f).epsilon(1e-5));
    CHECK(tilted.y == tilted.x);
    CHECK(tilted.z == q.z);
    CHECK(OffsetRayOrigin(p, PointError(p), n * 4.0f, {0.3f, 1, 0}) == up);
}

TEST_CASE("connections along and grazing a plane or through a blocker", "[raycast]") {
    // Points on the plane are found as an integrator finds them, o + t d from a ray cast at
    // it, so they carry its rounding and lie on either side of it; large offsets magnify that.
    // Each is connected to another such point (a connection in the plane), to a point 1e-3
    // off the plane far away (grazing) and to a point 3 above it: none may see the plane it
    // starts on. A connection between points above and below the plane must see it.
    for (const float offset : {0.0f, 3.5f, 1000.0f}) {
        const SceneRaycaster plane = TiltedPlane(offset);
        const Vec3f centre(offset, offset, offset);
        Pcg32 rng(7, 1);
        const auto onPlane = [&] {
            const Vec3f o = centre
                            + Vec3f{40 * rng.NextFloat() - 20, 20 + 10 * rng.NextFloat(),
                                    40 * rng.NextFloat() - 20};
            const Vec3f d = Normalize(Vec3f{rng.NextFloat() - 0.5f, -1, rng.NextFloat() - 0.5f});
            const std::optional<SurfaceHit> hit = plane.Intersect({o, d});
            REQUIRE(hit);
            return std::pair{o + d * hit->t, hit->ng};
        };
        int along = 0, grazing = 0, above = 0, through = 0;
        for (int i = 0; i < 1000; ++i) {
            const auto [a, n] = onPlane();
            const Vec3f b = onPlane().first;
            along += Unoccluded(plane, a, n, b, n);
            grazing += Unoccluded(plane, a, n, b + n * 1e-3f, {0, 0, 0});
            above += Unoccluded(plane, a, n, b + n * 3, {0, 0, 0});
            through += Unoccluded(plane, a + n * 3, {0, 0, 0}, b - n * 3, {0, 0, 0});
        }
        CHECK(along == 1000);
        CHECK(grazing == 1000);
        CHECK(above == 1000);
        CHECK(through == 0);
    }
    // The cube blocks a connection through it, not one passing above it.
    const SceneRaycaster blocked = Floor(2, 0, true);
    CHECK_FALSE(Unoccluded(blocked, {-1, 1, 0}, {0, 0, 0}, {1, 1, 0}, {0, 0, 0}));
    CHECK(Unoccluded(blocked, {-1, 2, 0}, {0, 0, 0}, {1, 2, 0}, {0, 0, 0}));
    // From the floor to the cube's bottom face: the face itself is the end, not a blocker.
    CHECK(Unoccluded(blocked, {1, 0, 1}, {0, 1, 0}, {0.1f, 0.75f, 0.1f}, {0, -1, 0}));
    CHECK_FALSE(Unoccluded(blocked, {1, 0, 1}, {0, 1, 0}, {-0.1f, 1.25f, -0.1f}, {0, 1, 0}));
}
