// The closed-form direction strategies pass every check; parametrised lobes at several
// parameters, and finite at the extreme ones.
#include "closed_form.h"
#include "direction_checks.h"
#include "reference_pdfs.h"
#include "require.h"

#include <catch2/catch.hpp>

using namespace aether::stats;

namespace {

bool UpperHemisphere(Vec3d x) {
    return x.z >= 0;
}

void RequireAllChecks(const DirectionStrategy& s, const DirectionCheckOptions& options,
                      const std::function<double(Vec3d)>& closedForm) {
    for (const CheckResult& r : RunDirectionChecks(s, options))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, closedForm, options));
}

DirectionCheckOptions Hemispherical(uint64_t seed) {
    DirectionCheckOptions o = DoublePrecision();
    o.seed = seed;
    o.inSupport = UpperHemisphere;
    return o;
}

} // namespace

TEST_CASE("cosine hemisphere") {
    RequireAllChecks(CosineHemisphere(), Hemispherical(11), reference::Cosine);
}

TEST_CASE("uniform hemisphere") {
    RequireAllChecks(UniformHemisphere(), Hemispherical(12), reference::UniformHemisphere);
}

TEST_CASE("uniform sphere") {
    DirectionCheckOptions o = DoublePrecision();
    o.seed = 13;
    RequireAllChecks(UniformSphere(), o, reference::UniformSphere);
}

TEST_CASE("uniform cone") {
    for (double cosMax : {0.5, 0.99}) {
        DirectionCheckOptions o = DoublePrecision();
        o.seed = 14;
        o.inSupport = [cosMax](Vec3d x) { return x.z >= cosMax; };
        RequireAllChecks(UniformCone(cosMax), o,
                         [cosMax](Vec3d x) { return reference::Cone(x, cosMax); });
    }
}

TEST_CASE("Beckmann normals") {
    for (double alpha : {0.01, 0.1, 0.5, 1.0})
        RequireAllChecks(BeckmannNormals(alpha), Hemispherical(15),
                         [alpha](Vec3d h) { return reference::BeckmannNormal(h, alpha); });
    for (double alpha : {1e-4, 1.0})
        AETHER_CHECK_PASSES(CheckFinite(BeckmannNormals(alpha), {}));
}

TEST_CASE("GGX normals") {
    for (double alpha : {0.01, 0.1, 0.5, 1.0})
        RequireAllChecks(GGXNormals(alpha), Hemispherical(16),
                         [alpha](Vec3d h) { return reference::GGXNormal(h, alpha); });
    for (double alpha : {1e-4, 1.0})
        AETHER_CHECK_PASSES(CheckFinite(GGXNormals(alpha), {}));
}

TEST_CASE("Phong lobe") {
    for (double n : {1.0, 2.0, 4.0, 8.0, 12.0, 100.0})
        RequireAllChecks(PhongLobe(n), Hemispherical(17),
                         [n](Vec3d x) { return reference::Phong(x, n); });
}
