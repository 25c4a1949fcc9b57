// The environment-map strategy (stdlib/sampling/environment.aeth) as aethc generates it: a
// direction drawn through a piecewise-constant table over the latitude-longitude image, through
// the harness's checks and against the density computed here from the table's raw weights.
#include "direction_checks.h"
#include "environment.h"
#include "generated_adapters.h"
#include "reference_pdfs.h"
#include "require.h"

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
        [t](e::Vec3 x, e::Vec2* u) { return e::InvertEnvironmentDirection(x, *t, u); });
    for (const CheckResult& r : RunDirectionChecks(s, o))
        AETHER_CHECK_PASSES(r);
    AETHER_CHECK_PASSES(CheckClosedForm(s, [total](Vec3d d) { return ClosedForm(d, total); }, o));
}
