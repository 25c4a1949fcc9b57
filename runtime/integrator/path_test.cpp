// Paths with memoized densities: each slot's density is its strategy's density at its own
// vertex, slices keep the memos, Russian roulette is part of the bounce's density, MIS weights
// come from the candidates' strategies, paths through rough glass keep their densities, and
// the path tracer built from them is unbiased in furnaces.
#include "estimator/mis.h"
#include "integrator/combine.h"
#include "integrator/path.h"
#include "integrator/render_scene.h"
#include "raycast/visibility.h"
#include "sampler/sampler.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <numbers>
#include <string>

using namespace aether::rt;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// A perspective camera of an 8 × 8 film with a box filter, placed by a <lookat>'s attributes.
std::string Sensor(const std::string& fov, const std::string& lookat) {
    return R"(
    <sensor type="perspective">
        <float name="fov" value=")"
           + fov + R"("/>
        <transform name="to_world"><lookat )"
           + lookat + R"(/></transform>
        <film type="hdrfilm">
            <integer name="width" value="8"/><integer name="height" value="8"/><rfilter type="box"/>
        </film>
    </sensor>)";
}

// Inside the boxes below (moved by x along x), looking at the back wall.
std::string BoxSensor(float x = 0) {
    const std::string cx = std::to_string(x);
    return Sensor("70",
                  "origin=\"" + cx + ", 0, 0.8\" target=\"" + cx + ", 0, -1\" up=\"0, 1, 0\"");
}

// A closed box (the cube's normals turned inwards) of diffuse albedo `albedo`, lit by a
// rectangle below the ceiling facing down with radiance 10 (two-sided diffuse of the same
// albedo, so that no bounce ends on its back), the camera inside; all moved by x along x.
std::string Box(const std::string& albedo, float x = 0) {
    const std::string diffuse =
        R"(<bsdf type="diffuse"><rgb name="reflectance" value=")" + albedo + R"("/></bsdf>)";
    const std::string cx = std::to_string(x);
    return "<scene version=\"3.0.0\">" + BoxSensor(x) + R"(
    <shape type="cube">
        <transform name="to_world"><translate x=")"
           + cx + R"("/></transform>
        <boolean name="flip_normals" value="true"/>)"
           + diffuse + R"(
    </shape>
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/><rotate x="1" angle="90"/><translate x=")"
           + cx + R"(" y="0.98"/>
        </transform>
        <bsdf type="twosided">)"
           + diffuse + R"(</bsdf>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>
</scene>)";
}

// The box lit by a diffuse sphere light instead, which the walls see from outside.
std::string SphereBox() {
    return std::string("<scene version=\"3.0.0\">") + BoxSensor() + R"(
    <bsdf type="diffuse" id="walls"/>
    <shape type="cube">
        <boolean name="flip_normals" value="true"/><ref id="walls"/>
    </shape>
    <shape type="sphere">
        <point name="center" x="0.2" y="0.5" z="-0.3"/><float name="radius" value="0.25"/>
        <ref id="walls"/>
        <emitter type="area"><rgb name="radiance" value="5"/></emitter>
    </shape>
</scene>)";
}

constexpr int kSphereShape = 1;

// A diffuse floor under constant environments of the given radiances, the camera above it.
std::string Sky(const std::vector<std::string>& radiances) {
    std::string xml = "<scene version=\"3.0.0\">"
                      + Sensor("50", R"(origin="0, 2, 0" target="0, 0, 0" up="0, 0, 1")") + R"(
    <shape type="rectangle">
        <transform name="to_world"><scale value="100"/><rotate x="1" angle="-90"/></transform>
        <bsdf type="diffuse"/>
    </shape>)";
    for (const std::string& r : radiances) {
        xml += "<emitter type=\"constant\"><rgb name=\"radiance\" value=\"" + r + "\"/></emitter>";
    }
    return xml + "</scene>";
}

struct Setup {
    std::unique_ptr<RenderScene> scene;
    Sampler sampler{IndependentSampler(5)};
    std::unique_ptr<PathArena> arena = std::make_unique<PathArena>();
    PathContext context{};
    int x = 0, y = 0;

    explicit Setup(const std::string& xml, int rouletteDepth = 5)
        : scene(BuildRenderScene(LoadSceneDescriptionFromString(xml, "paths.xml"))) {
        context = {scene.get(), &sampler, {0, 0}, arena.get(), nullptr, nullptr, rouletteDepth};
    }
    // Starts pixel sample k: its own pixel and stream, a film position jittered in the pixel.
    void Start(int k) {
        arena->Clear();
        x = k % scene->width;
        y = (k / scene->width) % scene->height;
        sampler.StartPixelSample(x, y, static_cast<uint32_t>(k / (scene->width * scene->height)));
        const Vec2f jitter = sampler.Get2D();
        context.pFilm = {static_cast<float>(x) + jitter.x, static_cast<float>(y) + jitter.y};
    }
    // The camera prefix and `bounces` BSDF bounces, sampled.
    Path Camera(int bounces) const {
        Path path(context);
        path.Append(StrategyId::SensorPosition);
        path.Append(StrategyId::SensorDirection, x, y);
        for (int b = 0; b < bounces; ++b) {
            path.Append(StrategyId::BsdfBounce);
        }
        path.Sample();
        return path;
    }
    // Calls f(camera path) for pixel samples 0 .. count - 1.
    template <class F>
    void ForEach(int count, int bounces, F&& f) {
        for (int k = 0; k < count; ++k) {
            Start(k);
            f(Camera(bounces));
        }
    }
    // Calls f(camera path, n, direct) for every prefix of n >= 2 vertices of those paths,
    // `direct` the prefix completed by direct emitter sampling.
    template <class F>
    void ForEachDirect(int count, int bounces, F&& f);
};

Path Direct(const Path& camera, int64_t n) {
    Path direct = camera.Slice(0, n);
    direct.Append(StrategyId::EmitterDirect);
    direct.Sample();
    return direct;
}

template <class F>
void Setup::ForEachDirect(int count, int bounces, F&& f) {
    ForEach(count, bounces, [&](const Path& cam) {
        for (int64_t n = 2; n <= cam.Size(); ++n) {
            f(cam, n, Direct(cam, n));
        }
    });
}

