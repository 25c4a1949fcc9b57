// The BSDF-bounce strategy's sampling against its own density and the materials' values: the
// memoized pdf is the density at the sample, the weight is f |cos| / pdf, the density
// integrates to the probability of a non-Dirac sample, and the mean weight is the albedo.
#include "bsdf/bsdf.h"
#include "integrator/bsdf_sampling.h"
#include "sampler/pcg32.h"
#include "scene/scene_loader.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <numbers>
#include <string>
#include <vector>

using namespace aether::rt;

namespace {

// Five standard errors: a correct implementation fails such a check with probability below
// 6e-7 (normal tail), and every estimate here is seeded, so a run is deterministic.
constexpr double kSigmas = 5;

// Strata for integrals over the sphere and over the sampler's square (two points each).
constexpr int kSphereStrata = 256, kSampleStrata = 128;

// The material with id "m" in a scene made of `xml`.
Bsdf MaterialFromXml(const std::string& xml) {
    const SceneDescription scene = LoadSceneDescriptionFromString(
        "<scene version=\"3.0.0\">\n" + xml + "</scene>\n", "materials.xml");
    for (size_t i = 0; i < scene.bsdfs.size(); ++i) {
        if (scene.bsdfs[i].id == "m") {
            return BuildBsdf(scene, static_cast<int>(i));
        }
    }
    FAIL("no material with id m");
    return Bsdf(DiffuseBsdf(Rgb(0)));
}

Vec3f Direction(float cosTheta, float phi) {
    const float sinTheta = std::sqrt(std::max(0.0f, 1 - cosTheta * cosTheta));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

Vec2f Uniform2D(Pcg32& rng) {
    const float u = rng.NextFloat();
    return {u, rng.NextFloat()};
}

struct Case {
    std::string name;
    std::string xml;
    std::vector<float> cosines; // of wo; negative: seen from the back
    // The relative disagreement between the sampled directions and the density that the
    // material's documented approximations allow: Beckmann's G1 is Mitsuba's rational fit,
    // < 0.35 % from the exact one (bsdf/microfacet.h), and enters the density, while visible
    // normals are sampled from the exact distribution.
    double approximation = 0;
};

std::string Rough(const std::string& type, const std::string& distribution,
                  const std::string& alpha) {
    return "<bsdf type=\"" + type + "\" id=\"m\"><string name=\"distribution\" value=\""
           + distribution + "\"/><float name=\"alpha\" value=\"" + alpha
           + "\"/><string name=\"material\" value=\"Au\"/></bsdf>";
}

constexpr double kBeckmannG1 = 0.0035;

const std::vector<float> kFront = {0.95f, 0.6f, 0.25f};
const std::vector<float> kBoth = {0.95f, 0.4f, -0.9f, -0.3f};

std::vector<Case> Cases() {
    return {
        {"diffuse",
         R"(<bsdf type="diffuse" id="m"><rgb name="reflectance" value="0.2, 0.5, 0.8"/></bsdf>)",
         kFront},
        {"roughconductor ggx 0.05", Rough("roughconductor", "ggx", "0.05"), kFront},
        {"roughconductor ggx 0.5", Rough("roughconductor", "ggx", "0.5"), kFront},
        {"roughconductor beckmann 0.05", Rough("roughconductor", "beckmann", "0.05"), kFront,
         kBeckmannG1},
        {"roughconductor beckmann 0.5", Rough("roughconductor", "beckmann", "0.5"), kFront,
         kBeckmannG1},
        {"conductor",
         R"(<bsdf type="conductor" id="m"><string name="material" value="Au"/></bsdf>)", kFront},
        // Seen from inside, cos 0.3 is beyond the critical angle (cos 0.75): total reflection.
        {"dielectric", R"(<bsdf type="dielectric" id="m"/>)", kBoth},
        {"plastic",
         R"(<bsdf type="plastic" id="m"><rgb name="diffuse_reflectance" value="0.1, 0.4, 0.7"/></bsdf>)",
         kFront},
        {"roughplastic",
         R"(<bsdf type="roughplastic" id="m"><string name="distribution" value="ggx"/>
            <float name="alpha" value="0.3"/>
            <rgb name="diffuse_reflectance" value="0.1, 0.4, 0.7"/></bsdf>)",
         kFront},
        // Both sides: seen from inside at cos 0.3, beyond the mean normal's critical angle,
        // tilted facets still refract.
        {"roughdielectric ggx 0.3",
         R"(<bsdf type="roughdielectric" id="m"><string name="distribution" value="ggx"/>
            <float name="alpha" value="0.3"/></bsdf>)",
         kBoth},
        {"roughdielectric ggx 0.05",
         R"(<bsdf type="roughdielectric" id="m"><string name="distribution" value="ggx"/>
            <float name="alpha" value="0.05"/><float name="int_ior" value="1.33"/></bsdf>)",
         kBoth},
        {"roughdielectric beckmann anisotropic",
         R"(<bsdf type="roughdielectric" id="m"><float name="alpha_u" value="0.1"/>
            <float name="alpha_v" value="0.4"/><float name="int_ior" value="1.7"/></bsdf>)",
         kBoth, kBeckmannG1},
        {"twosided diffuse",
         R"(<bsdf type="twosided" id="m"><bsdf type="diffuse"><rgb name="reflectance" value="0.3"/></bsdf>
            <bsdf type="diffuse"><rgb name="reflectance" value="0.9, 0.6, 0.1"/></bsdf></bsdf>)",
         kBoth},
        {"twosided roughconductor",
         R"(<bsdf type="twosided" id="m"><bsdf type="roughconductor"><float name="alpha" value="0.2"/>
            <string name="material" value="Au"/></bsdf>
            <bsdf type="roughconductor"><string name="distribution" value="ggx"/>
            <float name="alpha" value="0.5"/><string name="material" value="Cu"/></bsdf></bsdf>)",
         kBoth, kBeckmannG1},
    };
}

