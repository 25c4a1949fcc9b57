// The acceptance scenes: each loads without error and has the expected triangles, emitters
// and bounds; a few rays check the hit records.
#include "raycast/scene_raycaster.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <string>

using namespace aether::rt;

namespace {

const std::string kData = AETHER_TEST_DATA_DIR;
const std::string kExamples = AETHER_EXAMPLE_SCENES_DIR;

void CheckNear(Vec3f a, Vec3f b, float margin = 1e-4f) {
    CHECK(a.x == Approx(b.x).margin(margin));
    CHECK(a.y == Approx(b.y).margin(margin));
    CHECK(a.z == Approx(b.z).margin(margin));
}

} // namespace

TEST_CASE("the Mitsuba 3 Cornell box loads with its geometry", "[scene][acceptance]") {
    const SceneDescription scene = LoadSceneDescription(kExamples + "/cornell-box/scene.xml");
    CHECK(scene.warnings.empty());
    CHECK(scene.shapes.size() == 8);
    CHECK(scene.emitters.size() == 1);
    CHECK(scene.bsdfs.size() == 3);
    REQUIRE(scene.sensors.size() == 1);
    CHECK(scene.sensors[0].sampler.sampleCount == 64);
    CHECK(scene.sensors[0].film.width == 256);
    CHECK(scene.integrator.type == "path");

    const SceneRaycaster raycaster(scene);
    CHECK(raycaster.TriangleCount() == 36); // 6 rectangles, 2 cubes
    CHECK(raycaster.SphereCount() == 0);
    // The large box reaches 0.01 below the floor (0.61 half-height at y = -0.4).
    CheckNear(raycaster.Bounds().min, {-1, -1.01f, -1});
    CheckNear(raycaster.Bounds().max, {1, 1, 1});

    // Straight up from the floor's centre: the light, facing down, emissive.
    const auto up = raycaster.Intersect({{0, -0.99f, 0.01f}, {0, 1, 0}});
    REQUIRE(up);
    CHECK(up->t == Approx(1.98f));
    CHECK(up->emitter == 0);
    CHECK(scene.emitters[0].radiance == Rgb(18.387f, 13.9873f, 6.75357f));
    CheckNear(up->ng, {0, -1, 0});
    // From the camera towards the back wall, left of the boxes: the white back wall.
    const auto back = raycaster.Intersect({{0, 0.5f, 3.9f}, {0, 0, -1}});
    REQUIRE(back);
    CHECK(back->t == Approx(4.9f));
    CHECK(back->emitter == -1);
    CHECK(scene.shapes[static_cast<size_t>(back->shape)].id == "back");
    CHECK(scene.bsdfs[static_cast<size_t>(back->material)].id == "white");
    CheckNear(back->ng, {0, 0, 1});
    CheckNear(back->shading.n, {0, 0, 1});
    CheckNear(back->shading.s, {1, 0, 0}); // along dp/du: u grows with x
    CheckNear(back->shading.t, {0, 1, 0});
    // The rectangle's uv: (0.5, 0.75) at (0, 0.5) of [-1, 1]^2.
    CHECK(back->uv.x == Approx(0.5f));
    CHECK(back->uv.y == Approx(0.75f));
    const Vec3f p =
        back->p0 * (1 - back->b1 - back->b2) + back->p1 * back->b1 + back->p2 * back->b2;
    CheckNear(p, {0, 0.5f, -1});
    // The green wall is at x = +1.
    const auto right = raycaster.Intersect({{0, 0.5f, 0.5f}, {1, 0, 0}});
    REQUIRE(right);
    CHECK(scene.bsdfs[static_cast<size_t>(right->material)].id == "green");
    CheckNear(right->ng, {-1, 0, 0});
}

TEST_CASE("Yotsuba's Cornell box (0.5 dialect, OBJ quads, spectra) loads", "[scene][acceptance]") {
    const SceneDescription scene = LoadSceneDescription(kData + "/yotsuba/cbox/cbox_path.xml");
    CHECK(scene.integrator.type == "mypath");
    CHECK(scene.shapes.size() == 8);
    CHECK(scene.emitters.size() == 1);
    CHECK(scene.warnings.empty());
    REQUIRE(scene.sensors.size() == 1);
    CHECK(scene.sensors[0].film.type == FilmDesc::Type::LdrFilm);
    CHECK(scene.sensors[0].film.filter == FilmDesc::Filter::Box);
    CHECK(scene.sensors[0].nearClip == 10);
    // The measured "white" spectrum gives the colour mi.cornell_box() uses for it.
    const Rgb white = scene.bsdfs[1].reflectance.value;
    CHECK(scene.bsdfs[1].id == "white");
    CHECK(white.r == Approx(0.885809f).epsilon(0.01));
    CHECK(white.g == Approx(0.698859f).epsilon(0.01));
    CHECK(white.b == Approx(0.666422f).epsilon(0.01));
    // Likewise red and green; 4 % covers the analytic colour-matching fit on their dark channels.
    const Rgb red = scene.bsdfs[2].reflectance.value, green = scene.bsdfs[3].reflectance.value;
    CHECK(red.r == Approx(0.570068f).epsilon(0.04));
    CHECK(red.g == Approx(0.0430135f).epsilon(0.04));
    CHECK(red.b == Approx(0.0443706f).epsilon(0.04));
    CHECK(green.r == Approx(0.105421f).epsilon(0.04));
    CHECK(green.g == Approx(0.37798f).epsilon(0.04));
    CHECK(green.b == Approx(0.076425f).epsilon(0.04));

    const SceneRaycaster raycaster(scene);
    CHECK(raycaster.TriangleCount() == 38); // quads and the two-quad ceiling, triangulated
    CheckNear(raycaster.Bounds().min, {0, 0, 0});
    CheckNear(raycaster.Bounds().max, {556, 548.8f, 559.2f}, 1e-2f);
    // Up from the floor under the light (translated 0.5 down): the luminaire.
    const auto hit = raycaster.Intersect({{278, 1, 280}, {0, 1, 0}});
    REQUIRE(hit);
    CHECK(hit->t == Approx(548.3f - 1).epsilon(1e-5));
    CHECK(hit->emitter == 0);
}