bool Close(float a, float b, float tolerance) {
    return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

// How far a bounce's memoized density may stray from its recomputation from the vertices
// through the rounding of the ray's origin alone, for tests of other properties of the slot:
// the memo takes cos θ at the previous vertex from the sampled direction, traced from an
// origin moved off the surface (raycast/visibility.h: 2^-17 of the largest coordinate per
// component, at most 2^-15 (1 + max |p|) along any direction), so the direction to the hit
// differs from the sampled one by up to that over the distance, plus the frames' rounding
// (1e-6), and the densities by that over |cos θ|. Whether the two agree exactly, as MIS needs,
// is the memoized-density tests' subject.
float BounceTolerance(const Path& path, int64_t i) {
    const Vertex& a = path[i - 1];
    const Vertex& b = path[i];
    if (b.kind != Vertex::Kind::Surface) {
        return 1e-4f;
    }
    const Vec3f d = b.p - a.p;
    const float distance = Length(d);
    const float extent = std::max({std::abs(a.p.x), std::abs(a.p.y), std::abs(a.p.z)});
    const float direction = 0x1p-15f * (1 + extent) / distance + 1e-6f;
    return 1e-4f + direction / std::abs(Dot(a.shading.n, d / distance));
}

// Checks StrategyPdf(Strategy(i), i) == SlotPdf(i) to 1e-4 at a sampled non-Dirac slot;
// returns whether it compared.
bool CheckMemoizedDensity(const Path& path, int64_t i) {
    if (path.SlotDelta(i)) {
        return false;
    }
    const float own = path.StrategyPdf(path.Strategy(i), i);
    if (!Close(own, path.SlotPdf(i), 1e-4f)) {
        INFO("slot " << i << " of " << path.Size() << ", strategy "
                     << static_cast<int>(path.Strategy(i)));
        CHECK(own == Approx(path.SlotPdf(i)).epsilon(1e-4));
    }
    return true;
}

// The same at every sampled slot; returns how many were compared.
int CheckMemoizedDensities(const Path& path) {
    int compared = 0;
    for (int64_t i = 0; i < path.Size(); ++i) {
        compared += CheckMemoizedDensity(path, i) ? 1 : 0;
    }
    return compared;
}

// The cosine-weighted density of the diffuse bounce from vertex a to b, in area measure: what
// the bounce strategy's slot density is without Russian roulette.
float CosineAreaDensity(const Vertex& a, const Vertex& b) {
    const Vec3f d = b.p - a.p;
    const float d2 = LengthSquared(d);
    const Vec3f w = d / std::sqrt(d2);
    return std::abs(Dot(a.shading.n, w)) / kPi * std::abs(Dot(b.ng, w)) / d2;
}

// Calls f on each camera path of 6 bounces, among `count`, that ended early: dark walls
// (albedo 0.1) and Russian roulette from the first bounce end most of them. Returns how many.
template <class F>
int ForEachEndedPath(int count, F&& f) {
    Setup s(Box("0.1"), 0);
    int ended = 0;
    s.ForEach(count, 6, [&](const Path& cam) {
        if (!cam.Complete()) {
            ++ended;
            f(cam);
        }
    });
    return ended;
}

// A stand-in for a vertex strategy the compiler generates (runtime/integrator/vertex_strategy.h):
// a cosine-weighted direction about the shading normal (Malley's method), to the surface it
// reaches, with the density per unit area of CosineAreaDensity.
bool SampleCosineVertex(const VertexSampling& s, Vertex* v, float* pdf) {
    const Vec2f u = s.context->sampler->Get2D();
    const float r = std::sqrt(u.x), phi = 2 * kPi * u.y;
    const Vec3f local{r * std::cos(phi), r * std::sin(phi), std::sqrt(std::max(0.0f, 1 - u.x))};
    const Vec3f w = s.back->shading.ToWorld(local);
    if (!IntersectScene(s, s.back->p, w, v)) {
        return false;
    }
    *pdf = CosineAreaDensity(*s.back, *v);
    return true;
}

float CosineVertexPdf(const VertexSampling& s, const Vertex& v) {
    return Dot(v.p - s.back->p, s.back->shading.n) > 0 ? CosineAreaDensity(*s.back, v) : 0.0f;
}

const VertexStrategy kCosineVertex[] = {{"cosine_vertex", SampleCosineVertex, CosineVertexPdf}};

} // namespace

// A slot of a strategy written in the language: its density is the one its Sample reports and
// its Pdf evaluates, and the path's throughput is the BSDF's f |cos θ| |cos θ'| / d² over that
// density per unit area: with cosine sampling of a diffuse albedo of 0.7, 0.7 per bounce, so a
// path that ends on the light's front (radiance 10) contributes 10 · 0.7^(bounces - 1).
TEST_CASE("a vertex strategy of the language extends paths with its density and the throughput",
          "[integrator][path]") {
    Setup s(Box("0.7"), 64);
    s.context.strategies = kCosineVertex;
    int lit = 0, compared = 0;
    for (int k = 0; k < 2000; ++k) {
        s.Start(k);
        Path cam(s.context);
        cam.Append(StrategyId::SensorPosition);
        cam.Append(StrategyId::SensorDirection, s.x, s.y);
        for (int b = 0; b < 4; ++b) {
            cam.Append(GeneratedStrategy(0));
        }
        cam.Sample();
        REQUIRE(cam.Complete()); // a closed box: every ray reaches a wall
        for (int64_t i = 2; i < cam.Size(); ++i) {
            REQUIRE(cam.Strategy(i) == GeneratedStrategy(0));
            const float expected = CosineAreaDensity(cam[i - 1], cam[i]);
            CHECK(cam.SlotPdf(i) == Approx(expected).epsilon(1e-4));
            CHECK(cam.StrategyPdf(GeneratedStrategy(0), i) == Approx(expected).epsilon(1e-4));
            ++compared;
            const Rgb c = cam.Slice(0, i + 1).Contribution();
            if (!c.IsBlack()) {
                ++lit;
                CHECK(c.r == Approx(10 * std::pow(0.7f, float(i - 1))).epsilon(1e-4));
            }
        }
    }
    CHECK(compared == 2000 * 4);
    CHECK(lit > 50);
}

