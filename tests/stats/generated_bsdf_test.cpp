// The bsdf/ modules of the standard library as aethc generates them, in the precision of the
// executable, through every check of the harness: the Phong lobe, Beckmann and GGX normals,
// the reflections about them (at the incidences and roughnesses of microfacet_test.cpp),
// Blinn-Phong and the refractions. The closed forms are reference_pdfs.h's; reference_pdfs.h
// has none for refraction, so the refractions go through every check but that one.
//
// The generated reflections (and Blinn-Phong) require their direction above the surface, as
// the hand-written MicrofacetReflection rejects the others: a sample of density 0 is no sample
// for the harness (Rejecting), and the density integrates to the share of samples above.
#include "blinn_phong.h"
#include "generated_common.h"
#include "microfacet.h"
#include "phong.h"
#include "reference_pdfs.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>

using namespace aether::stats;
using namespace aether::stats::generated;

namespace {

using F = g::Float;

Vec3d Incident(double cosTheta) {
    return {std::sqrt((1 - cosTheta) * (1 + cosTheta)), 0, cosTheta};
}

std::string Parameters(const char* name, double value) {
    return std::string(name) + "=" + std::to_string(value);
}

// The density of the reflection of o about a normal of density normalPdf in the upper
// hemisphere: reference::Reflection above the horizon; below it (where the generated
// strategies also land) the same expression, h = normalize(x + o) turned into the upper
// hemisphere (it points down when o . h < 0).
template <typename NormalPDF>
double ReflectionOnSphere(Vec3d o, Vec3d x, NormalPDF normalPdf) {
    if (x.z > 0)
        return reference::Reflection(o, x, normalPdf);
    Vec3d h = Normalize(x + o);
    if (h.z < 0)
        h = -h;
    return normalPdf(h) / (4 * std::abs(Dot(o, h)));
}

enum class Distribution { Beckmann, GGX };

DirectionStrategy Normals(Distribution d, double alpha) {
    const F a = F(alpha);
    DirectionStrategy s = d == Distribution::Beckmann ? AETHER_DIRECTION(g, BeckmannNormal, a)
                                                      : AETHER_DIRECTION(g, GgxNormal, a);
    return Named(s, Parameters("alpha", alpha));
}

double NormalPdf(Distribution d, Vec3d h, double alpha) {
    return d == Distribution::Beckmann ? reference::BeckmannNormal(h, alpha)
                                       : reference::GGXNormal(h, alpha);
}

// A strategy whose `require` fails returns density 0: for the harness, no sample.
DirectionStrategy Rejecting(DirectionStrategy s) {
    const auto sample = s.sample;
    s.sample = [sample](Vec2d u) -> std::optional<DirectionSample> {
        std::optional<DirectionSample> r = sample(u);
        if (r && r->pdf == 0)
            return std::nullopt;
        return r;
    };
    return s;
}

// Reflections stay above the surface (their require): the density integrates to the share
// of samples above it, and rejections are a cell of their own in the chi-square test.
DirectionCheckOptions ReflectionOptions(uint64_t seed) {
    DirectionCheckOptions o = Options(seed, Upper);
    o.mayReject = true;
    return o;
}

DirectionStrategy Reflection(Distribution d, double alpha, Vec3d wo) {
    const F a = F(alpha);
    const g::Vec3 o = ToGenerated(wo);
    DirectionStrategy s = d == Distribution::Beckmann
                              ? AETHER_DIRECTION(g, BeckmannReflection, o, a)
                              : AETHER_DIRECTION(g, GgxReflection, o, a);
    return Rejecting(Named(s, Parameters("alpha", alpha) + " " + Parameters("cos_o", wo.z)));
}

DirectionStrategy Refraction(Distribution d, double alpha, Vec3d wo, double eta) {
    const F a = F(alpha), e = F(eta);
    const g::Vec3 o = ToGenerated(wo);
    DirectionStrategy s = d == Distribution::Beckmann
                              ? AETHER_DIRECTION(g, BeckmannRefraction, o, a, e)
                              : AETHER_DIRECTION(g, GgxRefraction, o, a, e);
    return Named(s, Parameters("alpha", alpha) + " " + Parameters("cos_o", wo.z) + " "
                        + Parameters("eta", eta));
}

void RequireNormals(Distribution d, uint64_t seed) {
    for (const double alpha : {0.01, 0.1, 0.5, 1.0})
        RequireAll(Normals(d, alpha), Options(seed, Upper),
                   [=](Vec3d h) { return NormalPdf(d, h, alpha); });
    for (const double alpha : {1e-4, 1.0})
        AETHER_CHECK_PASSES(CheckFinite(Normals(d, alpha), Options(seed)));
}

void RequireReflection(Distribution d, double cosThetaO, uint64_t seed) {
    const Vec3d wo = Incident(cosThetaO);
    DirectionCheckOptions options = ReflectionOptions(seed);
    for (const double alpha : {0.01, 0.1, 0.5, 1.0})
        RequireAll(Reflection(d, alpha, wo), options, [=](Vec3d wi) {
            return wi.z > 0
                       ? ReflectionOnSphere(wo, wi, [=](Vec3d h) { return NormalPdf(d, h, alpha); })
                       : 0.0;
        });
}

void RequireFiniteAtExtremes(Distribution d) {
    for (const double cosThetaO : {1e-6, 1.0})
        for (const double alpha : {1e-4, 1.0})
            AETHER_CHECK_PASSES(CheckFinite(Reflection(d, alpha, Incident(cosThetaO)), {}));
}

void RequirePhong(double n, uint64_t seed) {
    RequireAll(Named(AETHER_DIRECTION(g, PhongLobe, F(n)), Parameters("n", n)),
               Options(seed, Upper), [n](Vec3d x) { return reference::Phong(x, n); });
}

} // namespace

