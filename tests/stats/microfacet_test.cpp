// A microfacet reflection lobe written by hand (sample h, reflect wo) at normal, oblique and
// grazing incidence and roughness 0.01 to 1: the sharp lobes (alpha = 0.01) are where the
// chi-square test's adaptive integration matters.
#include "closed_form.h"
#include "direction_checks.h"
#include "reference_pdfs.h"
#include "require.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace aether::stats;

namespace {

Vec3d Incident(double cosTheta) {
    return {std::sqrt((1 - cosTheta) * (1 + cosTheta)), 0, cosTheta};
}

void RequireReflection(MicrofacetDistribution distribution, double cosThetaO, uint64_t seed) {
    Vec3d wo = Incident(cosThetaO);
    for (double alpha : {0.01, 0.1, 0.5, 1.0}) {
        DirectionStrategy s = MicrofacetReflection(distribution, alpha, wo);
        DirectionCheckOptions o = DoublePrecision();
        o.seed = seed;
        o.mayReject = true; // below the horizon
        o.inSupport = [](Vec3d wi) { return wi.z > 0; };
        for (const CheckResult& r : RunDirectionChecks(s, o))
            AETHER_CHECK_PASSES(r);
        auto normalPdf = [=](Vec3d h) {
            return distribution == MicrofacetDistribution::Beckmann
                       ? reference::BeckmannNormal(h, alpha)
                       : reference::GGXNormal(h, alpha);
        };
        AETHER_CHECK_PASSES(CheckClosedForm(
            s, [&](Vec3d wi) { return reference::Reflection(wo, wi, normalPdf); }, o));
    }
}

void RequireFiniteAtExtremes(MicrofacetDistribution distribution) {
    for (double cosThetaO : {1e-6, 1.0})
        for (double alpha : {1e-4, 1.0})
            AETHER_CHECK_PASSES(
                CheckFinite(MicrofacetReflection(distribution, alpha, Incident(cosThetaO)), {}));
}

} // namespace

TEST_CASE("Beckmann reflection, cos theta_o = 1") {
    RequireReflection(MicrofacetDistribution::Beckmann, 1, 21);
}
TEST_CASE("Beckmann reflection, cos theta_o = 0.5") {
    RequireReflection(MicrofacetDistribution::Beckmann, 0.5, 22);
}
TEST_CASE("Beckmann reflection, cos theta_o = 0.01") {
    RequireReflection(MicrofacetDistribution::Beckmann, 1e-2, 23);
}
TEST_CASE("GGX reflection, cos theta_o = 1") {
    RequireReflection(MicrofacetDistribution::GGX, 1, 24);
}
TEST_CASE("GGX reflection, cos theta_o = 0.5") {
    RequireReflection(MicrofacetDistribution::GGX, 0.5, 25);
}
TEST_CASE("GGX reflection, cos theta_o = 0.01") {
    RequireReflection(MicrofacetDistribution::GGX, 1e-2, 26);
}

TEST_CASE("microfacet reflection is finite at grazing incidence and alpha 1e-4") {
    RequireFiniteAtExtremes(MicrofacetDistribution::Beckmann);
    RequireFiniteAtExtremes(MicrofacetDistribution::GGX);
}