TEST_CASE("a camera path's memoized densities are its strategies' densities",
          "[integrator][path]") {
    Setup s(Box("0.7"));
    int compared = 0;
    s.ForEach(2000, 5, [&](const Path& cam) {
        REQUIRE(cam.Size() >= 2);
        compared += CheckMemoizedDensities(cam);
    });
    CHECK(compared > 2000 * 6);
}

// A bounce's density is evaluated when first asked for, from the vertices it was sampled
// after: asked for first through a slice that begins later (whose own predecessors differ), it
// is still the camera path's density there, which the camera path then reads.
TEST_CASE("a bounce density evaluated first through a later slice is the path's own",
          "[integrator][path]") {
    Setup s(Box("0.7"));
    int compared = 0;
    s.ForEach(500, 5, [&](const Path& cam) {
        const Path later = cam.Slice(1, cam.Size());
        for (int64_t k = 1; k < later.Size(); ++k) {
            const float throughSlice = later.SlotPdf(k);
            CHECK(throughSlice == cam.SlotPdf(k + 1));
            CHECK(throughSlice == cam.StrategyPdf(cam.Strategy(k + 1), k + 1));
            ++compared;
        }
    });
    CHECK(compared > 500);
}

TEST_CASE("the camera's two slots have density 1", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.Start(3);
    const Path cam = s.Camera(0);
    REQUIRE(cam.Complete());
    CHECK(cam.SlotPdf(0) == 1);
    CHECK(cam.SlotPdf(1) == 1);
    CHECK(cam.StrategyPdf(StrategyId::SensorPosition, 0) == 1);
    CHECK(cam.StrategyPdf(StrategyId::SensorDirection, 1) == 1);
    CHECK(cam[0].kind == Vertex::Kind::Sensor);
    CHECK(cam[1].kind == Vertex::Kind::Surface);
}

TEST_CASE("a bounce's density is the cosine density times the geometry term",
          "[integrator][path]") {
    Setup s(Box("0.7"), 64);
    s.ForEach(500, 4, [](const Path& cam) {
        REQUIRE(cam.Complete());
        for (int64_t i = 2; i < cam.Size(); ++i) {
            const float expected = CosineAreaDensity(cam[i - 1], cam[i]);
            CHECK(cam.StrategyPdf(StrategyId::BsdfBounce, i) == Approx(expected).epsilon(1e-4));
            CHECK(cam.SlotPdf(i) == Approx(expected).epsilon(BounceTolerance(cam, i)));
        }
    });
}

TEST_CASE("an emitter-completed path's density is its strategy's density: rectangle light",
          "[integrator][path]") {
    Setup s(Box("0.7"));
    int compared = 0;
    s.ForEachDirect(2000, 3, [&](const Path&, int64_t n, const Path& direct) {
        REQUIRE(direct.Complete());
        compared += CheckMemoizedDensity(direct, n) ? 1 : 0;
    });
    CHECK(compared > 2000 * 3);
}

TEST_CASE("an emitter-completed path's density is its strategy's density: sphere light",
          "[integrator][path]") {
    Setup s(SphereBox());
    int compared = 0;
    s.ForEachDirect(2000, 3, [&](const Path& cam, int64_t n, const Path& direct) {
        if (cam[n - 1].shape != kSphereShape) { // from the walls, outside the sphere
            compared += CheckMemoizedDensity(direct, n) ? 1 : 0;
        }
    });
    CHECK(compared > 2000);
}

// Emitter sampling memoizes the bounce density of the vertex it finds, which MIS reads instead
// of evaluating it; the memo must be that evaluation, bit for bit (both the same arithmetic),
// on area lights, sphere lights (through the cone) and environments.
TEST_CASE("the bounce density memoized by emitter sampling is the one StrategyPdf evaluates",
          "[integrator][path]") {
    for (const std::string& xml : {Box("0.7"), SphereBox(), Sky({"0.5", "1 0.5 0.25"})}) {
        Setup s(xml);
        int compared = 0;
        s.ForEachDirect(500, 3, [&](const Path& cam, int64_t n, const Path& direct) {
            if (!direct.Complete()) {
                return;
            }
            ++compared;
            CHECK(direct.MemoizedPdf(StrategyId::BsdfBounce, n)
                  == direct.StrategyPdf(StrategyId::BsdfBounce, n));
            CHECK(direct.MemoizedPdf(StrategyId::EmitterDirect, n) == direct.SlotPdf(n));
            // A strategy without a memo at the slot is evaluated.
            if (n < cam.Size()) {
                CHECK(cam.MemoizedPdf(StrategyId::EmitterDirect, n)
                      == cam.StrategyPdf(StrategyId::EmitterDirect, n));
            }
        });
        // Every camera path's first surface vertex connects (the camera sees only surfaces).
        CHECK(compared >= 500);
    }
}

// Slices share their vertices with the path they come from; a slice completed by another
// strategy gets a vertex of its own and leaves the original's untouched.
TEST_CASE("completing a slice leaves the path it came from unchanged", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.ForEach(200, 4, [&](const Path& cam) {
        if (cam.Size() < 4) {
            return;
        }
        const Vec3f before = cam[3].p;
        const float pdfBefore = cam.SlotPdf(3);
        Path direct = cam.Slice(0, 3);
        direct.Append(StrategyId::EmitterDirect);
        direct.Sample();
        CHECK(cam[3].p == before);
        CHECK(cam.SlotPdf(3) == pdfBefore);
        CHECK(cam.Strategy(3) == StrategyId::BsdfBounce);
        Path copy = direct;
        CHECK(copy.Size() == direct.Size());
        for (int64_t i = 0; i < copy.Size(); ++i) {
            CHECK(copy[i].p == direct[i].p);
        }
    });
}

