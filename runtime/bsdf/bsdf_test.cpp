#include "bsdf/bsdf.h"
#include "bsdf/fresnel.h"
#include "bsdf/microfacet.h"
#include "bsdf/special_functions.h"
#include "sampler/pcg32.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"
#include "support/allocation_count.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

using namespace aether::rt;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Vec3f FromAngles(float cosTheta, float phi) {
    const float sinTheta = std::sqrt(Max(1 - cosTheta * cosTheta, 0.0f));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

Vec3f UniformSphere(Pcg32& rng) {
    return FromAngles(1 - 2 * rng.NextFloat(), 2 * kPi * rng.NextFloat());
}

MicrofacetDistribution Beckmann(float au, float av) {
    return {MicrofacetType::Beckmann, au, av};
}
MicrofacetDistribution Ggx(float au, float av) {
    return {MicrofacetType::Ggx, au, av};
}

// ∫ f(wo, wi) |cos θi| dωi over the whole sphere by a product Gauss-Legendre rule in (θ, φ)
// with 512 × 512 nodes: node spacing ≤ 0.007 rad, a twentieth of the narrowest lobe tested
// here (alpha = 0.1 puts the half-vector's width near 0.1 rad and the lobe's near 0.2), so the
// rule's error is far below the 1e-2 tolerances; it is deterministic.
double Albedo(const Bsdf& bsdf, Vec3f wo, TransportMode mode) {
    static const QuadratureRule rule = GaussLegendre(512);
    double sum = 0;
    for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
        const double theta = 0.5 * std::numbers::pi * (rule.nodes[a] + 1);
        const double wTheta = 0.5 * std::numbers::pi * rule.weights[a] * std::sin(theta);
        for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
            const double phi = std::numbers::pi * (rule.nodes[b] + 1);
            const double w = wTheta * std::numbers::pi * rule.weights[b];
            const Vec3f wi =
                FromAngles(static_cast<float>(std::cos(theta)), static_cast<float>(phi));
            sum += w * bsdf.Eval(wo, wi, mode).MaxComponent() * std::abs(wi.z);
        }
    }
    return sum;
}

struct Case {
    std::string name;
    Bsdf bsdf;
    // Radiance through a refraction is concentrated by eta^2 (f(wo, wi) integrated over wi
    // exceeds 1 from inside); energy is bounded in importance transport.
    TransportMode mode = TransportMode::Radiance;
};

// Reflective materials with a white base; Dirac lobes are excluded from Eval, so smooth
// conductors and dielectrics are covered by their lobe weights instead.
std::vector<Case> ReflectionCases() {
    const Rgb white(1.0f), none(0.0f);
    std::vector<Case> cases;
    cases.push_back({"diffuse", Bsdf(DiffuseBsdf(white))});
    for (const auto& [name, d] : {std::pair{"beckmann 0.1", Beckmann(0.1f, 0.1f)},
                                  {"ggx 0.3", Ggx(0.3f, 0.3f)},
                                  {"beckmann 0.1/0.5", Beckmann(0.1f, 0.5f)},
                                  {"ggx 0.6/0.15", Ggx(0.6f, 0.15f)}}) {
        cases.push_back({std::string("roughconductor ") + name,
                         Bsdf(RoughConductorBsdf(d, none, white, white))});
        cases.push_back({std::string("roughdielectric ") + name,
                         Bsdf(RoughDielectricBsdf(d, 1.5f, white, white)),
                         TransportMode::Importance});
    }
    cases.push_back({"roughplastic beckmann 0.1",
                     Bsdf(RoughPlasticBsdf(Beckmann(0.1f, 0.1f), 1.49f, white, white, false))});
    cases.push_back({"roughplastic ggx 0.4 nonlinear",
                     Bsdf(RoughPlasticBsdf(Ggx(0.4f, 0.4f), 1.7f, Rgb(0.9f), white, true))});
    cases.push_back({"plastic", Bsdf(PlasticBsdf(1.49f, white, white, false))});
    cases.push_back(
        {"twosided", Bsdf(TwoSidedBsdf(DiffuseBsdf(white),
                                       RoughConductorBsdf(Ggx(0.2f, 0.2f), none, white, white)))});
    return cases;
}

} // namespace

