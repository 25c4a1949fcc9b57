#include "emitter/emitter.h"
#include "film/image_io.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <string>
#include <vector>

using namespace aether::rt;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The world direction whose latitude-longitude coordinates are (u, v) in Mitsuba's mapping.
Vec3f FromUv(float u, float v) {
    const float theta = v * kPi, phi = u * 2 * kPi;
    return {std::sin(phi) * std::sin(theta), std::cos(theta), -std::cos(phi) * std::sin(theta)};
}

// A 4 × 3 map whose texels are all different: texel (x, y) holds (x, y, 1).
EnvmapEmitter TestMap(float scale = 1, const Transform& toWorld = {}) {
    std::vector<Rgb> pixels;
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            pixels.emplace_back(static_cast<float>(x), static_cast<float>(y), 1.0f);
        }
    }
    return EnvmapEmitter(4, 3, pixels, scale, toWorld);
}

void CheckRgb(Rgb a, Rgb b) {
    CHECK(a.r == Approx(b.r).margin(1e-4));
    CHECK(a.g == Approx(b.g).margin(1e-4));
    CHECK(a.b == Approx(b.b).margin(1e-4));
}

} // namespace

TEST_CASE("area lights emit from the front side only", "[emitter]") {
    const AreaEmitter light(Rgb(2, 3, 4), 0);
    const Vec3f n{0, 0, 1};
    CHECK(light.L(n, Normalize({0.3f, 0, 1})) == Rgb(2, 3, 4));
    CHECK(light.L(n, Normalize({0.3f, 0, -1})).IsBlack());
    CHECK(light.L(n, {1, 0, 0}).IsBlack());
}

TEST_CASE("a point light delivers I / r^2 along the direction to it", "[emitter]") {
    const PointEmitter light({0, 2, 0}, Rgb(8));
    const PointLightSample s = light.SampleLi({0, 0, 0});
    CHECK(s.li == Rgb(2));
    CHECK(s.wi == Vec3f(0, 1, 0));
    CHECK(s.distance == 2);
    CHECK(light.SampleLi({0, 2, 0}).li.IsBlack());
}

TEST_CASE("environment maps are looked up as Mitsuba does", "[emitter]") {
    const EnvmapEmitter map = TestMap();
    // Mitsuba's texel centres: u = (x + 0.5) / 4 (after the half-texel shift), v = y / 2.
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            INFO("texel " << x << ", " << y);
            // The poles are singular in u; test their rows slightly off the pole instead.
            const float v = y == 0 ? 1e-4f : (y == 2 ? 1 - 1e-4f : 0.5f);
            CheckRgb(map.Le(FromUv((x + 0.5f) / 4, v)), Rgb(static_cast<float>(x), 2 * v, 1));
        }
    }
    // Bilinear between columns 1 and 2 and rows 0 and 1; u wraps from the last column to the
    // first.
    CheckRgb(map.Le(FromUv(2.0f / 4, 0.25f)), Rgb(1.5f, 0.5f, 1));
    CheckRgb(map.Le(FromUv(0.0f, 0.5f)), Rgb(1.5f, 1, 1));
    // The scale multiplies, to_world rotates the map: +y up becomes +z up.
    CheckRgb(TestMap(3).Le(FromUv(1.5f / 4, 0.5f)), Rgb(3, 3, 3));
    const EnvmapEmitter rotated = TestMap(1, Transform::Rotate({1, 0, 0}, 90));
    CheckRgb(rotated.Le({0, 0, 1}), map.Le({0, 1, 0}));
}

TEST_CASE("environment maps are read through OpenImageIO", "[emitter]") {
    const std::filesystem::path dir =
        std::filesystem::temp_directory_path() / "aether_emitter_test";
    std::filesystem::create_directories(dir);
    const std::string file = (dir / "sky.exr").string();
    Image image{4, 3, 3, {}};
    for (int y = 0; y < 3; ++y) {
        for (int x = 0; x < 4; ++x) {
            image.pixels.insert(image.pixels.end(), {static_cast<float>(x), 0.5f, 2.0f});
        }
    }
    WriteImage(file, image);
    const EnvmapEmitter map(file, 2, {});
    CheckRgb(map.Le(FromUv(2.5f / 4, 0.5f)), Rgb(4, 1, 4));
    CHECK_THROWS_AS(EnvmapEmitter((dir / "missing.exr").string(), 1, {}), SceneError);
    std::filesystem::remove_all(dir);
}

TEST_CASE("emitters are built from the scene and environments add up", "[emitter]") {
    const SceneDescription scene = LoadSceneDescriptionFromString(R"(<scene version="3.0.0">
    <emitter type="constant"><rgb name="radiance" value="0.5"/></emitter>
    <emitter type="point">
        <point name="position" value="1, 2, 3"/><rgb name="intensity" value="4"/>
    </emitter>
    <emitter type="constant"><rgb name="radiance" value="0.25"/></emitter>
    <shape type="rectangle">
        <emitter type="area"><rgb name="radiance" value="7"/></emitter>
    </shape>
</scene>)",
                                                                  "inline.xml");
    const std::vector<Emitter> emitters = BuildEmitters(scene);
    REQUIRE(emitters.size() == 4);
    CHECK(std::get<PointEmitter>(emitters[1]).Position() == Vec3f(1, 2, 3));
    CHECK(EnvironmentLe(emitters, {0, 1, 0}) == Rgb(0.75f));
    int area = 0;
    for (const Emitter& e : emitters) {
        if (const auto* a = std::get_if<AreaEmitter>(&e)) {
            ++area;
            CHECK(a->Shape() == 0);
        }
    }
    CHECK(area == 1);
}