// One pixel sample may create more vertices than the arena's inline block holds (64): the
// later ones go to heap blocks, and the earlier ones stay where they are.
TEST_CASE("a pixel sample with more vertices than the arena's first block", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.Start(7);
    const Path cam = s.Camera(3);
    REQUIRE(cam.Size() >= 3);
    const Vec3f first = cam[2].p;
    std::vector<Path> directs;
    for (int k = 0; k < 300; ++k) {
        directs.push_back(Direct(cam, 3));
    }
    CHECK(s.arena->Size() > 300);
    CHECK(cam[2].p == first);
    for (const Path& direct : directs) {
        REQUIRE(direct.Complete());
        CHECK(direct[2].p == first);
        CHECK(direct.SlotPdf(3) == direct.StrategyPdf(StrategyId::EmitterDirect, 3));
    }
}

// A view reads the slots of the path it views; what is appended to it and sampled is its own,
// and leaves that path alone. Over slots not sampled yet it is an ordinary slice.
TEST_CASE("a slice view reads like a slice, and what it appends is its own", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.ForEach(200, 4, [&](const Path& cam) {
        for (int64_t i = 0; i <= cam.Size(); ++i) {
            for (int64_t j = i; j <= cam.Size(); ++j) {
                const Path slice = cam.Slice(i, j);
                const Path& view = cam.SliceView(i, j);
                REQUIRE(view.SlotCount() == slice.SlotCount());
                CHECK(view.Complete() == slice.Complete());
                CHECK(view.SlotsDifferingFrom(slice) == 0);
                for (int64_t k = 0; k < view.Size(); ++k) {
                    CHECK(view[k].p == slice[k].p);
                    CHECK(view.SlotPdf(k) == slice.SlotPdf(k));
                }
                if (i == 0 && j >= 2) {
                    CHECK(view.Contribution() == slice.Contribution());
                }
            }
        }
        if (cam.Size() < 3) {
            return;
        }
        Path view = cam.SliceView(0, 3);
        const Vec3f third = cam[2].p;
        view.Append(StrategyId::EmitterDirect);
        view.Sample();
        CHECK(cam.SlotCount() >= 3);
        CHECK(cam.Strategy(2) == StrategyId::BsdfBounce);
        CHECK(cam[2].p == third);
        CHECK(view[2].p == third);
        CHECK(view.Strategy(3) == StrategyId::EmitterDirect);
        // The same extension of a copied slice samples the same vertex from the same numbers.
        Path slice = cam.Slice(0, 3);
        slice.Append(StrategyId::EmitterDirect);
        CHECK(view.SlotsDifferingFrom(slice) == 0);
    });
    // A path whose last slots failed: a view reaching them is a slice, incomplete like it.
    s.ForEach(200, 8, [&](const Path& cam) {
        if (cam.Size() < cam.SlotCount()) {
            const Path& view = cam.SliceView(0, cam.SlotCount());
            CHECK(!view.Complete());
            CHECK(view.Size() == cam.Size());
        }
    });
}

// Views of views, copies of extended views and a path assigned a view of itself: each reads
// the slots the equivalent copied slices hold (a view of an extended view reads one array, so
// a range across its shared and own slots is copied).
TEST_CASE("views of extended views and their copies read the right slots", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.ForEach(200, 4, [&](const Path& cam) {
        if (cam.Size() < 4) {
            return;
        }
        Path extended = cam.SliceView(0, 3);
        extended.Append(StrategyId::EmitterDirect);
        extended.Sample();
        if (!extended.Complete()) {
            return;
        }
        const auto same = [](const Path& a, const Path& b) {
            REQUIRE(a.SlotCount() == b.SlotCount());
            CHECK(a.SlotsDifferingFrom(b) == 0);
            for (int64_t k = 0; k < a.Size(); ++k) {
                CHECK(a[k].p == b[k].p);
                CHECK(a.SlotPdf(k) == b.SlotPdf(k));
            }
        };
        const Path copy = extended; // owns every slot
        for (int64_t i = 0; i <= 4; ++i) {
            for (int64_t j = i; j <= 4; ++j) {
                same(extended.SliceView(i, j), copy.Slice(i, j));
                same(extended.SliceView(0, 4).SliceView(i, j), copy.Slice(i, j));
            }
        }
        CHECK(copy[3].p == extended[3].p);
        CHECK(copy[2].p == cam[2].p);
        Path self = copy;
        self = self.SliceView(1, 4);
        same(self, copy.Slice(1, 4));
    });
}

// A vertex on the sphere light itself lies on the boundary between the cone (outside) and
// area sampling (inside); whichever it takes, the sampled point should be another point of
// the sphere, with the density StrategyPdf gives it.
TEST_CASE("a direct connection from a vertex on the sphere light has a consistent density",
          "[integrator][path]") {
    Setup s(SphereBox());
    int onSphere = 0;
    s.ForEachDirect(2000, 3, [&](const Path& cam, int64_t n, const Path& direct) {
        if (cam[n - 1].shape != kSphereShape || direct[n].shape != kSphereShape) {
            return;
        }
        ++onSphere;
        const float distance = Length(direct[n].p - direct[n - 1].p);
        const float strategy = direct.StrategyPdf(StrategyId::EmitterDirect, n);
        INFO("sampled at distance " << distance << ", slot pdf " << direct.SlotPdf(n)
                                    << ", strategy pdf " << strategy);
        CHECK(distance > 1e-4f);
        CHECK(Close(strategy, direct.SlotPdf(n), 1e-4f));
    });
    CHECK(onSphere > 0);
}

TEST_CASE("an emitter-completed path's density is its strategy's density: one environment",
          "[integrator][path]") {
    Setup s(Sky({"0.5"}));
    s.ForEachDirect(500, 0, [](const Path&, int64_t n, const Path& direct) {
        REQUIRE(direct.Complete());
        CHECK(direct[n].kind == Vertex::Kind::Environment);
        CHECK(CheckMemoizedDensity(direct, n));
    });
}

// Either environment's entry yields the same kind of vertex (a direction at infinity), so the
// direct strategy's density there is the sum of both entries' probabilities over 4π; a slot
// that memoizes only the chosen entry's would weight and scale the sample wrongly.
TEST_CASE("an emitter-completed path's density is its strategy's density: two environments",
          "[integrator][path]") {
    Setup s(Sky({"0.5", "0.25"}));
    s.ForEachDirect(200, 0, [](const Path&, int64_t n, const Path& direct) {
        REQUIRE(direct.Complete());
        CHECK(CheckMemoizedDensity(direct, n));
    });
}