TEST_CASE("dielectric Fresnel matches its limits and is symmetric across the interface", "[bsdf]") {
    // Normal incidence: ((eta - 1) / (eta + 1))^2.
    CHECK(FresnelDielectric(1, 1.5f).reflectance == Approx(0.04f).epsilon(1e-5));
    CHECK(FresnelDielectric(0, 1.5f).reflectance == 1.0f);
    CHECK(FresnelDielectric(0.7f, 1.0f).reflectance == 0.0f);
    // Beyond the critical angle (sin θ > 1/1.5) light from inside is reflected totally.
    const FresnelDielectricResult tir = FresnelDielectric(-0.5f, 1.5f);
    CHECK(tir.reflectance == 1.0f);
    CHECK(tir.cosThetaT == 0.0f);
    // Reflectance is the same from both sides of a refraction pair.
    const FresnelDielectricResult in = FresnelDielectric(0.8f, 1.5f);
    CHECK(in.cosThetaT < 0);
    const FresnelDielectricResult out = FresnelDielectric(in.cosThetaT, 1.5f);
    CHECK(out.reflectance == Approx(in.reflectance).epsilon(1e-5));
    CHECK(out.cosThetaT == Approx(0.8f).epsilon(1e-5));
}

TEST_CASE("conductor Fresnel reduces to the dielectric one for k = 0 and to 1 for eta = 0",
          "[bsdf]") {
    for (float c : {0.05f, 0.3f, 0.7f, 1.0f}) {
        CHECK(FresnelConductor(c, 1.5f, 0.0f)
              == Approx(FresnelDielectric(c, 1.5f).reflectance).epsilon(1e-4));
        CHECK(FresnelConductor(c, 0.0f, 1.0f) == Approx(1.0f).epsilon(1e-6));
    }
}

TEST_CASE("microfacet distributions are normalized: projected area integrates to 1", "[bsdf]") {
    // ∫ D(m) cos θm dωm = 1; the same 512² rule as the furnace tests (see Albedo).
    const QuadratureRule rule = GaussLegendre(512);
    for (const MicrofacetDistribution& d :
         {Beckmann(0.1f, 0.1f), Beckmann(0.2f, 0.6f), Ggx(0.3f, 0.3f), Ggx(0.15f, 0.5f)}) {
        double sum = 0;
        for (std::size_t a = 0; a < rule.nodes.size(); ++a) {
            const double theta = 0.25 * std::numbers::pi * (rule.nodes[a] + 1);
            for (std::size_t b = 0; b < rule.nodes.size(); ++b) {
                const double phi = std::numbers::pi * (rule.nodes[b] + 1);
                const Vec3f m =
                    FromAngles(static_cast<float>(std::cos(theta)), static_cast<float>(phi));
                sum += 0.25 * std::numbers::pi * rule.weights[a] * std::numbers::pi
                       * rule.weights[b] * std::sin(theta) * d.D(m) * m.z;
            }
        }
        // GGX's tail beyond the quadrature's resolution is what limits the bound.
        CHECK(sum == Approx(1.0).epsilon(2e-3));
    }
}

