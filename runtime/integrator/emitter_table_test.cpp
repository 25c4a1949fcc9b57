// The emitter table: one entry per emissive triangle, sphere and environment, each picked in
// proportion to its power, and the probabilities the strategies' densities are built from.
#include "emitter/emitter.h"
#include "integrator/emitter_table.h"
#include "integrator/environment_sampling.h"
#include "raycast/scene_raycaster.h"
#include "sampler/pcg32.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace aether::rt;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

float Luminance(float r, float g, float b) {
    return Rgb(r, g, b).Luminance();
}

// Shapes 0 and 2 emit (rectangles of area 1 and 16, two triangles each), shape 1 does not,
// shape 3 is an emissive sphere of radius 0.5 (area π); one constant environment.
const char* const kScene = R"(<scene version="3.0.0">
    <shape type="rectangle" id="small">
        <transform name="to_world"><scale value="0.5"/><translate z="-3"/></transform>
        <emitter type="area"><rgb name="radiance" value="1, 2, 3"/></emitter>
    </shape>
    <shape type="rectangle" id="wall">
        <transform name="to_world"><scale value="3"/><translate z="-4"/></transform>
        <bsdf type="diffuse"/>
    </shape>
    <shape type="rectangle" id="large">
        <transform name="to_world"><scale value="2"/><translate x="1" z="-2"/></transform>
        <emitter type="area">
            <rgb name="radiance" value="0.5"/><float name="sampling_weight" value="2"/>
        </emitter>
    </shape>
    <shape type="sphere" id="ball">
        <point name="center" x="0" y="1" z="1"/><float name="radius" value="0.5"/>
        <emitter type="area"><rgb name="radiance" value="4"/></emitter>
    </shape>
    <emitter type="constant"><rgb name="radiance" value="0.1, 0.2, 0.3"/></emitter>
</scene>)";

// A scene's description, geometry, emitters and emitter table.
struct Fixture {
    SceneDescription scene;
    SceneRaycaster raycaster{scene};
    std::vector<Emitter> emitters = BuildEmitters(scene);
    std::vector<std::optional<EnvironmentDistribution>> environments = Environments();
    EmitterTable table{scene, raycaster, environments};

    explicit Fixture(const std::string& xml = kScene)
        : scene(LoadSceneDescriptionFromString(xml, "emitters.xml")) {}

    std::vector<std::optional<EnvironmentDistribution>> Environments() const {
        std::vector<std::optional<EnvironmentDistribution>> result(emitters.size());
        for (size_t i = 0; i < emitters.size(); ++i) {
            if (std::holds_alternative<ConstantEmitter>(emitters[i])) {
                result[i].emplace(emitters[i]);
            }
        }
        return result;
    }
    int EmitterOf(int shape) const { return scene.shapes[static_cast<size_t>(shape)].emitter; }
    int Environment() const {
        for (size_t i = 0; i < scene.emitters.size(); ++i) {
            if (scene.emitters[i].type == EmitterDesc::Type::Constant) {
                return static_cast<int>(i);
            }
        }
        return -1;
    }
};

// A scene of the unit rectangle (two triangles of area 2) emitting `radiance` and `emitter`.
std::string LitRectangle(const std::string& radiance, const std::string& emitter) {
    return R"(<scene version="3.0.0"><shape type="rectangle"><emitter type="area">)"
           "<rgb name=\"radiance\" value=\""
           + radiance + "\"/></emitter></shape>" + emitter + "</scene>";
}

// The powers the header promises, from the scene's numbers: luminance × area × π × sampling
// weight for surfaces; for the environment luminance × π × (π r²) × weight, r the radius of
// the scene's bounding sphere.
struct Powers {
    float small, large, ball, environment;
    float Total() const { return 2 * small + 2 * large + ball + environment; }
};