// Under a uniform sky of radiance L over an unbounded diffuse floor of albedo a, the reflected
// radiance is a L whatever the direction. Direct emitter sampling alone (no MIS) estimates it:
// uniform directions, so each estimate is 4 a L max(cos, 0) (the floor hides the lower half)
// with mean a L and, as E[max(cos, 0)²] = 1/6, standard deviation a L sqrt(8/3 - 1); 20000
// estimates give a standard error of 0.009 a L, and the tolerance is five of them.
TEST_CASE("direct emitter sampling is unbiased under two environments", "[integrator][path]") {
    Setup s(Sky({"0.5", "0.25"}));
    constexpr int kN = 20000;
    double sum = 0;
    s.ForEachDirect(
        kN, 0, [&](const Path&, int64_t, const Path& direct) { sum += direct.Contribution().g; });
    const double expected = 0.5 * 0.75; // the floor's default albedo 0.5, the sky 0.5 + 0.25
    const double se = expected * std::sqrt(8.0 / 3 - 1) / std::sqrt(kN);
    INFO("mean " << sum / kN << ", expected " << expected << " +- " << se);
    CHECK(std::abs(sum / kN - expected) <= 5 * se);
}

TEST_CASE("a prefix slice keeps the vertices, densities, size and completeness",
          "[integrator][path]") {
    Setup s(Box("0.7"));
    s.Start(11);
    const Path cam = s.Camera(4);
    REQUIRE(cam.Complete());
    REQUIRE(cam.Size() == 6);
    for (int64_t n = 0; n <= cam.Size(); ++n) {
        const Path slice = cam.Slice(0, n);
        INFO("slice of " << n);
        CHECK(slice.Size() == n);
        CHECK(slice.SlotCount() == n);
        CHECK(slice.Complete() == (n > 0));
        for (int64_t i = 0; i < n; ++i) {
            CHECK(slice[i].p == cam[i].p);
            CHECK(slice[i].kind == cam[i].kind);
            CHECK(slice.Strategy(i) == cam.Strategy(i));
            CHECK(slice.SlotPdf(i) == cam.SlotPdf(i));
            CHECK(slice.SlotDelta(i) == cam.SlotDelta(i));
        }
    }
}

TEST_CASE("a slice past a failed slot is incomplete, one before it complete",
          "[integrator][path]") {
    const int ended = ForEachEndedPath(200, [](const Path& cam) {
        const int64_t vertices = cam.Size();
        REQUIRE(vertices < cam.SlotCount());
        const Path upTo = cam.Slice(0, vertices);
        CHECK(upTo.Complete());
        CHECK(upTo.Size() == vertices);
        const Path past = cam.Slice(0, vertices + 1);
        CHECK_FALSE(past.Complete());
        CHECK(past.Size() == vertices);
        CHECK(past.SlotCount() == vertices + 1);
    });
    CHECK(ended > 0);
}

TEST_CASE("a path's density is the product of its slots' densities", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.ForEachDirect(200, 3, [](const Path&, int64_t, const Path& direct) {
        double product = 1;
        for (int64_t i = 0; i < direct.Size(); ++i) {
            product *= direct.SlotPdf(i);
        }
        CHECK(direct.Pdf() == Approx(product).epsilon(1e-5));
    });
}

TEST_CASE("an incomplete path has density and contribution 0", "[integrator][path]") {
    const int ended = ForEachEndedPath(200, [](const Path& cam) {
        CHECK(cam.Pdf() == 0);
        CHECK(cam.Contribution() == Rgb(0));
        CHECK(cam.Integrand() == Rgb(0));
    });
    CHECK(ended > 0);
}

// With cosine sampling of a diffuse albedo a, every bounce's weight is a, so a path that ends
// on the light's front after n - 1 bounces carries a^(n-1) times its radiance.
TEST_CASE("a bounce-completed path's contribution is its throughput times the radiance",
          "[integrator][path]") {
    Setup s(Box("0.7"), 64);
    int lit = 0;
    s.ForEach(2000, 4, [&](const Path& cam) {
        REQUIRE(cam.Complete());
        for (int64_t n = 2; n < cam.Size(); ++n) {
            const Vertex& last = cam[n];
            const bool front = last.emitter >= 0 && Dot(last.ng, cam[n - 1].p - last.p) > 0;
            const float expected = front ? 10 * std::pow(0.7f, static_cast<float>(n - 1)) : 0.0f;
            CHECK(cam.Slice(0, n + 1).Contribution().r == Approx(expected).epsilon(1e-4));
            lit += front ? 1 : 0;
        }
    });
    CHECK(lit > 0);
}

// The emitter-completed path: throughput a^(n-2), then f cos θ |cos θ'| / d² over the slot's
// density, times the radiance where the light's front is visible.
TEST_CASE("an emitter-completed path's contribution is the connection's integrand over its "
          "density",
          "[integrator][path]") {
    Setup s(Box("0.7"), 64);
    int lit = 0;
    s.ForEachDirect(1000, 3, [&](const Path&, int64_t n, const Path& direct) {
        REQUIRE(direct.Complete());
        const Vertex& v = direct[n - 1];
        const Vertex& light = direct[n];
        const Vec3f d = light.p - v.p;
        const float d2 = LengthSquared(d);
        const Vec3f w = d / std::sqrt(d2);
        const bool front = Dot(light.ng, w) < 0;
        const bool visible = Unoccluded(s.scene->raycaster, v.p, v.ng, light.p, light.ng);
        const float g = std::max(0.0f, Dot(v.shading.n, w)) * std::abs(Dot(light.ng, w)) / d2;
        const float expected = front && visible ? std::pow(0.7f, static_cast<float>(n - 2))
                                                      * (0.7f / kPi) * g * 10 / direct.SlotPdf(n)
                                                : 0.0f;
        CHECK(direct.Contribution().r == Approx(expected).epsilon(1e-3).margin(1e-6));
        lit += expected > 0 ? 1 : 0;
    });
    CHECK(lit > 0);
}

