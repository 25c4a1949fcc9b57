#include "direction_checks.h"

#include "dump.h"
#include "format.h"
#include "on_support_check.h"
#include "rng.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

namespace aether::stats {
namespace {

// Round trips start at least this far from the faces of the unit square. There the maps are
// singular: u1 = 0 and u1 = 1 give the same direction (the inverse may return either), and
// maps such as cos theta = sqrt(1 - u0) have unbounded derivatives, so the round trip loses the
// digits the tolerance asks for.
constexpr double kFaceMargin = 1e-3;

// A density below this per steradian (or unit area) carries no probability that 10^6 samples
// could see, so closed-form comparisons do not ask for relative precision beneath it.
constexpr double kNegligibleDensity = 1e-12;

// A returned direction farther than this from the unit sphere is not on the domain: float
// strategies normalise to ~1e-7; 1e-4 leaves room while catching unnormalised vectors.
constexpr double kUnitLengthTolerance = 1e-4;

// Preimages must map back to within this distance of x (unit vectors; ~0.006 degrees).
constexpr double kPreimageTolerance = 1e-4;

CheckResult Start(const char* check, const DirectionStrategy& strategy) {
    CheckResult r;
    r.check = check;
    r.strategy = strategy.name;
    return r;
}

Vec3d UniformSphere(Vec2d u) {
    return SphericalDirection(2 * std::numbers::pi * u.y, 1 - 2 * u.x);
}

// Directions that cover the whole sphere: a Fibonacci lattice (even in area) and rings hugging
// the horizon and the poles, where supports end and lobes are sharpest.
std::vector<Vec3d> CoveringDirections() {
    std::vector<Vec3d> points;
    constexpr int fibonacci = 200'000;
    const double golden = std::numbers::pi * (3 - std::sqrt(5.0));
    for (int i = 0; i < fibonacci; ++i)
        points.push_back(SphericalDirection(golden * i, 1 - (2 * i + 1.0) / fibonacci));
    for (double z : {-1.0, -1 + 1e-9, -1e-3, -1e-6, -1e-12, 0.0, 1e-12, 1e-6, 1e-3, 1 - 1e-9, 1.0})
        for (int k = 0; k < 64; ++k)
            points.push_back(SphericalDirection(2 * std::numbers::pi * (k + 0.5) / 64, z));
    return points;
}

// Finite-difference steps. On the sphere: below the finest scale a density varies on (a lobe
// of alpha = 0.01 seen through a grazing reflection's half vector, which magnifies x by
// 1 / |x + o| = 50: 2e-4), above float rounding (6e-8), so a difference measures the slope to
// ~10 %. In the unit square the maps vary on scales of u near 1.
constexpr double kSphereStep = 1e-6;
constexpr double kSquareStep = 1e-4;

// |grad log pdf| at x on the sphere: how far the density moves when x does. Each tangent
// takes the smaller of the one-sided slopes, so a support boundary next to x (the density
// dropping to 0 at a horizon) does not count as sensitivity.
double LogPdfSlope(const DirectionStrategy& strategy, Vec3d x, double at) {
    const std::array<Vec3d, 3> frame = FrameAbout(x);
    double squared = 0;
    for (Vec3d t : {frame[0], frame[1]}) {
        const double ahead = strategy.pdf(Normalize(x + kSphereStep * t));
        const double behind = strategy.pdf(Normalize(x - kSphereStep * t));
        const double slope =
            std::min(std::abs(ahead - at), std::abs(at - behind)) / (kSphereStep * at);
        squared += slope * slope;
    }
    return std::sqrt(squared);
}

// The least singular value of the sampler's Jacobian d x / d u at u (central differences;
// one-sided where a neighbour is rejected): 1 / it is how far u moves per unit of x.
double LeastSingularValue(const DirectionStrategy& strategy, Vec2d u, Vec3d x) {
    Vec3d columns[2];
    for (int k = 0; k < 2; ++k) {
        const Vec2d step = k == 0 ? Vec2d{kSquareStep, 0} : Vec2d{0, kSquareStep};
        std::optional<DirectionSample> ahead = strategy.sample(u + step);
        std::optional<DirectionSample> behind = strategy.sample(u - step);
        const Vec3d hi = ahead ? ahead->x : x, lo = behind ? behind->x : x;
        const double width = ((ahead ? 1 : 0) + (behind ? 1 : 0)) * kSquareStep;
        if (width == 0)
            return 0;
        columns[k] = (1 / width) * (hi - lo);
    }
    const double g00 = Dot(columns[0], columns[0]), g11 = Dot(columns[1], columns[1]);
    const double g01 = Dot(columns[0], columns[1]);
    const double half = (g00 - g11) / 2;
    const double least = (g00 + g11) / 2 - std::sqrt(half * half + g01 * g01);
    return std::sqrt(std::max(least, 0.0));
}

} // namespace

DirectionCheckOptions DoublePrecision(DirectionCheckOptions options) {
    options.samplePdfTolerance = 1e-9;
    options.inverseTolerance = 1e-10;
    options.pointRounding = 0x1p-51;
    return options;
}

CheckResult ChiSquareTest(const DirectionStrategy& strategy, const DirectionCheckOptions& options) {
    CheckResult r = Start("chi-square", strategy);
    r.threshold = options.significance;
    const SphereGrid& grid = options.grid;
    CellIntegrals cells = IntegrateOverCells(strategy.pdf, grid, options.integration);
    for (double p : cells.probability)
        if (!(p >= 0) || !std::isfinite(p)) {
            r.message = "the pdf integrates to a negative or non-finite value over a cell";
            return r;
        }
    // Mitsuba's chi2.py bound: a mass this far above 1 is no distribution at all.
    if (cells.total > 1.1) {
        r.statistic = cells.total;
        r.message = Format("the pdf integrates to %.6f > 1.1", cells.total);
        return r;
    }

    std::vector<double> observed(grid.CellCount() + 1, 0.0);
    int64_t rejected = 0, offDomain = 0;
    PCG32 rng(options.seed);
    for (int64_t i = 0; i < options.sampleCount; ++i) {
        std::optional<DirectionSample> s = strategy.sample(rng.Next2D());
        if (!s) {
            ++rejected;
            continue;
        }
        if (!IsFinite(s->x) || std::abs(Length(s->x) - 1) > kUnitLengthTolerance) {
            ++offDomain;
            continue;
        }
        observed[grid.CellIndex(s->x)] += 1;
    }
    if (offDomain > 0) {
        r.message = Format("%.0f samples are not unit directions", offDomain);
        return r;
    }

    // The last cell holds the rejections: expected n (1 - mass), observed the rejected count.
    auto n = static_cast<double>(options.sampleCount);
    std::vector<double> expected(grid.CellCount() + 1);
    for (int c = 0; c < grid.CellCount(); ++c)
        expected[c] = n * cells.probability[c];
    expected.back() = n * std::max(0.0, 1 - cells.total);
    observed.back() = static_cast<double>(rejected);

    PearsonResult pearson = PearsonChiSquare(observed, expected);
    r.statistic = pearson.statistic;
    r.pValue = pearson.pValue;
    r.message = Format("dof %.0f, %.0f cells kept, %.0f pooled", pearson.dof, pearson.keptCells,
                       pearson.pooledCells)
                + Format(", mass %.7f, %.0f rejected, %.3g pdf evaluations", cells.total,
                         static_cast<double>(rejected), static_cast<double>(cells.evaluations))
                + (cells.exhaustedCells
                       ? Format(", %.0f cells hit the quadrature budget", cells.exhaustedCells)
                       : std::string());
    if (!pearson.failure.empty()) {
        r.message = pearson.failure + " (the last cell counts rejections); " + r.message;
        DumpHistogram(strategy.name, grid.phiRes, grid.cosThetaRes, observed, expected);
        return r;
    }
    r.passed = pearson.pValue >= options.significance;
    if (!r.passed)
        DumpHistogram(strategy.name, grid.phiRes, grid.cosThetaRes, observed, expected);
    return r;
}

CheckResult CheckNormalization(const DirectionStrategy& strategy,
                               const DirectionCheckOptions& options) {
    CheckResult r = Start("normalisation", strategy);
    r.threshold = options.normalisationTolerance;
    CellIntegrals cells = IntegrateOverCells(strategy.pdf, options.grid, options.integration);
    r.statistic = cells.total;
    r.message = Format("integral %.9f over %.0f cells (%.3g pdf evaluations)", cells.total,
                       options.grid.CellCount(), static_cast<double>(cells.evaluations));
    if (cells.exhaustedCells > 0) {
        r.message += Format("; %.0f cells hit the quadrature budget", cells.exhaustedCells);
        return r;
    }
    bool low = options.mayReject ? !(cells.total > 0)
                                 : !(cells.total >= 1 - options.normalisationTolerance);
    bool high = !(cells.total <= 1 + options.normalisationTolerance);
    r.passed = !low && !high;
    if (options.mayReject)
        r.message += " (sampling may reject: integral <= 1 required)";
    return r;
}

CheckResult CheckSamplePDF(const DirectionStrategy& strategy,
                           const DirectionCheckOptions& options) {
    CheckResult r = Start("sample pdf", strategy);
    r.threshold = options.samplePdfTolerance;
    PCG32 rng(options.seed + 1);
    double worst = 0;
    int bad = 0, beyondTolerance = 0, exceeding = 0;
    for (int i = 0; i < 100'000; ++i) {
        Vec2d u = rng.Next2D();
        std::optional<DirectionSample> s = strategy.sample(u);
        if (!s)
            continue;
        double at = strategy.pdf(s->x);
        // A returned sample of density 0 or NaN turns the estimator's f / pdf into NaN
        // (pbrt-v4#316): such a sample must be rejected instead.
        if (!(s->pdf > 0) || !std::isfinite(s->pdf) || !std::isfinite(at)) {
            if (bad++ == 0)
                r.message = Format("u = (%.17g, %.17g): sampled pdf %.6g, pdf(x) %.6g; ", u.x, u.y,
                                   s->pdf, at);
            continue;
        }
        double error = std::abs(s->pdf - at) / s->pdf;
        worst = std::max(worst, error);
        if (error <= options.samplePdfTolerance)
            continue;
        const double allowed =
            options.samplePdfTolerance + options.pointRounding * LogPdfSlope(strategy, s->x, at);
        if (error > allowed && exceeding++ == 0 && bad == 0)
            r.message = Format("u = (%.17g, %.17g): sampled %.17g, pdf(x) %.17g, allowed %.3g "
                               "with the rounding of x; ",
                               u.x, u.y, s->pdf, at, allowed);
        beyondTolerance += 1;
    }
    r.statistic = worst;
    r.message += Format("worst relative difference %.3g, %.0f samples beyond the tolerance "
                        "(%.0f beyond the rounding of x too), %.0f of invalid density",
                        worst, beyondTolerance, exceeding, bad);
    r.passed = bad == 0 && exceeding == 0;
    return r;
}

CheckResult CheckInverse(const DirectionStrategy& strategy, const DirectionCheckOptions& options) {
    CheckResult r = Start("inverse", strategy);
    r.threshold = options.inverseTolerance;
    if (!strategy.invert) {
        r.passed = true;
        r.message = "no inverse to check";
        return r;
    }
    std::vector<Vec2d> us;
    constexpr int res = 100;
    for (int i = 0; i < res; ++i)
        for (int j = 0; j < res; ++j)
            us.push_back({kFaceMargin + (1 - 2 * kFaceMargin) * i / (res - 1),
                          kFaceMargin + (1 - 2 * kFaceMargin) * j / (res - 1)});
    PCG32 rng(options.seed + 2);
    for (int i = 0; i < 10'000; ++i) {
        Vec2d v = rng.Next2D();
        us.push_back(
            {kFaceMargin + (1 - 2 * kFaceMargin) * v.x, kFaceMargin + (1 - 2 * kFaceMargin) * v.y});
    }
    double worst = 0;
    int checked = 0, badPreimages = 0, beyondTolerance = 0, exceeding = 0;
    for (Vec2d u : us) {
        std::optional<DirectionSample> s = strategy.sample(u);
        if (!s)
            continue;
        ++checked;
        Vec2d pre[kMaxPreimages];
        int k = strategy.invert(s->x, pre);
        if (k < 0 || k > kMaxPreimages) {
            r.message = Format("invert returned %.0f preimages (capacity %.0f)", k, kMaxPreimages);
            return r;
        }
        double best = INFINITY;
        for (int i = 0; i < k; ++i) {
            best = std::min(best, std::max(std::abs(pre[i].x - u.x), std::abs(pre[i].y - u.y)));
            if (!(pre[i].x >= 0 && pre[i].x <= 1 && pre[i].y >= 0 && pre[i].y <= 1))
                continue; // outside the unit square: not a preimage the sampler can produce
            std::optional<DirectionSample> back = strategy.sample(pre[i]);
            if (!back || Length(back->x - s->x) > kPreimageTolerance)
                ++badPreimages;
        }
        worst = std::max(worst, best);
        if (best <= options.inverseTolerance)
            continue;
        beyondTolerance += 1;
        const double allowed = options.inverseTolerance
                               + options.pointRounding / LeastSingularValue(strategy, u, s->x);
        if (best > allowed && exceeding++ == 0)
            r.message = Format("u = (%.17g, %.17g), %.0f preimages: |u' - u| %.3g, allowed %.3g "
                               "with the rounding of x; ",
                               u.x, u.y, k, best, allowed);
    }
    r.statistic = worst;
    r.message += Format("worst |u' - u| %.3g over %.0f samples, %.0f beyond the tolerance (%.0f "
                        "beyond the rounding of x too), %.0f preimages not mapping back",
                        worst, checked, beyondTolerance, exceeding, badPreimages);
    r.passed = checked > 0 && exceeding == 0 && badPreimages == 0;
    return r;
}

CheckResult CheckSupport(const DirectionStrategy& strategy, const DirectionCheckOptions& options) {
    CheckResult r = Start("support", strategy);
    r.threshold = 0;
    int outside = 0, violations = 0;
    std::vector<Vec3d> points = CoveringDirections();
    for (Vec3d x : points) {
        double p = strategy.pdf(x);
        bool out = options.inSupport && !options.inSupport(x);
        outside += out ? 1 : 0;
        if (!(p >= 0) || !std::isfinite(p) || (out && p != 0)) {
            if (violations++ == 0)
                r.message = Format("pdf(%.17g, %.17g, %.17g) = %.6g; ", x.x, x.y, x.z, p);
        }
    }
    r.statistic = violations;
    r.message += Format("%.0f of %.0f directions violate (pdf < 0, non-finite, or != 0 outside the "
                        "support); %.0f lie outside the support",
                        violations, static_cast<double>(points.size()), outside);
    r.passed = violations == 0;
    return r;
}

CheckResult CheckFinite(const DirectionStrategy& strategy, const DirectionCheckOptions&) {
    CheckResult r = Start("finite", strategy);
    r.threshold = 0;
    int failures = 0;
    auto fail = [&](const std::string& what) {
        if (failures++ == 0)
            r.message = what + "; ";
    };
    // The corners and near-corners of the unit square, where logarithms, divisions and square
    // roots of the maps meet 0 and 1 (u = 1 lies outside [0, 1) but generated code sees it from
    // float rounding).
    const double edges[] = {0, 1e-12, 1 - 1e-7, 1};
    for (double a : edges)
        for (double b : edges) {
            std::optional<DirectionSample> s = strategy.sample({a, b});
            if (!s)
                continue;
            double at = strategy.pdf(s->x);
            if (!IsFinite(s->x) || !std::isfinite(s->pdf) || !(s->pdf >= 0) || !std::isfinite(at))
                fail(Format("sample(%.17g, %.17g): pdf %g, pdf(x) %g", a, b, s->pdf, at));
            if (strategy.invert && IsFinite(s->x)) {
                Vec2d pre[kMaxPreimages];
                int k = strategy.invert(s->x, pre);
                for (int i = 0; i < std::clamp(k, 0, kMaxPreimages); ++i)
                    if (!IsFinite(pre[i]))
                        fail(Format("invert(sample(%.17g, %.17g)) is not finite", a, b));
            }
        }
    // Grazing and polar directions, above and below the horizon.
    for (double z : {1e-6, 1.0, 0.0, -1e-6, -1.0})
        for (int k = 0; k < 8; ++k) {
            Vec3d x = SphericalDirection(2 * std::numbers::pi * k / 8, z);
            double p = strategy.pdf(x);
            if (!std::isfinite(p) || !(p >= 0))
                fail(Format("pdf at cos theta %g, phi %g pi: %g", z, k / 4.0, p));
        }
    r.statistic = failures;
    r.message += Format("%.0f non-finite or negative values", failures);
    r.passed = failures == 0;
    return r;
}

CheckResult CheckPdfOnSupport(const DirectionStrategy& strategy,
                              const DirectionCheckOptions& options) {
    return detail::CompareOnSupport(strategy, options.samplePdfTolerance, options.seed + 6,
                                    [](const DirectionSample& s) { return s.x; });
}

CheckResult CheckClosedForm(const DirectionStrategy& strategy,
                            const std::function<double(Vec3d)>& closedForm,
                            const DirectionCheckOptions& options, double tolerance) {
    CheckResult r = Start("closed form", strategy);
    r.threshold = tolerance;
    PCG32 rng(options.seed + 3);
    std::vector<Vec3d> points;
    // Uniform points test the whole sphere; samples test the lobe, where sharp densities live.
    for (int i = 0; i < 10'000; ++i)
        points.push_back(UniformSphere(rng.Next2D()));
    for (int i = 0; i < 10'000; ++i)
        if (std::optional<DirectionSample> s = strategy.sample(rng.Next2D()))
            points.push_back(s->x);
    double worst = 0;
    for (Vec3d x : points) {
        // A closed form is a function on the sphere: a sample rounded off it (|x| = 1 within
        // 1e-7) stands for x / |x|, where the closed form is taken.
        double p = strategy.pdf(x), c = closedForm(Normalize(x));
        double error = std::abs(p - c) / std::max(std::abs(c), kNegligibleDensity);
        if (std::abs(p - c) <= kNegligibleDensity * tolerance)
            error = 0;
        if (std::isnan(error))
            error = INFINITY;
        if (error <= worst)
            continue;
        worst = error;
        if (worst > tolerance)
            r.message = Format("worst at (%.17g, %.17g, %.17g): ", x.x, x.y, x.z)
                        + Format("pdf %.17g, closed form %.17g; ", p, c);
    }
    r.statistic = worst;
    r.message += Format("worst relative error %.3g at %.0f points", worst,
                        static_cast<double>(points.size()));
    r.passed = worst <= tolerance;
    return r;
}

std::vector<CheckResult> RunDirectionChecks(const DirectionStrategy& strategy,
                                            const DirectionCheckOptions& options) {
    std::vector<CheckResult> results = {
        ChiSquareTest(strategy, options),  CheckNormalization(strategy, options),
        CheckSamplePDF(strategy, options), CheckInverse(strategy, options),
        CheckSupport(strategy, options),   CheckFinite(strategy, options)};
    if (strategy.pdfOnSupport)
        results.push_back(CheckPdfOnSupport(strategy, options));
    return results;
}

} // namespace aether::stats