TEST_CASE("visible normals are sampled with the density VisibleNormalPDF reports", "[bsdf]") {
    // The expectation of g(m) = m.x + m.z over the sampler's image of a 64² Gauss-Legendre
    // grid in u must equal ∫ g(m) VisibleNormalPDF(wo, m) dωm by the 512² sphere rule: a wrong
    // mapping or a wrong density breaks the equality. Both are quadratures of smooth
    // integrands; 1e-2 leaves room for Mitsuba's Beckmann G1 approximation (< 0.35 %) in the
    // density, which the sampler does not share.
    const QuadratureRule grid = GaussLegendre(64), sphere = GaussLegendre(512);
    for (const MicrofacetDistribution& d : {Beckmann(0.3f, 0.3f), Ggx(0.2f, 0.5f)}) {
        for (float cosO : {0.2f, 0.6f, 0.95f}) {
            const Vec3f wo = FromAngles(cosO, 0.7f);
            double sampled = 0;
            for (std::size_t i = 0; i < grid.nodes.size(); ++i) {
                for (std::size_t j = 0; j < grid.nodes.size(); ++j) {
                    const Vec3f m = d.SampleVisibleNormal(
                        wo, {grid.nodes[i] * 0.5f + 0.5f, grid.nodes[j] * 0.5f + 0.5f});
                    REQUIRE(m.z > 0);
                    sampled += 0.25 * grid.weights[i] * grid.weights[j] * (m.x + m.z);
                }
            }
            double reference = 0;
            for (std::size_t a = 0; a < sphere.nodes.size(); ++a) {
                const double theta = 0.25 * std::numbers::pi * (sphere.nodes[a] + 1);
                for (std::size_t b = 0; b < sphere.nodes.size(); ++b) {
                    const double phi = std::numbers::pi * (sphere.nodes[b] + 1);
                    const Vec3f m =
                        FromAngles(static_cast<float>(std::cos(theta)), static_cast<float>(phi));
                    const double w = 0.25 * std::numbers::pi * sphere.weights[a] * std::numbers::pi
                                     * sphere.weights[b] * std::sin(theta);
                    reference += w * d.VisibleNormalPDF(wo, m) * (m.x + m.z);
                }
            }
            INFO("cos θo = " << cosO);
            CHECK(sampled == Approx(reference).epsilon(1e-2));
        }
    }
}

TEST_CASE("reflection is reciprocal: f(wo, wi) = f(wi, wo)", "[bsdf]") {
    Pcg32 rng(7, 1);
    for (const Case& c : ReflectionCases()) {
        INFO(c.name);
        for (int n = 0; n < 200; ++n) {
            Vec3f wo = UniformSphere(rng), wi = UniformSphere(rng);
            wi.z = std::copysign(wi.z, wo.z); // the same side: reflection
            const Rgb a = c.bsdf.Eval(wo, wi), b = c.bsdf.Eval(wi, wo);
            for (int k = 0; k < 3; ++k) {
                // Only rounding differs: half-vectors and Fresnel cosines are computed from
                // the swapped operands.
                CHECK(a[k] == Approx(b[k]).epsilon(1e-4).margin(1e-6));
            }
        }
    }
}

TEST_CASE("rough refraction obeys the generalized reciprocity f(wi, wo) = eta^2 f(wo, wi)",
          "[bsdf]") {
    const float eta = 1.5f;
    const RoughDielectricBsdf bsdf(Ggx(0.3f, 0.2f), eta, Rgb(1), Rgb(1));
    Pcg32 rng(11, 3);
    int nonzero = 0;
    for (int n = 0; n < 200; ++n) {
        Vec3f wo = UniformSphere(rng), wi = UniformSphere(rng);
        wo.z = std::abs(wo.z);
        wi.z = -std::abs(wi.z);
        const float forward = bsdf.Eval(wo, wi, TransportMode::Radiance).r;
        const float backward = bsdf.Eval(wi, wo, TransportMode::Radiance).r;
        nonzero += forward > 0;
        CHECK(backward == Approx(eta * eta * forward).epsilon(1e-4).margin(1e-6));
    }
    // Uniform pairs often violate refraction's orientation constraints (f = 0 there); enough
    // remain for the check to mean something.
    CHECK(nonzero > 20);
}

TEST_CASE("no material reflects more than it receives", "[bsdf]") {
    // Hemispherical-directional reflectance ≤ 1 + 1e-2 (T6), at several viewing angles.
    for (const Case& c : ReflectionCases()) {
        for (float cosO : {0.1f, 0.5f, 0.9f, 1.0f}) {
            INFO(c.name << ", cos θo = " << cosO);
            const Vec3f wo = FromAngles(cosO, 0.3f);
            CHECK(Albedo(c.bsdf, wo, c.mode) <= 1.01);
            CHECK(Albedo(c.bsdf, -wo, c.mode) <= 1.01);
        }
    }
}