TEST_CASE("generated Phong lobe") {
    for (const double n : {8.0, 100.0})
        RequirePhong(n, 121);
}
// n = 1: u.x = z^2 is also the image of -z, which a round-trip tolerance accepts near the
// horizon; the guard's sign condition z >= 0 (z = u0^(1/(n+1)) is non-negative) rejects it.
TEST_CASE("generated Phong lobe, n = 1") {
    RequirePhong(1, 122);
}

// The horizon (u.x = 1, which float rounding produces) has density 0, the limit of forms that
// are 0 * inf there, and tan^2 is (x^2 + y^2) / z^2 near the pole, where 1 - z^2 of a float z
// near 1 is off by ulp / (1 - z).
TEST_CASE("generated Beckmann normals") {
    RequireNormals(Distribution::Beckmann, 123);
}
TEST_CASE("generated GGX normals") {
    RequireNormals(Distribution::GGX, 125);
}

// Reflections, above the surface only (the strategies' require): below it, near x = -o, the
// density of a kept reflection would grow like 1 / |x + o|, beyond any cell quadrature. At
// grazing incidence (cos theta_o = 0.01) and alpha = 0.01 the half vector x + o cancels to
// 1/30 of its terms near the mirror direction, which magnifies the rounding of the two unit
// vectors' lengths (|x|^2 - 1 = -4e-8 for a float sample): summed plainly, the float pdf is
// 6e-5 off at a sample, 3e-4 off the closed form, and the inverse's azimuth 7e-4 (pbrt's
// normalize(wo + wi) in float alike). The generated code sums them as HalfVectorSum, with
// the lengths' rounding removed (kernel.h); these cases test that it does.
TEST_CASE("generated Beckmann reflection, cos theta_o = 1") {
    RequireReflection(Distribution::Beckmann, 1, 131);
}
TEST_CASE("generated Beckmann reflection, cos theta_o = 0.5") {
    RequireReflection(Distribution::Beckmann, 0.5, 133);
}
TEST_CASE("generated Beckmann reflection, cos theta_o = 0.01") {
    RequireReflection(Distribution::Beckmann, 1e-2, 135);
}
TEST_CASE("generated GGX reflection, cos theta_o = 1") {
    RequireReflection(Distribution::GGX, 1, 137);
}
TEST_CASE("generated GGX reflection, cos theta_o = 0.5") {
    RequireReflection(Distribution::GGX, 0.5, 139);
}
TEST_CASE("generated GGX reflection, cos theta_o = 0.01") {
    RequireReflection(Distribution::GGX, 1e-2, 141);
}

TEST_CASE("generated microfacet reflection is finite at grazing incidence and alpha 1e-4") {
    RequireFiniteAtExtremes(Distribution::Beckmann);
    RequireFiniteAtExtremes(Distribution::GGX);
}

// (cos theta_o, n): a lobe at normal incidence, a broad and a sharp one at oblique incidence;
// the suite's time allows three (each costs ~3 s, the strategy's pdf being long). At n = 100
// the pdf's cos^n is taken as (1 + tan^2)^(-n/2) (a cosine's rounding would be multiplied
// by n) and the sample's sin from 1 - u^(2/(n+1)) by expm1, so float passes too.
TEST_CASE("generated Blinn-Phong") {
    // The half vector from reference::Phong, the reflection's density as for the microfacets.
    for (const auto& [cosThetaO, n] : {std::pair{1.0, 8.0}, {0.5, 1.0}, {0.5, 100.0}}) {
        const Vec3d wo = Incident(cosThetaO);
        const g::Vec3 o = ToGenerated(wo);
        DirectionStrategy s =
            Rejecting(Named(AETHER_DIRECTION(g, BlinnPhong, o, F(n)),
                            Parameters("n", n) + " " + Parameters("cos_o", cosThetaO)));
        DirectionCheckOptions options = ReflectionOptions(143);
        RequireAll(s, options, [wo, n](Vec3d x) {
            return x.z > 0
                       ? ReflectionOnSphere(wo, x, [n](Vec3d h) { return reference::Phong(h, n); })
                       : 0.0;
        });
    }
}

namespace {

// eta = 1 / 1.5 (into glass); (cos theta_o, alpha) = (1, 0.1) and (0.5, 0.5).
void RequireRefraction(Distribution d, uint64_t seed) {
    for (const auto& [cosThetaO, alpha] : {std::pair{1.0, 0.1}, {0.5, 0.5}})
        RequireAll(Refraction(d, alpha, Incident(cosThetaO), 1 / 1.5), Options(seed), {});
}

} // namespace

TEST_CASE("generated Beckmann refraction") {
    RequireRefraction(Distribution::Beckmann, 145);
}
TEST_CASE("generated GGX refraction") {
    RequireRefraction(Distribution::GGX, 147);
}