TEST_CASE("Veach's MIS scene (spheres, rough plastic) loads", "[scene][acceptance]") {
    const SceneDescription scene = LoadSceneDescription(kData + "/yotsuba/veach_mi/mi.xml");
    CHECK(scene.shapes.size() == 10);
    CHECK(scene.emitters.size() == 5);
    REQUIRE(scene.warnings.size() == 1); // ldrfilm's banner
    CHECK_THAT(scene.warnings[0], Catch::Contains("banner"));
    int roughPlastics = 0;
    for (const BsdfDesc& b : scene.bsdfs) {
        roughPlastics += b.type == BsdfDesc::Type::RoughPlastic;
    }
    CHECK(roughPlastics == 4);

    const SceneRaycaster raycaster(scene);
    CHECK(raycaster.TriangleCount() == 12);
    CHECK(raycaster.SphereCount() == 5);
    CheckNear(raycaster.Bounds().min, {-10, -10, -10});
    CheckNear(raycaster.Bounds().max, {10.5f, 10.5f, 10});
    // Straight at the sphere of radius 0.3 at (1.25, 0, 0) from +z: its pole, analytically.
    const auto hit = raycaster.Intersect({{1.25f, 0, 5}, {0, 0, -1}});
    REQUIRE(hit);
    CHECK(hit->kind == SurfaceHit::Kind::Sphere);
    CHECK(hit->t == Approx(4.7f));
    CHECK(hit->radius == Approx(0.3f));
    CheckNear(hit->center, {1.25f, 0, 0});
    CheckNear(hit->ng, {0, 0, 1});
    CHECK(hit->emitter >= 0);
    // At the pole dp/du vanishes and any frame around the normal will do.
    CheckNear(hit->shading.n, {0, 0, 1});
    CHECK(Dot(hit->shading.s, hit->shading.n) == Approx(0).margin(1e-6));
    // On the equator, facing +x, the azimuthal tangent is +y.
    const auto side = raycaster.Intersect({{6, 0, 0}, {-1, 0, 0}});
    REQUIRE(side);
    CHECK(side->radius == Approx(0.9f));
    CheckNear(side->shading.s, {0, 1, 0});
    CheckNear(side->shading.t, {0, 0, 1});
    CHECK(side->uv.x == Approx(0).margin(1e-6)); // azimuth 0
    CHECK(scene.emitters[static_cast<size_t>(hit->emitter)].radiance == Rgb(11.1111f));
    // From inside a sphere the far side is hit.
    const auto inside = raycaster.Intersect({{1.25f, 0, 0}, {0, 1, 0}});
    REQUIRE(inside);
    CHECK(inside->t == Approx(0.3f));
}

TEST_CASE("a scene of PLY, serialized, bitmap and envmap inputs loads", "[scene][acceptance]") {
    const SceneDescription scene = LoadSceneDescription(kData + "/mixed/scene.xml");
    CHECK(scene.warnings.empty());
    CHECK(scene.shapes.size() == 5);
    REQUIRE(scene.emitters.size() == 2);
    CHECK(scene.emitters[1].type == EmitterDesc::Type::Envmap);
    CHECK(scene.emitters[1].scale == 0.5f);
    REQUIRE(scene.textures.size() == 1);
    CHECK(scene.textures[0].nearestFilter);
    CHECK(scene.bsdfs[static_cast<size_t>(scene.shapes[0].bsdf)].reflectance.texture == 0);

    const SceneRaycaster raycaster(scene);
    // Tetrahedra (4 + a square pyramid of 6), a serialized quad (2) and triangle (1), a light.
    CHECK(raycaster.TriangleCount() == 15);
    CheckNear(raycaster.Bounds().min, {-3, -3, -1});
    CheckNear(raycaster.Bounds().max, {5, 4, 1});
    // The binary PLY's per-vertex normals shade; its uvs interpolate.
    const auto hit = raycaster.Intersect({{0.2f, 0.2f, 5}, {0, 0, -1}});
    REQUIRE(hit);
    CHECK(hit->shape == 0);
    CHECK(hit->t == Approx(5 - 0.6f));
    CheckNear(hit->ng, Normalize({1, 1, 1}));
    CHECK(Length(hit->shading.n) == Approx(1.0f));
    CHECK(hit->uv.x == Approx(0.2f));
    CHECK(hit->uv.y == Approx(0.2f));
}