TEST_CASE("lossless configurations pass the white furnace test", "[bsdf]") {
    const Rgb white(1.0f);
    SECTION("white diffuse reflects everything") {
        const Bsdf bsdf{DiffuseBsdf(white)};
        for (float cosO : {0.1f, 0.6f, 1.0f}) {
            CHECK(Albedo(bsdf, FromAngles(cosO, 1.0f), TransportMode::Radiance)
                  == Approx(1.0).epsilon(1e-2));
        }
    }
    SECTION("a perfect rough mirror loses only what single-scattering microfacets lose") {
        // Smith masking drops multiply scattered light, and microfacets tilted by more than
        // (90° - θo) / 2 reflect below the horizon. Beckmann's tail is Gaussian: at alpha 0.1
        // and θo ≤ 60° that mass is exp(-tan²15° / 0.01) < 0.1 %. GGX's tail is heavy (mass
        // alpha² / (alpha² + tan²θ) beyond θ): at alpha 0.05 and θo ≤ 26° it is < 0.7 %.
        // Rougher surfaces or steeper angles lose more and are only bounded by the test above.
        const Bsdf beckmann{RoughConductorBsdf(Beckmann(0.1f, 0.1f), Rgb(0), Rgb(1), white)};
        for (float cosO : {0.5f, 0.8f, 1.0f}) {
            CHECK(Albedo(beckmann, FromAngles(cosO, 2.0f), TransportMode::Radiance)
                  == Approx(1.0).epsilon(1e-2));
        }
        const Bsdf ggx{RoughConductorBsdf(Ggx(0.05f, 0.05f), Rgb(0), Rgb(1), white)};
        for (float cosO : {0.9f, 1.0f}) {
            CHECK(Albedo(ggx, FromAngles(cosO, 2.0f), TransportMode::Radiance)
                  == Approx(1.0).epsilon(1e-2));
        }
    }
    SECTION("a rough dielectric reflects and transmits all importance") {
        // Importance is not scaled by eta^2 on refraction, so R + T = 1 up to the microfacet
        // loss of the Beckmann case above, from outside and from inside (where total internal
        // reflection sends the rest back).
        const Bsdf bsdf{RoughDielectricBsdf(Beckmann(0.1f, 0.1f), 1.5f, white, white)};
        for (float cosO : {0.6f, 1.0f, -0.6f, -1.0f}) {
            CHECK(Albedo(bsdf, FromAngles(cosO, 0.5f), TransportMode::Importance)
                  == Approx(1.0).epsilon(1e-2));
        }
    }
    SECTION("smooth plastic: diffuse part plus its Dirac coating lobe") {
        // Mitsuba's fits for the diffuse Fresnel reflectance make this exact only to ~1e-3.
        const PlasticBsdf plastic(1.49f, white, white, false);
        for (float cosO : {0.3f, 0.7f, 1.0f}) {
            const Vec3f wo = FromAngles(cosO, 0.0f);
            CHECK(Albedo(Bsdf(plastic), wo, TransportMode::Radiance) + plastic.SpecularWeight(wo).r
                  == Approx(1.0).epsilon(1e-2));
        }
    }
    SECTION("smooth dielectric and perfect conductor lobes") {
        const DielectricBsdf glass(1.5f, white, white);
        const ConductorBsdf mirror(Rgb(0), Rgb(1), white);
        for (float cosO : {0.05f, 0.5f, 1.0f, -0.5f, -0.9f}) {
            const DielectricLobes lobes =
                glass.SpecularWeights(FromAngles(cosO, 0), TransportMode::Importance);
            CHECK(lobes.reflection.r + lobes.transmission.r == Approx(1.0f).epsilon(1e-5));
        }
        CHECK(mirror.SpecularWeight(FromAngles(0.3f, 0)).r == Approx(1.0f).epsilon(1e-6));
    }
}

TEST_CASE("one-sided materials are black from behind, twosided ones are not", "[bsdf]") {
    const Vec3f wo{0, 0.6f, 0.8f}, wi{0.48f, 0, 0.877496f};
    const Bsdf diffuse(DiffuseBsdf(Rgb(0.5f)));
    CHECK(diffuse.Eval(wo, wi).r == Approx(0.5f / kPi));
    CHECK(diffuse.Eval(-wo, -wi).IsBlack());
    CHECK(diffuse.Eval(wo, -wi).IsBlack());
    const Bsdf twoSided(TwoSidedBsdf(DiffuseBsdf(Rgb(0.5f)), DiffuseBsdf(Rgb(0.25f))));
    CHECK(twoSided.Eval(-wo, -wi).r == Approx(0.25f / kPi));
    CHECK(twoSided.Eval(wo, -wi).IsBlack());
}

