#include "estimator/estimator.h"
#include "estimator/mis.h"
#include "sampler/pcg32.h"
#include "support/allocation_count.h"

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <vector>

using namespace aether::rt;

namespace {

constexpr std::array kHeuristics = {MisHeuristic::Balance, MisHeuristic::Power,
                                    MisHeuristic::Cutoff, MisHeuristic::Maximum};

} // namespace

TEST_CASE("MIS weights take Veach's values", "[estimator]") {
    const std::array<float, 3> q = {1.0f, 2.0f, 0.05f};
    CHECK(MisWeight(MisHeuristic::Balance, q, 0) == Approx(1 / 3.05));
    CHECK(MisWeight(MisHeuristic::Power, q, 1) == Approx(4 / 5.0025));
    // 0.05 < 0.1 · 2 is cut off; the others share the balance weight.
    CHECK(MisWeight(MisHeuristic::Cutoff, q, 2) == 0.0f);
    CHECK(MisWeight(MisHeuristic::Cutoff, q, 0) == Approx(1 / 3.0));
    CHECK(MisWeight(MisHeuristic::Maximum, q, 1) == 1.0f);
    CHECK(MisWeight(MisHeuristic::Maximum, q, 0) == 0.0f);
    CHECK(BalanceHeuristic(1, 1.0f, 2, 1.0f) == Approx(1 / 3.0));
    CHECK(PowerHeuristic(1, 3.0f, 1, 1.0f) == Approx(0.9));
}

TEST_CASE("MIS weights sum to 1 wherever some density is nonzero", "[estimator]") {
    Pcg32 rng(3, 5);
    for (MisHeuristic h : kHeuristics) {
        for (int trial = 0; trial < 500; ++trial) {
            std::array<float, 5> q{};
            const int n = 1 + static_cast<int>(rng.NextUInt() % 5);
            for (int k = 0; k < n; ++k) {
                // Densities over 60 orders of magnitude, some exactly 0, some tied.
                const float u = rng.NextFloat();
                q[k] = u < 0.2f ? 0.0f : (u < 0.3f ? 1.0f : std::exp2(120 * rng.NextFloat() - 60));
            }
            q[0] = q[0] == 0 ? 1e-3f : q[0];
            float sum = 0;
            const long long before = AllocationCount();
            for (int k = 0; k < n; ++k) {
                const float w = MisWeight(h, std::span(q.data(), n), k);
                CHECK((w >= 0 && w <= 1));
                CHECK((q[k] > 0 || w == 0));
                sum += w;
            }
            CHECK(AllocationCount() == before);
            CHECK(sum == Approx(1.0f).epsilon(1e-5));
        }
    }
}

TEST_CASE("the power heuristic does not overflow at large densities", "[estimator]") {
    CHECK(PowerHeuristic(1, 1e30f, 1, 1e29f) == Approx(1 / 1.01));
    const std::array<float, 2> q = {3e38f, 1e38f};
    CHECK(MisWeight(MisHeuristic::Power, q, 0) == Approx(0.9));
}

TEST_CASE("an estimator of density 0 contributes 0; non-finite results are counted",
          "[estimator]") {
    EstimatorStats stats;
    CHECK(Estimate(Rgb(2), 4, stats) == Rgb(0.5f));
    CHECK(Estimate(Rgb(1), 0, stats).IsBlack());
    CHECK(Estimate(Rgb(std::numeric_limits<float>::infinity()), 0, stats).IsBlack());
    CHECK(Estimate(Rgb(std::nanf("")), 1, stats).IsBlack());
    CHECK(Estimate(Rgb(1), 1e-45f, stats).IsBlack()); // overflows to infinity
    CHECK(Estimate(Rgb(1), -1, stats).IsBlack());
    CHECK(EstimateWeighted(Rgb(std::nanf("")), 0, 0, stats).IsBlack());
    CHECK(stats.samples == 7);
    CHECK(stats.zeroPdf == 3);
    CHECK(stats.nonFinite == 3);
    EstimatorStats total;
    total += stats;
    total += stats;
    CHECK(total.nonFinite == 6);
}

TEST_CASE("MIS-combined estimates of a known integral are unbiased", "[estimator]") {
    // ∫_0^1 3x² dx = 1 by Combine, with one sample per strategy from p1(x) = 1 and p2(x) = 2x
    // each iteration. Every heuristic's weights sum to 1, so each estimate is unbiased. With n =
    // 200000 seeded iterations the per-iteration standard deviation is below 1.2 for all four
    // (the maximum heuristic's is the largest), so 5 standard errors is 0.0134: a biased
    // weight (e.g. both weights 1, giving 2) fails by two orders of magnitude.
    const auto f = [](float x) { return 3 * x * x; };
    for (MisHeuristic h : kHeuristics) {
        Pcg32 rng(42, 7);
        const int n = 200000;
        double sum = 0;
        EstimatorStats stats;
        for (int i = 0; i < n; ++i) {
            const float x1 = rng.NextFloat();
            const float x2 = std::sqrt(rng.NextFloat());
            const std::array<Rgb, 2> values = {Rgb(f(x1)), Rgb(f(x2))};
            const std::array<float, 4> pdfs = {1.0f, 2 * x1, 1.0f, 2 * x2};
            sum += Combine(h, values, pdfs, stats).r;
        }
        CHECK(sum / n == Approx(1.0).margin(0.0134));
        CHECK(stats.nonFinite == 0);
    }
}