Powers ExpectedPowers(const SceneRaycaster& raycaster) {
    const Bounds3f& b = raycaster.Bounds();
    const float r = 0.5f * Length(b.max - b.min);
    return {
        Luminance(1, 2, 3) * 0.5f * kPi,           // each of two triangles of area 1/2
        Luminance(0.5f, 0.5f, 0.5f) * 8 * kPi * 2, // each of two triangles of area 8
        4 * kPi * kPi,                             // luminance 4, area π
        Luminance(0.1f, 0.2f, 0.3f) * kPi * kPi * r * r,
    };
}

} // namespace

TEST_CASE("the table has an entry per emissive triangle, sphere and environment",
          "[integrator][emitter_table]") {
    const Fixture f;
    REQUIRE_FALSE(f.table.Empty());
    // Entries: two triangles of shape 0, two of shape 2, the sphere, the environment.
    int triangles = 0, spheres = 0, environments = 0;
    for (int i = 0; i < 6; ++i) {
        const EmissivePrimitive& e = f.table.Entry(i);
        if (e.shape < 0) {
            ++environments;
            CHECK(e.emitter == f.Environment());
            CHECK(e.area == 0);
        } else if (e.sphere) {
            ++spheres;
            CHECK(e.shape == 3);
            CHECK(e.area == Approx(kPi));
        } else {
            ++triangles;
            CHECK((e.shape == 0 || e.shape == 2));
            CHECK(e.emitter == f.EmitterOf(e.shape));
            CHECK(e.area == Approx(e.shape == 0 ? 0.5f : 8.0f));
        }
    }
    CHECK(triangles == 4);
    CHECK(spheres == 1);
    CHECK(environments == 1);
    REQUIRE(f.table.Environments().size() == 1);
    CHECK(f.table.Entry(f.table.Environments()[0]).shape == -1);
}

TEST_CASE("each entry's probability is its power over the total", "[integrator][emitter_table]") {
    const Fixture f;
    const Powers p = ExpectedPowers(f.raycaster);
    for (uint32_t t = 0; t < 2; ++t) {
        CHECK(f.table.ShapePMF(0, t) == Approx(p.small / p.Total()).epsilon(1e-5));
        CHECK(f.table.ShapePMF(2, t) == Approx(p.large / p.Total()).epsilon(1e-5));
    }
    CHECK(f.table.ShapePMF(3, 0) == Approx(p.ball / p.Total()).epsilon(1e-5));
    CHECK(f.table.EnvironmentPMF(f.Environment())
          == Approx(p.environment / p.Total()).epsilon(1e-5));
}

TEST_CASE("the area density is the entry's probability over its area",
          "[integrator][emitter_table]") {
    const Fixture f;
    for (uint32_t t = 0; t < 2; ++t) {
        CHECK(f.table.AreaDensity(0, t) == Approx(f.table.ShapePMF(0, t) / 0.5f));
        CHECK(f.table.AreaDensity(2, t) == Approx(f.table.ShapePMF(2, t) / 8));
    }
    CHECK(f.table.AreaDensity(3, 0) == Approx(f.table.ShapePMF(3, 0) / kPi));
}

TEST_CASE("the entries' probabilities sum to one", "[integrator][emitter_table]") {
    const Fixture f;
    float sum = f.table.EnvironmentPMF(f.Environment());
    for (int s = 0; s < 4; ++s) {
        const int triangles = f.raycaster.SphereShape(s) ? 1 : 2;
        for (int t = 0; t < triangles; ++t) {
            sum += f.table.ShapePMF(s, static_cast<uint32_t>(t));
        }
    }
    CHECK(sum == Approx(1).epsilon(1e-6));
}

TEST_CASE("a shape that does not emit has probability and density 0",
          "[integrator][emitter_table]") {
    const Fixture f;
    CHECK(f.table.ShapePMF(1, 0) == 0);
    CHECK(f.table.ShapePMF(1, 1) == 0);
    CHECK(f.table.AreaDensity(1, 0) == 0);
    CHECK(f.table.ShapePMF(-1, 0) == 0);
    CHECK(f.table.ShapePMF(4, 0) == 0);
    // An emitter that is not an environment has no environment probability.
    CHECK(f.table.EnvironmentPMF(f.EmitterOf(0)) == 0);
}