// Each case's material, built once (a rough plastic precomputes tables).
const Bsdf& Cached(const Case& c) {
    static std::map<std::string, Bsdf> built;
    auto it = built.find(c.name);
    if (it == built.end()) {
        it = built.emplace(c.name, MaterialFromXml(c.xml)).first;
    }
    return it->second;
}

Vec3f Wo(float cosTheta) {
    return Direction(cosTheta, 0.7f);
}

// The directions towards the viewer a case is tested from.
std::vector<Vec3f> Directions(const Case& c) {
    std::vector<Vec3f> wos;
    for (float cosTheta : c.cosines) {
        wos.push_back(Wo(cosTheta));
    }
    return wos;
}

// The non-Dirac samples among `count` independent ones.
std::vector<BsdfSample> NonDiracSamples(const Bsdf& bsdf, Vec3f wo, Pcg32& rng, int count) {
    std::vector<BsdfSample> samples;
    for (int k = 0; k < count; ++k) {
        const float uc = rng.NextFloat();
        const std::optional<BsdfSample> s = SampleBsdfDirection(bsdf, wo, uc, Uniform2D(rng));
        if (s && !s->delta) {
            samples.push_back(*s);
        }
    }
    return samples;
}

// The weight of the Dirac lobes at wo, taken from the materials themselves (not from sampling).
struct DiracAlbedo {
    Vec3f wo;
    Rgb operator()(const ConductorBsdf& b) const { return b.SpecularWeight(wo); }
    Rgb operator()(const PlasticBsdf& b) const { return b.SpecularWeight(wo); }
    Rgb operator()(const DielectricBsdf& b) const {
        const DielectricLobes lobes = b.SpecularWeights(wo, TransportMode::Radiance);
        return lobes.reflection + lobes.transmission;
    }
    Rgb operator()(const TwoSidedBsdf& b) const {
        const bool back = wo.z < 0;
        return std::visit(DiracAlbedo{back ? Vec3f{wo.x, wo.y, -wo.z} : wo}, b.Side(back));
    }
    template <class B>
    Rgb operator()(const B&) const {
        return Rgb(0);
    }
};

// The mean of g(u) over the unit square, per colour channel, with its standard error: the
// square cut into n × n strata, two independent uniform points in each. The strata follow
// smooth integrands closely (a lobe of alpha 0.05 spans tens of them), so the error is far
// below that of as many independent points, and the squared difference of the two points in
// a stratum is an unbiased estimate of twice its variance, so the standard error needs no
// assumption about g: Var = Σ_k (g_k1 - g_k2)² / (4 n⁴).
struct Estimate {
    std::array<double, 3> mean{}, stdError{};
};

template <class G>
Estimate StratifiedMean(Pcg32& rng, int n, G&& g) {
    std::array<double, 3> sum{}, var{};
    for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
            Rgb values[2];
            for (Rgb& v : values) {
                const float a = rng.NextFloat(), b = rng.NextFloat();
                v = g(Vec2f{(static_cast<float>(i) + a) / static_cast<float>(n),
                            (static_cast<float>(j) + b) / static_cast<float>(n)});
            }
            for (int ch = 0; ch < 3; ++ch) {
                sum[static_cast<size_t>(ch)] += values[0][ch] + values[1][ch];
                const double d = values[0][ch] - values[1][ch];
                var[static_cast<size_t>(ch)] += d * d;
            }
        }
    }
    const double strata = static_cast<double>(n) * n;
    Estimate e;
    for (size_t ch = 0; ch < 3; ++ch) {
        e.mean[ch] = sum[ch] / (2 * strata);
        e.stdError[ch] = std::sqrt(var[ch] / 4) / strata;
    }
    return e;
}

