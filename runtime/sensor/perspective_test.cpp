#include "bsdf/special_functions.h"
#include "scene/scene_loader.h"
#include "sensor/perspective.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>

using namespace aether::rt;

namespace {

// Mitsuba's cornell box camera (mi.cornell_box()), at a non-square resolution.
SensorDesc CornellCamera(const std::string& fovAxis = "smaller") {
    const SceneDescription scene = LoadSceneDescriptionFromString(
        R"(<scene version="3.0.0"><sensor type="perspective">
    <float name="fov" value="39.3077"/>
    <string name="fov_axis" value=")"
            + fovAxis + R"("/>
    <transform name="to_world"><lookat origin="0, 0, 3.9" target="0, 0, 0" up="0, 1, 0"/></transform>
    <film type="hdrfilm"><integer name="width" value="320"/><integer name="height" value="240"/></film>
</sensor></scene>)",
        "inline.xml");
    return scene.sensors.at(0);
}

} // namespace

TEST_CASE("the perspective camera maps directions to raster positions and back", "[sensor]") {
    const PerspectiveCamera camera(CornellCamera());
    // The target is the film's centre; +x in the world is to the right in the image (the
    // camera looks down -z with +y up), +y is up.
    const std::optional<Vec2f> centre = camera.RasterPosition({0, 0, 0});
    REQUIRE(centre);
    CHECK(centre->x == Approx(160));
    CHECK(centre->y == Approx(120));
    CHECK(camera.RasterPosition({0.5f, 0, 0})->x > 160);
    CHECK(camera.RasterPosition({0, 0.5f, 0})->y < 120);
    CHECK_FALSE(camera.RasterPosition({0, 0, 5}));  // behind
    CHECK_FALSE(camera.RasterPosition({10, 0, 0})); // outside the film
    for (float x : {0.5f, 37.25f, 160.0f, 319.5f}) {
        for (float y : {0.5f, 99.0f, 239.5f}) {
            const std::optional<Vec2f> r =
                camera.RasterForDirection(camera.DirectionForRaster({x, y}));
            REQUIRE(r);
            CHECK(r->x == Approx(x).margin(1e-3));
            CHECK(r->y == Approx(y).margin(1e-3));
        }
    }
}

TEST_CASE("fov_axis follows Mitsuba's conversion", "[sensor]") {
    // "smaller" at aspect 4/3 is the vertical field of view: the film's top edge is 19.65° up.
    const PerspectiveCamera smaller(CornellCamera("smaller"));
    const float tanHalf = std::tan(0.5f * 39.3077f * std::numbers::pi_v<float> / 180);
    const std::optional<Vec2f> top = smaller.RasterPosition({0, 3.9f * tanHalf * 0.999f, 0});
    REQUIRE(top);
    CHECK(top->y == Approx(0.12f).margin(1e-2));
    const PerspectiveCamera x(CornellCamera("x"));
    CHECK(x.FovX() == Approx(39.3077f));
    CHECK(smaller.FovX() > x.FovX());
}

TEST_CASE("the camera's importance integrates to 1 over its frustum", "[sensor]") {
    // ∫ We dω by a 512² Gauss-Legendre rule over the hemisphere in front of the camera. We
    // jumps at the frustum's edges, so the rule converges only to first order there: the
    // node spacing (under 1e-2 rad) against the frustum's 0.9 × 0.7 rad extent bounds the error
    // near 1 %, hence the 2e-2 tolerance; a wrong normalization (e.g. a missing cos³) is off
    // by more than 10 %.
    const SensorDesc desc = CornellCamera();
    const PerspectiveCamera camera(desc);
    const QuadratureRule rule = GaussLegendre(512);
    // The frustum's corners lie 31° from the view axis (-z); integrate a 40° cap only.
    const double cap = 40 * std::numbers::pi / 180;
    double sum = 0;
    for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
        const double theta = 0.5 * cap * (rule.nodes[a] + 1);
        for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
            const double phi = std::numbers::pi * (rule.nodes[b] + 1);
            const Vec3f dir{static_cast<float>(std::sin(theta) * std::cos(phi)),
                            static_cast<float>(std::sin(theta) * std::sin(phi)),
                            static_cast<float>(-std::cos(theta))};
            sum += 0.5 * cap * rule.weights[a] * std::numbers::pi * rule.weights[b]
                   * std::sin(theta) * camera.Importance(dir);
        }
    }
    CHECK(sum == Approx(1.0).epsilon(2e-2));
    CHECK(camera.Importance({0, 0, 1}) == 0.0f);
}
