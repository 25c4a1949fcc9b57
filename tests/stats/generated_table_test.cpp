// The environment-map strategy (stdlib/sampling/environment.aeth) as aethc generates it: a
// direction drawn through a piecewise-constant table over the latitude-longitude image, through
// the harness's checks and against the density computed here from the table's raw weights.
#include "direction_checks.h"
#include "environment.h"
#include "generated_adapters.h"
#include "reference_pdfs.h"
#include "require.h"
#include "rng.h"
#include "tables.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <vector>

using namespace aether::stats;
using namespace aether::stats::generated;

namespace {

namespace e = aeth::generated;
constexpr bool kDouble = std::is_same_v<e::Float, double>;
constexpr double kPi = std::numbers::pi;

// A 64 x 32 map with a bright spot (a sun 20 times the sky) and a dark band: cells of weight 0,
// where the density must be 0. The rows at the poles are dark too, because there the density
// of a lat-long table, value / (2 pi^2 sin theta), is unbounded, which no cell quadrature
// integrates (the harness leaves out the (phi, theta) sphere for the same reason).
constexpr int kNu = 64, kNv = 32;

double Weight(int i, int j) {
    if (j == 0 || j == kNv - 1 || (j >= 20 && j < 23)) {
        return 0;
    }
    const double u = (i + 0.5) / kNu, v = (j + 0.5) / kNv;
    const double d2 = (u - 0.3) * (u - 0.3) + (v - 0.4) * (v - 0.4);
    return (1 + 20 * std::exp(-d2 / 0.005)) * std::sin(kPi * v);
}

// The map's (u, v) of a direction, in Mitsuba's layout: u = atan2(x, -z) / 2 pi in [0, 1),
// v = acos(y) / pi.
Vec2d MapCoordinates(Vec3d d) {
    double u = std::atan2(d.x, -d.z) / (2 * kPi);
    u -= std::floor(u);
    return {u, std::acos(std::clamp(d.y, -1.0, 1.0)) / kPi};
}

// The density in solid angle from the weights alone: the table's density w nu nv / sum(w) in
// (u, v), over the Jacobian 2 pi^2 sin theta of (u, v) -> direction.
double ClosedForm(Vec3d d, double total) {
    const Vec2d uv = MapCoordinates(d);
    const int i = std::min(int(uv.x * kNu), kNu - 1), j = std::min(int(uv.y * kNv), kNv - 1);
    const double sinTheta = std::sqrt(std::max(0.0, 1 - d.y * d.y));
    if (Weight(i, j) == 0 || sinTheta == 0) {
        return 0;
    }
    return Weight(i, j) * kNu * kNv / total / (2 * kPi * kPi * sinTheta);
}

} // namespace

TEST_CASE("generated environment-map directions") {
    std::vector<e::Float> weights;
    double total = 0;
    for (int j = 0; j < kNv; ++j) {
        for (int i = 0; i < kNu; ++i) {
            weights.push_back(e::Float(Weight(i, j)));
            total += double(weights.back());
        }
    }
    const e::Table2D table(weights, kNu, kNv);
    DirectionCheckOptions o = kDouble ? DoublePrecision() : DirectionCheckOptions{};
    o.seed = 301;
    o.inSupport = [](Vec3d d) {
        const Vec2d uv = MapCoordinates(d);
        const int i = std::min(int(uv.x * kNu), kNu - 1), j = std::min(int(uv.y * kNv), kNv - 1);
        return Weight(i, j) > 0;
    };
    const e::Table2D* t = &table;
    const DirectionStrategy s = Direction<e::Float, e::Vec2, e::Vec3>(
        "EnvironmentDirection", [t](e::Vec2 u) { return e::SampleEnvironmentDirection(u, *t); },
        [t](e::Vec3 x) { return e::EnvironmentDirectionPDF(x, *t); },
        [t](e::Vec3 x, e::Vec2* u) { return e::InvertEnvironmentDirection(x, *t, u); },
        [t](e::Vec3 x) { return e::EnvironmentDirectionPDFOnSupport(x, *t); });
    for (const CheckResult& r : RunDirectionChecks(s, o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, [total](Vec3d d) { return ClosedForm(d, total); }, o));
}

// x follows a 1D table of 10 cells (one of weight 0), y is uniform: the density is the
// table's, w nu / sum(w), at x, exactly, on the unit square and 0 off it; each sample reports
// it; the inverse gives u back (1e-5 in float, 1e-12 in double, away from cell edges where
// the warp's slope changes); the histogram of 10^6 samples over the cells follows the weights.
TEST_CASE("generated point through a 1D table") {
    const std::vector<e::Float> weights{1, 2, 0, 4, 8, 1, 0.5, 3, 2, 1};
    const e::Table1D table(weights);
    const double total = 22.5;
    const auto closed = [&](double x, double y) {
        if (x < 0 || x > 1 || y < 0 || y > 1)
            return 0.0;
        const int i = std::min(int(x * 10), 9);
        return double(weights[std::size_t(i)]) * 10 / total;
    };
    PCG32 rng(311);
    std::vector<double> counts(10, 0);
    const int n = 1'000'000;
    const double tolerance = kDouble ? 1e-12 : 1e-5;
    for (int k = 0; k < n; ++k) {
        const Vec2d ud = rng.Next2D();
        const e::Vec2 u{e::Float(ud.x), e::Float(ud.y)};
        const auto s = e::SampleTableRow(u, table);
        const double x = double(s.x.x), y = double(s.x.y);
        REQUIRE(closed(x, y) > 0);
        REQUIRE(double(s.pdf) == Approx(closed(x, y)).epsilon(1e-6));
        REQUIRE(double(e::TableRowPDF(s.x, table)) == double(s.pdf));
        REQUIRE(double(e::TableRowPDFOnSupport(s.x, table)) == double(s.pdf));
        counts[std::size_t(std::min(int(x * 10), 9))] += 1;
        const double cell = x * 10 - std::floor(x * 10);
        if (k % 100 == 0 && cell > 1e-3 && cell < 1 - 1e-3) {
            e::Vec2 back[e::kTableRowMaxPreimages];
            REQUIRE(e::InvertTableRow(s.x, table, back) == 1);
            CHECK(std::abs(double(back[0].x) - ud.x) <= tolerance);
            CHECK(std::abs(double(back[0].y) - ud.y) <= tolerance);
        }
    }
    // Pearson over the 8 cells of positive weight (7 degrees of freedom); 24.32 is the 0.999
    // quantile, so a correct sampler fails once in a thousand seeds; this seed is fixed.
    double chi2 = 0;
    for (int i = 0; i < 10; ++i) {
        const double expected = n * double(weights[std::size_t(i)]) / total;
        if (expected == 0) {
            CHECK(counts[std::size_t(i)] == 0);
        } else {
            chi2 += (counts[std::size_t(i)] - expected) * (counts[std::size_t(i)] - expected)
                    / expected;
        }
    }
    CHECK(chi2 < 24.32);
    // The density is 0 off the square and in the cells of weight 0.
    CHECK(e::TableRowPDF(e::Vec2{e::Float(-0.01), e::Float(0.5)}, table) == 0);
    CHECK(e::TableRowPDF(e::Vec2{e::Float(0.5), e::Float(1.01)}, table) == 0);
    CHECK(e::TableRowPDF(e::Vec2{e::Float(0.25), e::Float(0.5)}, table) == 0);
}