// The uniform direction on the sphere for a point of the unit square (equal areas map to
// equal solid angles, so the strata above are strata of the sphere).
Vec3f SphereDirection(Vec2f u) {
    return Direction(1 - 2 * u.x, 2 * std::numbers::pi_v<float> * u.y);
}

// ∫ pdf dω over the sphere, by uniform directions (terms 4π pdf).
Estimate DensityIntegral(const Bsdf& bsdf, Vec3f wo, Pcg32& rng) {
    return StratifiedMean(rng, kSphereStrata, [&](Vec2f u) {
        return Rgb(4 * std::numbers::pi_v<float> * BsdfDirectionPdf(bsdf, wo, SphereDirection(u)));
    });
}

bool RelativelyClose(float a, float b, float tolerance) {
    return std::abs(a - b) <= tolerance * std::max(std::abs(a), std::abs(b));
}

} // namespace

TEST_CASE("a non-Dirac sample's pdf is the strategy's density at its direction",
          "[integrator][bsdf_sampling]") {
    const Case c = GENERATE(from_range(Cases()));
    const Bsdf& bsdf = Cached(c);
    Pcg32 rng(1, 2);
    for (const Vec3f wo : Directions(c)) {
        const std::vector<BsdfSample> samples = NonDiracSamples(bsdf, wo, rng, 4096);
        for (const BsdfSample& s : samples) {
            const float density = BsdfDirectionPdf(bsdf, wo, s.wi);
            if (!RelativelyClose(s.pdf, density, 1e-3f)) {
                INFO(c.name << " wo.z " << wo.z << " wi " << s.wi.x << ", " << s.wi.y << ", "
                            << s.wi.z);
                CHECK(s.pdf == Approx(density).epsilon(1e-3));
            }
        }
        INFO(c.name << " wo.z " << wo.z);
        const bool dirac = c.name == "conductor" || c.name == "dielectric";
        CHECK(samples.empty() == dirac);
    }
}

TEST_CASE("a non-Dirac sample's weight is f |cos| over its pdf", "[integrator][bsdf_sampling]") {
    const Case c = GENERATE(from_range(Cases()));
    const Bsdf& bsdf = Cached(c);
    Pcg32 rng(3, 4);
    for (const Vec3f wo : Directions(c)) {
        for (const BsdfSample& s : NonDiracSamples(bsdf, wo, rng, 4096)) {
            const Rgb expected = bsdf.Eval(wo, s.wi) * (std::abs(s.wi.z) / s.pdf);
            for (int ch = 0; ch < 3; ++ch) {
                if (!RelativelyClose(s.weight[ch], expected[ch], 1e-3f)) {
                    INFO(c.name << " wo.z " << wo.z << " channel " << ch);
                    CHECK(s.weight[ch] == Approx(expected[ch]).epsilon(1e-3));
                }
            }
        }
    }
}

TEST_CASE("a Dirac lobe is chosen as often as its stated probability",
          "[integrator][bsdf_sampling]") {
    const Case c = GENERATE(from_range(Cases()));
    const Bsdf& bsdf = Cached(c);
    Pcg32 rng(5, 6);
    constexpr int kN = 1 << 14;
    for (const Vec3f wo : Directions(c)) {
        // The probability each distinct Dirac direction states, and how often it came.
        std::vector<std::pair<BsdfSample, int>> lobes;
        for (int k = 0; k < kN; ++k) {
            const float uc = rng.NextFloat();
            const std::optional<BsdfSample> s = SampleBsdfDirection(bsdf, wo, uc, Uniform2D(rng));
            if (!s || !s->delta) {
                continue;
            }
            bool found = false;
            for (auto& [lobe, count] : lobes) {
                if (LengthSquared(lobe.wi - s->wi) < 1e-10f) {
                    CHECK(lobe.pdf == s->pdf);
                    ++count;
                    found = true;
                }
            }
            if (!found) {
                lobes.push_back({*s, 1});
            }
        }
        for (const auto& [lobe, count] : lobes) {
            // Binomial: the frequency's standard error is sqrt(p (1 - p) / N) <= 0.004.
            const double p = lobe.pdf;
            const double frequency = static_cast<double>(count) / kN;
            INFO(c.name << " wo.z " << wo.z << " lobe wi.z " << lobe.wi.z);
            CHECK(std::abs(frequency - p) <= kSigmas * std::sqrt(p * (1 - p) / kN) + 1e-9);
        }
    }
}