namespace {

// The power and balance heuristics of a candidate's density and the other's.
float Heuristic(MisHeuristic h, float own, float other) {
    return h == MisHeuristic::Power ? own * own / (own * own + other * other) : own / (own + other);
}

// Calls f(h, bounce candidate, direct candidate, n) for the candidates of both heuristics at
// every prefix of a camera path in the box (moved by x) where the bounce was sampled.
template <class F>
void ForEachPair(float x, F&& f) {
    Setup s(Box("0.7", x));
    for (const MisHeuristic h : {MisHeuristic::Power, MisHeuristic::Balance}) {
        s.ForEachDirect(1000, 3, [&](const Path& cam, int64_t n, const Path& direct) {
            if (n < cam.Size()) {
                f(h, cam.Slice(0, n + 1), direct, n);
            }
        });
    }
}

} // namespace

TEST_CASE("both complete candidates are yielded with weights in 0 to 1", "[integrator][path]") {
    ForEachPair(0, [](MisHeuristic h, const Path& bsdf, const Path& direct, int64_t) {
        int yielded = 0;
        for (const Combination& c : Combinations(h, {&bsdf, &direct})) {
            CHECK(c.path == (yielded == 0 ? &bsdf : &direct));
            CHECK(c.Weight() >= 0);
            CHECK(c.Weight() <= 1);
            ++yielded;
        }
        CHECK(yielded == 2);
    });
}

// A candidate's weight comes from its own density and the other strategy's at its path. At
// the point x a candidate reached, the other strategy's weight is the heuristic of its density
// and this one's there (StrategyPdf both: what Combinations computes for a direct candidate,
// whose memo equals its StrategyPdf, tested above); MIS is unbiased only if the two sum to 1.
// In the box at the origin and in the same box 1000 units away, where ray origins move off
// the surfaces by up to 2^-15 × 1000.
TEST_CASE("the two candidates' weights at the same point sum to one", "[integrator][path]") {
    const float x = GENERATE(0.0f, 1000.0f);
    int both = 0;
    ForEachPair(x, [&](MisHeuristic h, const Path& bsdf, const Path& direct, int64_t n) {
        for (const Combination& c : Combinations(h, {&bsdf, &direct})) {
            const bool isBsdf = c.path == &bsdf;
            const StrategyId own = isBsdf ? StrategyId::BsdfBounce : StrategyId::EmitterDirect;
            const StrategyId other = isBsdf ? StrategyId::EmitterDirect : StrategyId::BsdfBounce;
            const float pOwn = c.path->StrategyPdf(own, n);
            const float pOther = c.path->StrategyPdf(other, n);
            if (pOther > 0) {
                ++both;
                const float sum = c.Weight() + Heuristic(h, pOther, pOwn);
                if (!(std::abs(sum - 1) <= 1e-4f)) {
                    INFO("box at x = " << x << ", " << (isBsdf ? "bounce" : "direct")
                                       << " candidate, slot " << n << ", own memo "
                                       << c.path->SlotPdf(n) << ", own strategy " << pOwn);
                    CHECK(sum == Approx(1).epsilon(1e-4));
                }
            }
        }
    });
    CHECK(both > 0);
}

TEST_CASE("a candidate that failed is not yielded but still weighs the others",
          "[integrator][path]") {
    int competing = 0; // where the failed bounce could have reached the sampled point
    const int ended = ForEachEndedPath(500, [&competing](const Path& cam) {
        const int64_t n = cam.Size();
        const Path bsdf = cam.Slice(0, n + 1); // its last slot failed
        const Path direct = Direct(cam, n);
        REQUIRE_FALSE(bsdf.Complete());
        REQUIRE(direct.Complete());
        int yielded = 0;
        for (const Combination& c : Combinations(MisHeuristic::Power, {&bsdf, &direct})) {
            ++yielded;
            CHECK(c.path == &direct);
            const float pOwn = direct.SlotPdf(n);
            const float pBsdf = direct.StrategyPdf(StrategyId::BsdfBounce, n);
            competing += pBsdf > 0 ? 1 : 0;
            CHECK(c.Weight() == Approx(Heuristic(MisHeuristic::Power, pOwn, pBsdf)).epsilon(1e-4));
        }
        CHECK(yielded == 1);
    });
    CHECK(ended > 0);
    CHECK(competing > 0);
}

// What a compiled integrator computes where it knows the candidates differ in slot n alone
// (combine.h): the ratio of that slot, then the heuristic of the ratios. MIS needs the same
// weight whichever way it is formed, so these compare bit for bit.
TEST_CASE("weights from the differing slot's ratio are the run-time comparison's, bit for bit",
          "[integrator][path]") {
    int compared = 0;
    ForEachPair(0, [&](MisHeuristic h, const Path& bsdf, const Path& direct, int64_t n) {
        const Path* const candidates[] = {&bsdf, &direct};
        const float bsdfWeight =
            WeightFromRatios(h, {1.0f, SlotDensityRatio(bsdf, n, StrategyId::EmitterDirect)}, 0);
        const float directWeight =
            WeightFromRatios(h, {SlotDensityRatio(direct, n, bsdf.Strategy(n)), 1.0f}, 1);
        CHECK(bsdfWeight == CandidateWeight(h, candidates, 0));
        CHECK(directWeight == CandidateWeight(h, candidates, 1));
        compared += directWeight < 1 ? 1 : 0; // the bounce could have sampled the point
    });
    CHECK(compared > 0);
    // A bounce that failed still weighs the emitter's candidate.
    const int ended = ForEachEndedPath(500, [](const Path& cam) {
        const int64_t n = cam.Size();
        const Path bsdf = cam.Slice(0, n + 1);
        const Path direct = Direct(cam, n);
        const Path* const candidates[] = {&bsdf, &direct};
        CHECK(WeightFromRatios(MisHeuristic::Power,
                               {SlotDensityRatio(direct, n, bsdf.Strategy(n)), 1.0f}, 1)
              == CandidateWeight(MisHeuristic::Power, candidates, 1));
    });
    CHECK(ended > 0);
}