TEST_CASE("Sample returns the probability of the entry it picks", "[integrator][emitter_table]") {
    const Fixture f;
    Pcg32 rng(21, 22);
    for (int k = 0; k < 10000; ++k) {
        float pmf = -1;
        const std::optional<int> i = f.table.Sample(rng.NextFloat(), &pmf);
        REQUIRE(i);
        const EmissivePrimitive& e = f.table.Entry(*i);
        const float expected = e.shape < 0 ? f.table.EnvironmentPMF(e.emitter)
                                           : f.table.ShapePMF(e.shape, e.primitive);
        CHECK(pmf == Approx(expected).epsilon(1e-6));
    }
}

TEST_CASE("Sample picks each entry as often as its probability", "[integrator][emitter_table]") {
    const Fixture f;
    Pcg32 rng(23, 24);
    constexpr int kN = 200000;
    std::vector<int> counts(6, 0);
    std::vector<float> pmfs(6, 0);
    for (int k = 0; k < kN; ++k) {
        float pmf = 0;
        const int i = *f.table.Sample(rng.NextFloat(), &pmf);
        REQUIRE(i < 6);
        ++counts[static_cast<size_t>(i)];
        pmfs[static_cast<size_t>(i)] = pmf;
    }
    for (int i = 0; i < 6; ++i) {
        // Binomial counts: five standard errors sqrt(p (1 - p) / N) (below 0.006 here), a
        // false failure probability under 6e-7 per entry; the stream is seeded.
        const double p = pmfs[static_cast<size_t>(i)];
        const double frequency = static_cast<double>(counts[static_cast<size_t>(i)]) / kN;
        INFO("entry " << i << ": frequency " << frequency << ", pmf " << p);
        CHECK(counts[static_cast<size_t>(i)] > 0);
        CHECK(std::abs(frequency - p) <= 5 * std::sqrt(p * (1 - p) / kN));
    }
}

TEST_CASE("a point light's power is its luminous intensity times 4 pi",
          "[integrator][emitter_table]") {
    const Fixture f(LitRectangle("1", R"(<emitter type="point">
        <point name="position" value="0, 0, 1"/><rgb name="intensity" value="3"/>
    </emitter>)"));
    const EmitterTable& table = f.table;
    // Each triangle: 1 × 2 × π; the point: 3 × 4π.
    const float triangle = 2 * kPi, point = 12 * kPi;
    const float total = 2 * triangle + point;
    CHECK(table.ShapePMF(0, 0) == Approx(triangle / total));
    int points = 0;
    for (int i = 0; i < 3; ++i) {
        if (table.Entry(i).point) {
            ++points;
            CHECK(table.Entry(i).shape == -1);
        }
    }
    CHECK(points == 1);
    CHECK(table.Environments().empty());
}

TEST_CASE("emitters that all give off nothing are picked uniformly",
          "[integrator][emitter_table]") {
    const Fixture f(LitRectangle(
        "0", R"(<emitter type="constant"><rgb name="radiance" value="0"/></emitter>)"));
    const EmitterTable& table = f.table;
    const int environment = f.Environment();
    CHECK(table.ShapePMF(0, 0) == Approx(1.0f / 3));
    CHECK(table.ShapePMF(0, 1) == Approx(1.0f / 3));
    CHECK(table.EnvironmentPMF(environment) == Approx(1.0f / 3));
}

TEST_CASE("a scene without emitters has an empty table", "[integrator][emitter_table]") {
    const Fixture f(
        R"(<scene version="3.0.0"><shape type="rectangle"><bsdf type="diffuse"/></shape></scene>)");
    const EmitterTable& table = f.table;
    CHECK(table.Empty());
    float pmf = -1;
    CHECK_FALSE(table.Sample(0.5f, &pmf));
    CHECK(table.ShapePMF(0, 0) == 0);
}