// ∫ pdf dω over the sphere, by uniform directions, must equal the
// probability that sampling returns a non-Dirac direction (visible-normal sampling also loses
// the directions that reflect below the horizon, so for rough reflection that is less than
// 1 − P(Dirac)), measured over the sampler's unit square. The tolerance is five standard
// errors of the difference of the two independent estimates.
TEST_CASE("the direction density integrates to the probability of a non-Dirac sample",
          "[integrator][bsdf_sampling]") {
    const Case c = GENERATE(from_range(Cases()));
    const Bsdf& bsdf = Cached(c);
    Pcg32 rng(7, 8);
    for (const Vec3f wo : Directions(c)) {
        const Estimate integral = DensityIntegral(bsdf, wo, rng);
        const Estimate nonDirac = StratifiedMean(rng, kSampleStrata, [&](Vec2f u) {
            const std::optional<BsdfSample> s = SampleBsdfDirection(bsdf, wo, rng.NextFloat(), u);
            return Rgb(s && !s->delta ? 1.0f : 0.0f);
        });
        const double se = std::hypot(integral.stdError[0], nonDirac.stdError[0]);
        INFO(c.name << " wo.z " << wo.z << ": integral " << integral.mean[0] << " +- "
                    << integral.stdError[0] << ", non-Dirac fraction " << nonDirac.mean[0] << " +- "
                    << nonDirac.stdError[0]);
        CHECK(std::abs(integral.mean[0] - nonDirac.mean[0])
              <= kSigmas * se + c.approximation * nonDirac.mean[0] + 1e-6);
    }
}

// Where no sample is lost (Lambertian bases, smooth coatings), the density integrates to
// 1 − P(Dirac) exactly, P(Dirac) the stated probability of the Dirac lobe.
TEST_CASE("a diffuse base's density integrates to one minus the coating's probability",
          "[integrator][bsdf_sampling]") {
    const Case c = GENERATE(from_range(Cases()));
    if (c.name != "diffuse" && c.name != "plastic" && c.name != "twosided diffuse") {
        return;
    }
    const Bsdf& bsdf = Cached(c);
    Pcg32 rng(9, 10);
    for (const Vec3f wo : Directions(c)) {
        // A small uc picks the coating whenever the material has one.
        const std::optional<BsdfSample> first = SampleBsdfDirection(bsdf, wo, 1e-3f, {0.5f, 0.5f});
        REQUIRE(first);
        const float dirac = first->delta ? first->pdf : 0.0f;
        const Estimate integral = DensityIntegral(bsdf, wo, rng);
        INFO(c.name << " wo.z " << wo.z << ": integral " << integral.mean[0] << " +- "
                    << integral.stdError[0] << ", Dirac probability " << dirac);
        CHECK((c.name == "plastic") == (dirac > 0));
        CHECK(std::abs(integral.mean[0] - (1 - dirac)) <= kSigmas * integral.stdError[0] + 1e-6);
    }
}

// The mean weight (lost samples count 0) is an unbiased estimate of the directional albedo:
// ∫ f |cos| dω, estimated independently by uniform directions (terms 4π f |cos θi|), plus the
// Dirac lobes' weights as the materials state them. The tolerance is five standard errors of
// the difference of the two independent estimates.
TEST_CASE("the mean sample weight is the directional albedo", "[integrator][bsdf_sampling]") {
    const Case c = GENERATE(from_range(Cases()));
    const Bsdf& bsdf = Cached(c);
    Pcg32 rng(11, 12);
    for (const Vec3f wo : Directions(c)) {
        const Estimate albedo = StratifiedMean(rng, kSphereStrata, [&](Vec2f u) {
            const Vec3f wi = SphereDirection(u);
            return bsdf.Eval(wo, wi) * (4 * std::numbers::pi_v<float> * std::abs(wi.z));
        });
        const Estimate weight = StratifiedMean(rng, kSampleStrata, [&](Vec2f u) {
            const std::optional<BsdfSample> s = SampleBsdfDirection(bsdf, wo, rng.NextFloat(), u);
            return s ? s->weight : Rgb(0);
        });
        const Rgb dirac = std::visit(DiracAlbedo{wo}, bsdf.Material());
        for (size_t ch = 0; ch < 3; ++ch) {
            const double expected = albedo.mean[ch] + dirac[static_cast<int>(ch)];
            const double se = std::hypot(albedo.stdError[ch], weight.stdError[ch]);
            INFO(c.name << " wo.z " << wo.z << " channel " << ch << ": mean weight "
                        << weight.mean[ch] << ", albedo " << expected << " +- " << se);
            CHECK(std::abs(weight.mean[ch] - expected)
                  <= kSigmas * se + c.approximation * expected + 1e-6);
        }
    }
}
