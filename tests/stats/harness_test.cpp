// The harness's own numerics: incomplete gamma, chi-square pooling, Sidak, quadrature; and why
// the expected counts need adaptive integration (a fixed trapezoid rule fails sharp lobes).
#include "chi_square.h"
#include "closed_form.h"
#include "direction_checks.h"
#include "incomplete_gamma.h"
#include "quadrature.h"
#include "require.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace aether::stats;

namespace {

// Q(n, x) for integer n as the Poisson sum e^-x sum_{k<n} x^k / k!, term by term in logarithms.
double PoissonQ(int n, double x) {
    double sum = 0;
    for (int k = 0; k < n; ++k)
        sum += std::exp(-x + k * std::log(x) - std::lgamma(k + 1.0));
    return sum;
}

} // namespace

TEST_CASE("incomplete gamma against closed forms") {
    for (double x : {1e-3, 0.5, 1.0, 2.0, 10.0, 50.0}) {
        CHECK(RegularizedGammaQ(1, x) == Approx(std::exp(-x)).epsilon(1e-13));
        CHECK(RegularizedGammaQ(0.5, x) == Approx(std::erfc(std::sqrt(x))).epsilon(1e-12));
        // dof 2: the p-value is exp(-statistic / 2).
        CHECK(ChiSquarePValue(2 * x, 2) == Approx(std::exp(-x)).epsilon(1e-13));
        CHECK(RegularizedGammaP(3, x) + RegularizedGammaQ(3, x) == Approx(1).epsilon(1e-14));
    }
    // The degrees of freedom of a sphere grid (thousands), in the bulk and far in the tail.
    for (int n : {50, 2500})
        for (double f : {0.9, 1.0, 1.1, 1.3})
            CHECK(RegularizedGammaQ(n, f * n) == Approx(PoissonQ(n, f * n)).epsilon(1e-9));
}

TEST_CASE("Sidak correction") {
    // 1 - (1 - 0.01)^(1/64).
    CHECK(SidakAlpha(0.01, 64) == Approx(1.5703e-4).epsilon(1e-4));
    CHECK(SidakAlpha(0.01, 1) == Approx(0.01).epsilon(1e-14));
}

TEST_CASE("Pearson pools small cells and fails samples where none are expected") {
    std::vector<double> expected = {1, 2, 3, 100, 100}, observed = {1, 2, 3, 100, 100};
    PearsonResult r = PearsonChiSquare(observed, expected);
    CHECK(r.failure.empty());
    CHECK(r.pooledCells == 3); // 1 + 2 + 3 pooled into one term of 6
    CHECK(r.dof == 2);
    CHECK(r.statistic == 0);
    PearsonResult impossible = PearsonChiSquare({1, 5}, {0, 6});
    CHECK_FALSE(impossible.failure.empty());
}

TEST_CASE("adaptive Simpson resolves a narrow peak a fixed rule misses") {
    // A Gaussian of width 1e-3 off the nodes of any coarse rule; its integral is sqrt(pi) 1e-3.
    auto peak = [](double x) { return std::exp(-std::pow((x - 0.3137) / 1e-3, 2)); };
    QuadratureBudget budget;
    double exact = std::sqrt(std::numbers::pi) * 1e-3;
    CHECK(AdaptiveSimpson(peak, -1, 1, {}, budget) == Approx(exact).epsilon(1e-7));
    double trapezoid = Trapezoid2D([&](double x, double) { return peak(x); }, -1, 1, 0, 1, 4);
    CHECK(std::abs(trapezoid - exact) > 0.5 * exact);
}

TEST_CASE("the trapezoid rule fails sharp lobes that adaptive integration passes") {
    DirectionCheckOptions trapezoid = DoublePrecision();
    trapezoid.integration.quadrature = CellQuadrature::Trapezoid4x4;
    // A lobe at the pole: the rule's node at cos theta = 1 weighs the peak 1/(pi alpha^2) over a
    // ninth of a cell, so the expected mass is many times 1.
    AETHER_REQUIRE_REJECTS(ChiSquareTest(BeckmannNormals(0.01), trapezoid));
    // A lobe inside cells (reflection at 60 degrees): nodes 0.02 rad apart straddle it.
    trapezoid.mayReject = true;
    trapezoid.seed = 2;
    DirectionStrategy oblique =
        MicrofacetReflection(MicrofacetDistribution::Beckmann, 0.01, {std::sqrt(0.75), 0, 0.5});
    AETHER_REQUIRE_REJECTS(ChiSquareTest(oblique, trapezoid));
    // The same lobe with the default adaptive rule (also in microfacet_test.cpp).
    DirectionCheckOptions adaptive = DoublePrecision();
    adaptive.mayReject = true;
    adaptive.seed = 2;
    AETHER_REQUIRE_PASSES(ChiSquareTest(oblique, adaptive));
}
