// The bsdf/ modules of the standard library as aethc generates them, in the precision of the
// executable, through every check of the harness: the Phong lobe, Beckmann and GGX normals,
// the reflections about them (at the incidences and roughnesses of microfacet_test.cpp),
// Blinn-Phong and the refractions. The closed forms are reference_pdfs.h's; reference_pdfs.h
// has none for refraction, so the refractions go through every check but that one.
//
// The generated reflections keep every sample: a reflection below the horizon is returned, not
// rejected as in the hand-written MicrofacetReflection, so the density integrates to 1 over the
// whole sphere and has no support to check beyond it; their closed form is reference::Reflection
// continued below the horizon (ReflectionOnSphere).
//
// Cases tagged [!mayfail] fail checks through defects of the generated code, written down at
// each case; they run with kFailingCellCap.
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

// Per-cell quadrature cap of the [!mayfail] cases, below the harness's 2e7: there an unbounded
// density (a reflection kept below the horizon has density ~ 1 / |x + o| near x = -o) or a NaN
// on a cell edge exhausts any cap, and at 2e7 the hundreds of such cells would take minutes per
// strategy. A lower cap can only add failures ("cells hit the quadrature budget"), never hide
// one; 5e4 is still above what a smooth or alpha >= 0.1 lobe's cells need (~10^3 to 10^4).
// Restore the default when a case passes again.
constexpr int64_t kFailingCellCap = 50'000;

DirectionCheckOptions FailingOptions(uint64_t seed, std::function<bool(Vec3d)> support = {}) {
    DirectionCheckOptions o = Options(seed, std::move(support));
    o.integration.maxEvaluationsPerCell = kFailingCellCap;
    return o;
}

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

DirectionStrategy Reflection(Distribution d, double alpha, Vec3d wo) {
    const F a = F(alpha);
    const g::Vec3 o = ToGenerated(wo);
    DirectionStrategy s = d == Distribution::Beckmann
                              ? AETHER_DIRECTION(g, BeckmannReflection, o, a)
                              : AETHER_DIRECTION(g, GgxReflection, o, a);
    return Named(s, Parameters("alpha", alpha) + " " + Parameters("cos_o", wo.z));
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

void RequireReflection(Distribution d, double cosThetaO, uint64_t seed, bool failing) {
    const Vec3d wo = Incident(cosThetaO);
    for (const double alpha : {0.01, 0.1, 0.5, 1.0})
        RequireAll(Reflection(d, alpha, wo), failing ? FailingOptions(seed) : Options(seed),
                   [=](Vec3d wi) {
                       return ReflectionOnSphere(wo, wi,
                                                 [=](Vec3d h) { return NormalPdf(d, h, alpha); });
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

// Reflections. Oblique incidence (samples below the horizon are kept: the language has no
// rejection yet) fails chi-square and normalisation where the cells around x = -o hit the cap
// (the density ~ 1 / |x + o| there), and sample pdf by ~1e-6 in f64 (pdf ~ 2e4 near x = -o).
TEST_CASE("generated Beckmann reflection, cos theta_o = 1") {
    RequireReflection(Distribution::Beckmann, 1, 131, false);
}
TEST_CASE("generated Beckmann reflection, cos theta_o = 0.5", "[!mayfail]") {
    RequireReflection(Distribution::Beckmann, 0.5, 133, true);
}
TEST_CASE("generated Beckmann reflection, cos theta_o = 0.01", "[!mayfail]") {
    RequireReflection(Distribution::Beckmann, 1e-2, 135, true);
}
TEST_CASE("generated GGX reflection, cos theta_o = 1") {
    RequireReflection(Distribution::GGX, 1, 137, false);
}
TEST_CASE("generated GGX reflection, cos theta_o = 0.5", "[!mayfail]") {
    RequireReflection(Distribution::GGX, 0.5, 139, true);
}
TEST_CASE("generated GGX reflection, cos theta_o = 0.01", "[!mayfail]") {
    RequireReflection(Distribution::GGX, 1e-2, 141, true);
}

TEST_CASE("generated microfacet reflection is finite at grazing incidence and alpha 1e-4") {
    RequireFiniteAtExtremes(Distribution::Beckmann);
    RequireFiniteAtExtremes(Distribution::GGX);
}

// Oblique incidence (samples below the horizon are kept, as for the microfacet reflections):
// at n = 1 chi-square and normalisation fail with the cells around x = -o at the cap and sample
// pdf is off by 1.5e-7 in f64 (pdf ~ 6e3 near x = -o); in f32 the cells there integrate to NaN
// and sample pdf (pdf(x) up to 12.6 x off), inverse and closed form fail at n = 1 and 100.
// f32 at normal incidence: the closed form is off by 1.3e-4 in the tail (pdf 2.4e-12).
// (cos theta_o, n): a lobe at normal incidence, a broad and a sharp one at oblique incidence;
// the suite's time allows three (each costs ~3 s, the strategy's pdf being long).
TEST_CASE("generated Blinn-Phong", "[!mayfail]") {
    // The half vector from reference::Phong, the reflection's density as for the microfacets.
    for (const auto& [cosThetaO, n] : {std::pair{1.0, 8.0}, {0.5, 1.0}, {0.5, 100.0}}) {
        const Vec3d wo = Incident(cosThetaO);
        const g::Vec3 o = ToGenerated(wo);
        DirectionStrategy s = Named(AETHER_DIRECTION(g, BlinnPhong, o, F(n)),
                                    Parameters("n", n) + " " + Parameters("cos_o", cosThetaO));
        RequireAll(s, FailingOptions(143), [wo, n](Vec3d x) {
            return ReflectionOnSphere(wo, x, [n](Vec3d h) { return reference::Phong(h, n); });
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