TEST_CASE("a slot's density ratio is 1 for the path's own strategy", "[integrator][path]") {
    Setup s(Box("0.7"));
    s.ForEachDirect(100, 3, [](const Path& cam, int64_t n, const Path& direct) {
        for (int64_t k = 0; k < cam.Size(); ++k) {
            CHECK(SlotDensityRatio(cam, k, cam.Strategy(k)) == 1.0f);
        }
        CHECK(SlotDensityRatio(direct, n, StrategyId::EmitterDirect) == 1.0f);
    });
}

// The ratios of a list of slots against the strategies another candidate holds there are
// DensityRatio's against that candidate (which finds the slots itself), bit for bit: the
// emitter-completed prefix [lens, camera ray, bounce, emitter] against [lens, camera ray,
// emitter, bounce], whose strategies differ in slots 2 and 3. A second light on the floor,
// facing the first, lets a bounce that reached one light connect to the other, which a bounce
// from there could reach too: both factors are then evaluated and not 0.
TEST_CASE("a list of slots' density ratios is the ratio against a path of those strategies",
          "[integrator][path]") {
    std::string xml = Box("0.7");
    xml.insert(xml.rfind("</scene>"), R"(
    <shape type="rectangle">
        <transform name="to_world">
            <scale value="0.3"/><rotate x="1" angle="-90"/><translate y="-0.98"/>
        </transform>
        <bsdf type="twosided"><bsdf type="diffuse"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="10"/></emitter>
    </shape>)");
    Setup s(xml);
    int compared = 0, nonzero = 0;
    s.ForEachDirect(1000, 2, [&](const Path&, int64_t n, const Path& direct) {
        if (n != 3) {
            return;
        }
        Path other(s.context);
        other.Append(StrategyId::SensorPosition);
        other.Append(StrategyId::SensorDirection, s.x, s.y);
        other.Append(StrategyId::EmitterDirect);
        other.Append(StrategyId::BsdfBounce);
        const float listed =
            SlotDensityRatio(direct, {{2, StrategyId::EmitterDirect}, {3, StrategyId::BsdfBounce}});
        CHECK(listed == DensityRatio(direct, other));
        ++compared;
        nonzero += listed != 0 ? 1 : 0;
    });
    CHECK(compared > 0);
    CHECK(nonzero > 0);
}

// The emitter strategy compares its samples with the bounce's density, roulette included.
TEST_CASE("Russian roulette ends some paths early and keeps the densities consistent",
          "[integrator][path]") {
    Setup s(Box("0.2"), 0);
    int early = 0;
    s.ForEach(2000, 6, [&](const Path& cam) {
        early += cam.Complete() ? 0 : 1;
        for (int64_t n = 2; n <= cam.Size(); ++n) {
            CheckMemoizedDensity(Direct(cam, n), n);
        }
        for (int64_t i = 2; i < cam.Size(); ++i) {
            CHECK(cam.StrategyPdf(StrategyId::BsdfBounce, i)
                  == Approx(cam.SlotPdf(i)).epsilon(BounceTolerance(cam, i)));
        }
    });
    CHECK(early > 0);
}

// With roulette from the first bounce, bounce i survives with q_i = min(0.95, max β_{i-1}),
// and β_i = β_{i-1} a / q_i: for a = 0.2, q = 0.95, 0.2105, then 0.2 for ever. The slot's
// density is q_i times the cosine density.
TEST_CASE("a rouletted bounce's density includes its survival probability", "[integrator][path]") {
    Setup s(Box("0.2"), 0);
    std::array<float, 8> q{};
    float beta = 1;
    for (size_t i = 2; i < q.size(); ++i) {
        q[i] = std::min(0.95f, beta);
        beta = beta * 0.2f / q[i];
    }
    s.ForEach(1000, 6, [&](const Path& cam) {
        for (int64_t i = 2; i < cam.Size(); ++i) {
            const float expected =
                q[static_cast<size_t>(i)] * CosineAreaDensity(cam[i - 1], cam[i]);
            CHECK(cam.SlotPdf(i) == Approx(expected).epsilon(BounceTolerance(cam, i)));
            CHECK(cam.StrategyPdf(StrategyId::BsdfBounce, i) == Approx(expected).epsilon(1e-4));
        }
    });
}

// Survival past the second bounce has probability q_3 = 0.2 / 0.95; over the paths that reach
// slot 2, the surviving fraction's standard error is sqrt(q (1 - q) / N) < 0.01 for N > 1800.
TEST_CASE("a rouletted bounce survives with its probability", "[integrator][path]") {
    Setup s(Box("0.2"), 0);
    int reached = 0, survived = 0;
    s.ForEach(2000, 6, [&](const Path& cam) {
        if (cam.Size() >= 3) {
            ++reached;
            survived += cam.Size() >= 4 ? 1 : 0;
        }
    });
    const double q = 0.2 / 0.95;
    const double frequency = static_cast<double>(survived) / reached;
    INFO(survived << " of " << reached);
    CHECK(std::abs(frequency - q) <= 5 * std::sqrt(q * (1 - q) / reached));
}

// Mitsuba's rr_depth: segment i is rouletted once i - 1 segments have been traced and
// i - 1 >= rr_depth. In a box of albedo 0.1 the throughput after 5 bounces is 1e-4, so the
// sixth segment survives roulette with probability 1e-4.
TEST_CASE("no segment up to the roulette depth is rouletted", "[integrator][path]") {
    Setup s(Box("0.1"), 5);
    s.ForEach(500, 4, [](const Path& cam) { CHECK(cam.Complete()); });
}

TEST_CASE("the segment after the roulette depth is rouletted", "[integrator][path]") {
    Setup s(Box("0.1"), 5);
    int ended = 0;
    s.ForEach(500, 5, [&](const Path& cam) {
        CHECK(cam.Size() >= 6);
        ended += cam.Complete() ? 0 : 1;
    });
    CHECK(ended >= 490);
}

