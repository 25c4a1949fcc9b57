// Wrong strategies are rejected: each check is shown able to fail, on the errors it exists to
// catch. Each test asserts the rejection; the printed line carries the statistic.
#include "closed_form.h"
#include "direction_checks.h"
#include "planar_checks.h"
#include "reference_pdfs.h"
#include "require.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace aether::stats;

namespace {

DirectionCheckOptions Hemispherical() {
    DirectionCheckOptions o = DoublePrecision();
    o.seed = 41;
    o.inSupport = [](Vec3d x) { return x.z >= 0; };
    return o;
}

} // namespace

TEST_CASE("a density 2% too high is rejected") {
    DirectionStrategy s = CosineHemisphere();
    s.name = "cosine hemisphere, pdf * 1.02";
    auto sample = s.sample;
    auto pdf = s.pdf;
    s.sample = [sample](Vec2d u) {
        auto r = sample(u);
        r->pdf *= 1.02;
        return r;
    };
    s.pdf = [pdf](Vec3d x) { return 1.02 * pdf(x); };
    AETHER_REQUIRE_REJECTS(CheckNormalization(s, Hemispherical()));
    // Reported, not required: a uniform 2% excess gives the chi-square statistic a noncentrality
    // of only n 0.02^2 / 1.02 = 392 against ~2500 dof, so it rejects at this level with power
    // ~95% (p ~ 2e-6 at this seed); the normalisation check catches it with certainty.
    Report(ChiSquareTest(s, Hemispherical()));
    // The sampled pdf agrees with pdf(x): only the two integral checks can see this error.
    AETHER_REQUIRE_PASSES(CheckSamplePDF(s, Hemispherical()));

    PlanarStrategy disk = UniformDisk();
    auto diskPdf = disk.pdf;
    disk.pdf = [diskPdf](Vec2d p) { return 1.02 * diskPdf(p); };
    AETHER_REQUIRE_REJECTS(CheckNormalization(disk, UnitDiskRegion(), PlanarDoublePrecision()));
}

TEST_CASE("cosine sampling with the uniform-hemisphere density is rejected") {
    DirectionStrategy cosine = CosineHemisphere();
    DirectionStrategy s;
    s.name = "cosine sampling, uniform density";
    s.sample = [sample = cosine.sample](Vec2d u) {
        auto r = sample(u);
        r->pdf = 1 / (2 * reference::kPi);
        return r;
    };
    s.pdf = UniformHemisphere().pdf;
    AETHER_REQUIRE_REJECTS(ChiSquareTest(s, Hemispherical()));
    // Normalised and self-consistent: nothing but the chi-square test can catch it.
    AETHER_REQUIRE_PASSES(CheckNormalization(s, Hemispherical()));
    AETHER_REQUIRE_PASSES(CheckSamplePDF(s, Hemispherical()));
}

TEST_CASE("rejected samples the density does not account for are rejected") {
    // 5% of samples dropped while the pdf still integrates to 1: the rejection cell sees it.
    DirectionStrategy s = UniformSphere();
    s.name = "uniform sphere dropping 5%";
    s.sample = [sample = s.sample](Vec2d u) -> std::optional<DirectionSample> {
        if (u.y > 0.95)
            return std::nullopt;
        return sample({u.x, u.y / 0.95});
    };
    s.invert = nullptr;
    DirectionCheckOptions o = DoublePrecision();
    o.seed = 42;
    AETHER_REQUIRE_REJECTS(ChiSquareTest(s, o));
}

TEST_CASE("a density nonzero below the horizon is rejected by the support check") {
    // Mitsuba 3.9.1's roughplastic pdf() in JIT variants had this fault (unmasked result).
    DirectionStrategy s = CosineHemisphere();
    s.name = "cosine hemisphere, |cos| below the horizon";
    s.pdf = [](Vec3d x) { return std::abs(x.z) / reference::kPi; };
    AETHER_REQUIRE_REJECTS(CheckSupport(s, Hemispherical()));
}

namespace {

// s reporting (1 + error) times its density with each sample.
DirectionStrategy SampledPdfOff(DirectionStrategy s, double error) {
    s.sample = [sample = s.sample, error](Vec2d u) {
        auto r = sample(u);
        r->pdf *= 1 + error;
        return r;
    };
    return s;
}

} // namespace

TEST_CASE("a sampled pdf different from pdf(x) is rejected") {
    AETHER_REQUIRE_REJECTS(
        CheckSamplePDF(SampledPdfOff(BeckmannNormals(0.1), 1e-4), Hemispherical()));
}

// The allowance for the rounding of x grows with the lobe's slope; on the sharpest lobe tested
// (alpha = 0.01, |grad log pdf| up to ~600 per radian: ~1.5e-4 in float) it still leaves a
// density 0.1 % off rejected.
TEST_CASE("a sampled pdf off by 0.1 percent on a sharp lobe is rejected") {
    AETHER_REQUIRE_REJECTS(
        CheckSamplePDF(SampledPdfOff(BeckmannNormals(0.01), 1e-3), Hemispherical()));
}

TEST_CASE("a wrong inverse is rejected") {
    DirectionStrategy s = PhongLobe(4);
    s.name = "Phong n=4 with the inverse of n=5";
    s.invert = PhongLobe(5).invert;
    AETHER_REQUIRE_REJECTS(CheckInverse(s, Hemispherical()));
}

TEST_CASE("a NaN at grazing angles is rejected") {
    // The unguarded Beckmann form: 0/0 on the horizon.
    DirectionStrategy s = BeckmannNormals(0.1);
    s.name = "Beckmann, unguarded";
    s.pdf = [](Vec3d h) {
        double tan2 = (h.x * h.x + h.y * h.y) / (h.z * h.z);
        return std::exp(-tan2 / 0.01) / (reference::kPi * 0.01 * h.z * h.z * h.z);
    };
    AETHER_REQUIRE_REJECTS(CheckFinite(s, Hemispherical()));
}

TEST_CASE("a density different from its closed form is rejected") {
    AETHER_REQUIRE_REJECTS(
        CheckClosedForm(CosineHemisphere(), reference::UniformHemisphere, Hemispherical()));
}

TEST_CASE("a density on the support that differs from the pdf is rejected") {
    DirectionStrategy s = CosineHemisphere();
    s.name = "cosine hemisphere, on the support pdf * (1 + 1e-4)";
    s.pdfOnSupport = s.pdf;
    AETHER_REQUIRE_PASSES(CheckPdfOnSupport(s, Hemispherical()));
    // 1e-4 is ten times the float tolerance and 10^5 times the double one in force here.
    s.pdfOnSupport = [pdf = s.pdf](Vec3d x) { return (1 + 1e-4) * pdf(x); };
    AETHER_REQUIRE_REJECTS(CheckPdfOnSupport(s, Hemispherical()));
    // Without the membership test it may be anything off the support, but not NaN on it.
    s.pdfOnSupport = [pdf = s.pdf](Vec3d x) { return x.z > 0.99 ? std::nan("") : pdf(x); };
    AETHER_REQUIRE_REJECTS(CheckPdfOnSupport(s, Hemispherical()));

    PlanarStrategy disk = UniformDisk();
    disk.pdfOnSupport = [pdf = disk.pdf](Vec2d p) { return 0.5 * pdf(p); };
    AETHER_REQUIRE_REJECTS(CheckPdfOnSupport(disk, PlanarDoublePrecision()));
}