TEST_CASE("evaluation stays finite at the extremes", "[bsdf]") {
    // T10: grazing cosines, the alpha floor, one alpha at 0, an index-matched interface, and
    // wi = wo (including normal incidence, where the half-vector is the normal).
    std::vector<Bsdf> bsdfs;
    for (MicrofacetType t : {MicrofacetType::Beckmann, MicrofacetType::Ggx}) {
        for (auto [au, av] : {std::pair{1e-6f, 1e-6f}, {0.0f, 0.3f}, {1.0f, 1.0f}}) {
            const MicrofacetDistribution d(t, au, av);
            bsdfs.emplace_back(RoughConductorBsdf(d, Rgb(0.2f), Rgb(3), Rgb(1)));
            bsdfs.emplace_back(RoughDielectricBsdf(d, 1.5f, Rgb(1), Rgb(1)));
            bsdfs.emplace_back(RoughDielectricBsdf(d, 1.0001f, Rgb(1), Rgb(1)));
            bsdfs.emplace_back(RoughDielectricBsdf(d, 1.0f, Rgb(1), Rgb(1)));
        }
        bsdfs.emplace_back(RoughPlasticBsdf({t, 1e-4f, 1e-4f}, 1.0001f, Rgb(1), Rgb(1), true));
    }
    bsdfs.emplace_back(PlasticBsdf(1.0001f, Rgb(1), Rgb(1), false));
    const std::vector<Vec3f> dirs = {{0, 0, 1},
                                     {0, 0, -1},
                                     FromAngles(1e-6f, 0.4f),
                                     FromAngles(-1e-6f, 2.0f),
                                     FromAngles(0.5f, 1.0f),
                                     FromAngles(-0.5f, 4.0f),
                                     {1, 0, 0}};
    for (const Bsdf& bsdf : bsdfs) {
        for (Vec3f wo : dirs) {
            for (Vec3f wi : dirs) {
                for (TransportMode mode : {TransportMode::Radiance, TransportMode::Importance}) {
                    const Rgb f = bsdf.Eval(wo, wi, mode);
                    CHECK((std::isfinite(f.r) && std::isfinite(f.g) && std::isfinite(f.b)));
                    CHECK(f.r >= 0);
                }
            }
        }
    }
}

TEST_CASE("materials are built from the scene's BSDF descriptions", "[bsdf]") {
    const SceneDescription scene = LoadSceneDescriptionFromString(R"(<scene version="3.0.0">
    <bsdf type="twosided" id="paint"><bsdf type="diffuse"/></bsdf>
    <bsdf type="roughconductor" id="gold"><string name="material" value="Au"/></bsdf>
    <bsdf type="dielectric" id="glass"/>
</scene>)",
                                                                  "inline.xml");
    const std::vector<Bsdf> bsdfs = BuildBsdfs(scene);
    REQUIRE(bsdfs.size() == scene.bsdfs.size());
    int twoSided = 0, smooth = 0;
    for (const Bsdf& b : bsdfs) {
        twoSided += std::holds_alternative<TwoSidedBsdf>(b.Material());
        smooth += HasFlag(b.Flags(), BsdfFlags::Specular);
    }
    CHECK(twoSided == 1);
    CHECK(smooth == 1);

    const SceneDescription textured = LoadSceneDescriptionFromString(R"(<scene version="3.0.0">
    <bsdf type="diffuse" id="checks">
        <texture type="checkerboard" name="reflectance"/>
    </bsdf>
</scene>)",
                                                                     "inline.xml");
    CHECK_THROWS_AS(BuildBsdfs(textured), SceneError);
}

TEST_CASE("evaluating a material allocates nothing", "[bsdf]") {
    std::vector<Bsdf> bsdfs;
    for (const Case& c : ReflectionCases()) {
        bsdfs.push_back(c.bsdf);
    }
    const long long before = AllocationCount();
    float sum = 0;
    for (const Bsdf& b : bsdfs) {
        sum += b.Eval(FromAngles(0.6f, 0.1f), FromAngles(0.7f, 3.0f)).r;
        sum += b.Eval(FromAngles(-0.6f, 0.1f), FromAngles(-0.2f, 2.0f)).g;
    }
    CHECK(AllocationCount() == before);
    CHECK(sum > 0);
}