// A sphere of rough glass in the box: bounces reflect off it and refract through it, in and
// out, and each slot's memoized density is still its strategy's density at the vertex (the
// refraction's Jacobian from normals to directions included).
TEST_CASE("paths through rough glass keep their strategies' densities", "[integrator][path]") {
    std::string xml = Box("0.7");
    xml.insert(xml.rfind("</scene>"), R"(
    <shape type="sphere">
        <point name="center" x="0" y="-0.5" z="-0.3"/><float name="radius" value="0.4"/>
        <bsdf type="roughdielectric"><string name="distribution" value="ggx"/>
            <float name="alpha" value="0.3"/></bsdf>
    </shape>)");
    Setup s(xml);
    int compared = 0, refracted = 0;
    s.ForEach(2000, 5, [&](const Path& cam) {
        compared += CheckMemoizedDensities(cam);
        for (int64_t k = 2; k < cam.Size(); ++k) {
            // Consecutive vertices on the sphere: a segment through the glass.
            refracted += cam[k - 1].shape == 2 && cam[k].shape == 2 ? 1 : 0;
        }
    });
    CHECK(compared > 2000 * 4);
    CHECK(refracted > 100);
}

// Furnaces: inside a closed surface of diffuse albedo a that emits Le everywhere, every camera
// ray sees L = Le + a L, so the path tracer of the language reference
// (examples/integrators/path.aeth, written here with Path and Combinations) has expectation
// Le (1 + a + ... + a^(m-1)) with m segments, Le / (1 - a) without a bound.
namespace {

const char* const kFurnaceSurface = R"(
        <boolean name="flip_normals" value="true"/>
        <bsdf type="diffuse"><rgb name="reflectance" value="0.5"/></bsdf>
        <emitter type="area"><rgb name="radiance" value="0.5"/></emitter>)";

// A sphere furnace centred at x = `x` (radius `radius`), the camera inside.
std::string SphereFurnace(float x, float radius) {
    const std::string cx = std::to_string(x);
    return "<scene version=\"3.0.0\">"
           + Sensor("70", "origin=\"" + cx + ", 0, " + std::to_string(0.5f * radius)
                              + "\" target=\"" + cx + ", 0, -1000\" up=\"0, 1, 0\"")
           + "<shape type=\"sphere\"><point name=\"center\" x=\"" + cx
           + "\" y=\"0\" z=\"0\"/><float name=\"radius\" value=\"" + std::to_string(radius) + "\"/>"
           + kFurnaceSurface + "</shape></scene>";
}

std::string SphereFurnace() {
    return SphereFurnace(0, 10);
}

std::string BoxFurnace() {
    return "<scene version=\"3.0.0\">" + BoxSensor()
           + R"(<shape type="cube"><transform name="to_world"><scale value="3"/></transform>)"
           + kFurnaceSurface + "</shape></scene>";
}

// path.aeth's pixel(): the camera path with `segments` segments, the emitters it sees
// directly, and every vertex completed both by its bounce and by direct emitter sampling,
// weighted by the power heuristic.
Rgb PathTrace(const PathContext& context, int x, int y, int segments) {
    Path cam(context);
    cam.Append(StrategyId::SensorPosition);
    cam.Append(StrategyId::SensorDirection, x, y);
    while (cam.Size() <= segments) {
        cam.Append(StrategyId::BsdfBounce);
    }
    cam.Sample();
    Rgb L = cam.Slice(0, 2).Contribution();
    for (int64_t n = 2; n < std::min<int64_t>(cam.Size() + 1, segments + 1); ++n) {
        const Path direct = Direct(cam, n);
        const Path bsdf = cam.Slice(0, n + 1);
        for (const Combination& c : Combinations(MisHeuristic::Power, {&bsdf, &direct})) {
            L += c.Weight() * c.path->Contribution();
        }
    }
    return L;
}

// 50000 pixel samples of the green channel. The estimates' standard deviation is below 0.3 in
// these furnaces (1e-3 for the sphere at finite depth, where direct sampling and MIS leave
// almost no variance), so the standard error is below 1.5e-3; the check also requires it
// below 5e-3, so that the tolerance still tells a bias of a few percent. The tolerance is five
// standard errors (a chance failure below 6e-7) plus 1e-4 of the value for what float
// geometry may leave: positions rounded to 2^-24 of their magnitude, ray origins moved off
// surfaces by 2^-17 of it.
void CheckFurnace(const std::string& xml, int segments, int rouletteDepth) {
    constexpr int kSamples = 50000;
    Setup s(xml, rouletteDepth);
    double sum = 0, sum2 = 0;
    for (int k = 0; k < kSamples; ++k) {
        s.Start(k);
        const double L = PathTrace(s.context, s.x, s.y, segments).g;
        sum += L;
        sum2 += L * L;
    }
    const double mean = sum / kSamples;
    const double se = std::sqrt(std::max(0.0, sum2 / kSamples - mean * mean) / (kSamples - 1));
    const double expected = 1 - std::pow(0.5, segments); // Le = a = 1/2
    INFO("segments " << segments << ", roulette depth " << rouletteDepth << ": mean " << mean
                     << " +- " << se << ", expected " << expected);
    CHECK(se < 5e-3);
    CHECK(std::abs(mean - expected) <= 5 * se + 1e-4 * expected);
}

} // namespace

TEST_CASE("the sphere furnace gives the geometric sum at finite depth",
          "[integrator][path][furnace]") {
    CheckFurnace(SphereFurnace(), 4, 64);
}

TEST_CASE("the sphere furnace gives Le over one minus the albedo with roulette",
          "[integrator][path][furnace]") {
    CheckFurnace(SphereFurnace(), 63, 2);
}

// The same furnace, radius 1, centred 1000 units from the origin: ray origins move off the
// surface by up to 2^-15 × 1000 (3 % of the radius), which float geometry alone does not make
// a bias of.
TEST_CASE("a sphere furnace far from the origin gives the geometric sum",
          "[integrator][path][furnace]") {
    CheckFurnace(SphereFurnace(1000, 1), 4, 64);
}

TEST_CASE("the box furnace gives the geometric sum at finite depth",
          "[integrator][path][furnace]") {
    CheckFurnace(BoxFurnace(), 4, 64);
}

TEST_CASE("the box furnace gives Le over one minus the albedo with roulette",
          "[integrator][path][furnace]") {
    CheckFurnace(BoxFurnace(), 63, 2);
}
