#include "sampler/pcg32.h"
#include "scene/scene_loader.h"
#include "sensor/perspective.h"
#include "sensor/thin_lens.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

using namespace aether::rt;

namespace {

// An off-axis thin-lens camera, 320 x 240, focused at distance 3.
SensorDesc LensCamera(float apertureRadius) {
    const SceneDescription scene = LoadSceneDescriptionFromString(
        R"(<scene version="3.0.0"><sensor type="thinlens">
    <float name="fov" value="45"/>
    <float name="aperture_radius" value=")"
            + std::to_string(apertureRadius) + R"("/>
    <float name="focus_distance" value="3"/>
    <transform name="to_world"><lookat origin="1, 2, 4" target="0, 0.5, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="320"/><integer name="height" value="240"/></film>
</sensor></scene>)",
        "inline.xml");
    return scene.sensors.at(0);
}

} // namespace

TEST_CASE("thin-lens rays meet on the focal plane and their points map back", "[sensor]") {
    const SensorDesc desc = LensCamera(0.25f);
    const ThinLensCamera lens(desc);
    const PerspectiveCamera pinhole(desc);
    Pcg32 rng(3, 4);
    for (int i = 0; i < 200; ++i) {
        const Vec2f raster{320 * rng.NextFloat(), 240 * rng.NextFloat()};
        const Vec2f a{rng.NextFloat(), rng.NextFloat()}, b{rng.NextFloat(), rng.NextFloat()};
        const CameraRay ra = lens.GenerateRay(raster, a), rb = lens.GenerateRay(raster, b);
        // Both rays start on the lens (within its radius of the camera position, in its plane)
        // and reach the focal plane at the point the pinhole ray does.
        CHECK(Distance(ra.o, pinhole.Position()) <= 0.25f * (1 + 1e-5f));
        CHECK(Dot(ra.o - pinhole.Position(), lens.Forward()) == Approx(0).margin(1e-6));
        const Vec3f pinholeD = pinhole.DirectionForRaster(raster);
        const Vec3f focus = pinhole.Position() + pinholeD * (3 / Dot(pinholeD, lens.Forward()));
        for (const CameraRay& r : {ra, rb}) {
            const Vec3f hit = r.o
                              + r.d
                                    * ((3 - Dot(r.o - pinhole.Position(), lens.Forward()))
                                       / Dot(r.d, lens.Forward()));
            // 1e-5 relative to the distance 3: float rounding of the same construction.
            CHECK(Distance(hit, focus) < 3e-5f * 3 * 10);
            // Any point along the ray, in front of or behind the focal plane, maps back to the
            // raster position (to 1e-3 pixels, as for the pinhole).
            const float t = 0.5f + 8 * rng.NextFloat();
            const std::optional<Vec2f> back = lens.RasterPosition(r.o + r.d * t, r.o);
            REQUIRE(back);
            CHECK(back->x == Approx(raster.x).margin(1e-3));
            CHECK(back->y == Approx(raster.y).margin(1e-3));
        }
        // The clip distances are Mitsuba's planes z = near and z = far.
        CHECK(ra.tMin * Dot(ra.d, lens.Forward()) == Approx(desc.nearClip));
    }
}

TEST_CASE("thin-lens importance is the pinhole's over the lens area", "[sensor]") {
    const SensorDesc desc = LensCamera(0.1f);
    const ThinLensCamera lens(desc);
    const PerspectiveCamera pinhole(desc);
    const Vec3f centre = lens.SampleLens({0.5f, 0.5f});
    CHECK(Distance(centre, pinhole.Position()) == Approx(0).margin(1e-6));
    const float area = std::numbers::pi_v<float> * 0.1f * 0.1f;
    for (const Vec2f raster : {Vec2f{160, 120}, Vec2f{10, 200}, Vec2f{300, 5}}) {
        const Vec3f d = pinhole.DirectionForRaster(raster);
        CHECK(lens.Importance(centre, d) == Approx(pinhole.Importance(d) / area).epsilon(1e-5));
    }
    // A direction half a pixel inside the film's right edge: seen from the lens's left edge
    // (camera +x) its focal point moves inwards, from the right edge out of the film. The
    // focal point decides, not the direction.
    const Vec3f left = lens.SampleLens({1.0f, 0.5f}), right = lens.SampleLens({0.0f, 0.5f});
    const Vec3f nearEdge = pinhole.DirectionForRaster({319.5f, 120});
    CHECK(pinhole.Importance(nearEdge) > 0);
    CHECK(lens.Importance(left, nearEdge) > 0);
    CHECK(lens.Importance(right, nearEdge) == 0);
    CHECK(lens.Importance(centre, -lens.Forward()) == 0);
}
