#include "planar_checks.h"

#include "dump.h"
#include "format.h"
#include "on_support_check.h"
#include "rng.h"

#include <algorithm>
#include <cmath>

namespace aether::stats {
namespace {

// As for directions (direction_checks.cpp): round trips keep 1e-3 from the faces of the unit
// square, densities below 1e-12 need no relative precision, preimages map back within 1e-4.
constexpr double kFaceMargin = 1e-3;
constexpr double kNegligibleDensity = 1e-12;
constexpr double kPreimageTolerance = 1e-4;
// Points within this of the region's boundary count as inside (rounding of samples on edges).
constexpr double kBoundaryTolerance = 1e-9;

CheckResult Start(const char* check, const PlanarStrategy& strategy) {
    CheckResult r;
    r.check = check;
    r.strategy = strategy.name;
    return r;
}

struct Grid {
    const PlanarRegion& region;
    int res;
    double dx() const { return (region.x1 - region.x0) / res; }
    double dy() const { return (region.y1 - region.y0) / res; }
    int Cell(Vec2d p) const {
        int i = std::clamp(static_cast<int>((p.x - region.x0) / dx()), 0, res - 1);
        int j = std::clamp(static_cast<int>((p.y - region.y0) / dy()), 0, res - 1);
        return j * res + i;
    }
};

// Cell probabilities: each cell's rectangle clipped to the region, so the integrand stays
// smooth (the region's edge becomes a limit of integration, not a jump).
std::vector<double> IntegrateCells(const PlanarStrategy& strategy, const Grid& grid,
                                   const SimpsonOptions& simpson, int64_t* evaluations) {
    std::vector<double> p(grid.res * grid.res);
    auto f = [&](double x, double y) { return strategy.pdf({x, y}); };
    for (int j = 0; j < grid.res; ++j)
        for (int i = 0; i < grid.res; ++i) {
            double x0 = grid.region.x0 + i * grid.dx(), y0 = grid.region.y0 + j * grid.dy();
            double y1 = y0 + grid.dy();
            auto low = [&](double x) { return std::max(y0, grid.region.yLow(x)); };
            auto high = [&](double x) { return std::min(y1, grid.region.yHigh(x)); };
            QuadratureBudget budget{20'000'000, 0};
            p[j * grid.res + i] =
                AdaptiveSimpson2D(f, x0, x0 + grid.dx(), low, high, simpson, budget);
            *evaluations += budget.evaluations;
        }
    return p;
}

std::vector<Vec2d> RoundTripPoints(uint64_t seed) {
    std::vector<Vec2d> us;
    constexpr int res = 100;
    for (int i = 0; i < res; ++i)
        for (int j = 0; j < res; ++j)
            us.push_back({kFaceMargin + (1 - 2 * kFaceMargin) * i / (res - 1),
                          kFaceMargin + (1 - 2 * kFaceMargin) * j / (res - 1)});
    PCG32 rng(seed);
    for (int i = 0; i < 10'000; ++i) {
        Vec2d v = rng.Next2D();
        us.push_back(
            {kFaceMargin + (1 - 2 * kFaceMargin) * v.x, kFaceMargin + (1 - 2 * kFaceMargin) * v.y});
    }
    return us;
}

} // namespace

bool PlanarRegion::Inside(Vec2d p) const {
    return p.x >= x0 - kBoundaryTolerance && p.x <= x1 + kBoundaryTolerance
           && p.y >= yLow(p.x) - kBoundaryTolerance && p.y <= yHigh(p.x) + kBoundaryTolerance;
}

PlanarRegion UnitDiskRegion() {
    auto h = [](double x) { return std::sqrt(std::max(0.0, (1 - x) * (1 + x))); };
    return {"unit disk", -1, 1, -1, 1, [h](double x) { return -h(x); }, h};
}

PlanarRegion UnitTriangleRegion() {
    return {
        "unit triangle", 0, 1, 0, 1, [](double) { return 0.0; }, [](double x) { return 1 - x; }};
}

PlanarStrategy TriangleInBarycentrics(const AreaStrategy& strategy, Vec3d v0, Vec3d v1, Vec3d v2) {
    Vec3d e1 = v1 - v0, e2 = v2 - v0, normal = Cross(e1, e2);
    double jacobian = Length(normal); // d(area) = |e1 x e2| d b1 d b2
    auto toPoint = [=](Vec2d b) { return v0 + b.x * e1 + b.y * e2; };
    auto toBarycentrics = [=](Vec3d p) {
        Vec3d d = p - v0;
        double n2 = Dot(normal, normal);
        return Vec2d{Dot(Cross(d, e2), normal) / n2, Dot(Cross(e1, d), normal) / n2};
    };
    PlanarStrategy s;
    s.name = strategy.name + " (barycentrics)";
    s.sample = [=](Vec2d u) -> std::optional<PlanarSample> {
        std::optional<AreaSample> a = strategy.sample(u);
        if (!a)
            return std::nullopt;
        return PlanarSample{toBarycentrics(a->p), a->pdf * jacobian};
    };
    s.pdf = [=](Vec2d b) { return strategy.pdf(toPoint(b)) * jacobian; };
    if (strategy.invert)
        s.invert = [=](Vec2d b, Vec2d* u) { return strategy.invert(toPoint(b), u); };
    if (strategy.pdfOnSupport)
        s.pdfOnSupport = [=](Vec2d b) { return strategy.pdfOnSupport(toPoint(b)) * jacobian; };
    return s;
}

PlanarCheckOptions PlanarDoublePrecision(PlanarCheckOptions options) {
    options.samplePdfTolerance = 1e-9;
    options.inverseTolerance = 1e-10;
    return options;
}

CheckResult ChiSquareTest(const PlanarStrategy& strategy, const PlanarRegion& region,
                          const PlanarCheckOptions& options) {
    CheckResult r = Start("chi-square", strategy);
    r.threshold = options.significance;
    Grid grid{region, options.resolution};
    int64_t evaluations = 0;
    std::vector<double> p = IntegrateCells(strategy, grid, options.simpson, &evaluations);
    double total = 0;
    for (double v : p)
        total += v;
    if (!(total <= 1.1)) { // Mitsuba's chi2.py bound, as for directions
        r.statistic = total;
        r.message = Format("the pdf integrates to %.6f > 1.1", total);
        return r;
    }
    auto n = static_cast<double>(options.sampleCount);
    std::vector<double> observed(p.size() + 1, 0.0), expected(p.size() + 1);
    int64_t rejected = 0, outside = 0;
    PCG32 rng(options.seed);
    for (int64_t i = 0; i < options.sampleCount; ++i) {
        std::optional<PlanarSample> s = strategy.sample(rng.Next2D());
        if (!s)
            ++rejected;
        else if (!IsFinite(s->p) || !region.Inside(s->p))
            ++outside;
        else
            observed[grid.Cell(s->p)] += 1;
    }
    if (outside > 0) {
        r.message = Format("%.0f samples outside the ", static_cast<double>(outside)) + region.name;
        return r;
    }
    for (size_t c = 0; c < p.size(); ++c)
        expected[c] = n * p[c];
    expected.back() = n * std::max(0.0, 1 - total);
    observed.back() = static_cast<double>(rejected);
    PearsonResult pearson = PearsonChiSquare(observed, expected);
    r.statistic = pearson.statistic;
    r.pValue = pearson.pValue;
    r.message = Format("dof %.0f, %.0f cells kept, %.0f pooled, mass %.7f", pearson.dof,
                       pearson.keptCells, pearson.pooledCells, total)
                + Format(", %.3g pdf evaluations", static_cast<double>(evaluations));
    if (!pearson.failure.empty())
        r.message = pearson.failure + " (the last cell counts rejections); " + r.message;
    else
        r.passed = pearson.pValue >= options.significance;
    if (!r.passed)
        DumpHistogram(strategy.name, grid.res, grid.res, observed, expected);
    return r;
}

CheckResult CheckNormalization(const PlanarStrategy& strategy, const PlanarRegion& region,
                               const PlanarCheckOptions& options) {
    CheckResult r = Start("normalisation", strategy);
    r.threshold = options.normalisationTolerance;
    int64_t evaluations = 0;
    double total = 0;
    for (double v :
         IntegrateCells(strategy, {region, options.resolution}, options.simpson, &evaluations))
        total += v;
    r.statistic = total;
    r.message = Format("integral %.9f over the ", total) + region.name;
    r.passed = std::abs(total - 1) <= options.normalisationTolerance;
    return r;
}

CheckResult CheckSamplePDF(const PlanarStrategy& strategy, const PlanarCheckOptions& options) {
    CheckResult r = Start("sample pdf", strategy);
    r.threshold = options.samplePdfTolerance;
    PCG32 rng(options.seed + 1);
    double worst = 0;
    int bad = 0;
    for (int i = 0; i < 100'000; ++i) {
        std::optional<PlanarSample> s = strategy.sample(rng.Next2D());
        if (!s)
            continue;
        double at = strategy.pdf(s->p);
        if (!(s->pdf > 0) || !std::isfinite(s->pdf) || !std::isfinite(at)) {
            ++bad; // a sample of density 0 or NaN: see the direction check
            continue;
        }
        worst = std::max(worst, std::abs(s->pdf - at) / s->pdf);
    }
    r.statistic = worst;
    r.message =
        Format("worst relative difference %.3g, %.0f samples of invalid density", worst, bad);
    r.passed = bad == 0 && worst <= options.samplePdfTolerance;
    return r;
}

CheckResult CheckInverse(const PlanarStrategy& strategy, const PlanarCheckOptions& options) {
    CheckResult r = Start("inverse", strategy);
    r.threshold = options.inverseTolerance;
    if (!strategy.invert) {
        r.passed = true;
        r.message = "no inverse to check";
        return r;
    }
    double worst = 0;
    int checked = 0, badPreimages = 0;
    for (Vec2d u : RoundTripPoints(options.seed + 2)) {
        std::optional<PlanarSample> s = strategy.sample(u);
        if (!s)
            continue;
        ++checked;
        Vec2d pre[kMaxPreimages];
        int k = strategy.invert(s->p, pre);
        if (k < 0 || k > kMaxPreimages) {
            r.message = Format("invert returned %.0f preimages", k);
            return r;
        }
        double best = INFINITY;
        for (int i = 0; i < k; ++i) {
            best = std::min(best, std::max(std::abs(pre[i].x - u.x), std::abs(pre[i].y - u.y)));
            if (!(pre[i].x >= 0 && pre[i].x <= 1 && pre[i].y >= 0 && pre[i].y <= 1))
                continue;
            std::optional<PlanarSample> back = strategy.sample(pre[i]);
            Vec2d d = back ? back->p - s->p : Vec2d{INFINITY, 0};
            if (!(std::hypot(d.x, d.y) <= kPreimageTolerance))
                ++badPreimages;
        }
        worst = std::max(worst, best);
    }
    r.statistic = worst;
    r.message = Format("worst |u' - u| %.3g over %.0f samples, %.0f preimages not mapping back",
                       worst, checked, badPreimages);
    r.passed = checked > 0 && worst <= options.inverseTolerance && badPreimages == 0;
    return r;
}

CheckResult CheckSupport(const PlanarStrategy& strategy, const PlanarRegion& region,
                         const PlanarCheckOptions&) {
    CheckResult r = Start("support", strategy);
    r.threshold = 0;
    double wx = region.x1 - region.x0, wy = region.y1 - region.y0;
    int violations = 0, outside = 0;
    constexpr int res = 401; // odd: the grid also hits the region's axes and centre lines
    for (int i = 0; i < res; ++i)
        for (int j = 0; j < res; ++j) {
            Vec2d p{region.x0 - wx / 2 + 2 * wx * i / (res - 1),
                    region.y0 - wy / 2 + 2 * wy * j / (res - 1)};
            double v = strategy.pdf(p);
            bool out = !region.Inside(p);
            outside += out ? 1 : 0;
            if (!(v >= 0) || !std::isfinite(v) || (out && v != 0)) {
                if (violations++ == 0)
                    r.message = Format("pdf(%.17g, %.17g) = %g; ", p.x, p.y, v);
            }
        }
    r.statistic = violations;
    r.message += Format("%.0f violations at %.0f points (%.0f outside the region)", violations,
                        res * res, outside);
    r.passed = violations == 0;
    return r;
}

CheckResult CheckFinite(const PlanarStrategy& strategy, const PlanarCheckOptions&) {
    CheckResult r = Start("finite", strategy);
    r.threshold = 0;
    int failures = 0;
    const double edges[] = {0, 1e-12, 1 - 1e-7, 1}; // as for directions
    for (double a : edges)
        for (double b : edges) {
            std::optional<PlanarSample> s = strategy.sample({a, b});
            if (!s)
                continue;
            bool ok = IsFinite(s->p) && std::isfinite(s->pdf) && s->pdf >= 0
                      && std::isfinite(strategy.pdf(s->p));
            if (ok && strategy.invert) {
                Vec2d pre[kMaxPreimages];
                int k = strategy.invert(s->p, pre);
                for (int i = 0; i < std::clamp(k, 0, kMaxPreimages); ++i)
                    ok = ok && IsFinite(pre[i]);
            }
            if (!ok && failures++ == 0)
                r.message = Format("at u = (%.17g, %.17g); ", a, b);
        }
    r.statistic = failures;
    r.message += Format("%.0f non-finite or negative values", failures);
    r.passed = failures == 0;
    return r;
}

CheckResult CheckClosedForm(const PlanarStrategy& strategy, const PlanarRegion& region,
                            const std::function<double(Vec2d)>& closedForm,
                            const PlanarCheckOptions& options, double tolerance) {
    CheckResult r = Start("closed form", strategy);
    r.threshold = tolerance;
    PCG32 rng(options.seed + 3);
    double worst = 0;
    for (int i = 0; i < 20'000; ++i) {
        Vec2d v = rng.Next2D();
        // Uniform over the bounding box grown by half: inside and outside the region.
        Vec2d p{region.x0 + (region.x1 - region.x0) * (2 * v.x - 0.5),
                region.y0 + (region.y1 - region.y0) * (2 * v.y - 0.5)};
        double a = strategy.pdf(p), c = closedForm(p);
        double error = std::abs(a - c) <= kNegligibleDensity * tolerance
                           ? 0
                           : std::abs(a - c) / std::max(std::abs(c), kNegligibleDensity);
        worst = std::isnan(error) ? INFINITY : std::max(worst, error);
    }
    r.statistic = worst;
    r.message = Format("worst relative error %.3g at 20000 points", worst);
    r.passed = worst <= tolerance;
    return r;
}

CheckResult CheckPdfOnSupport(const PlanarStrategy& strategy, const PlanarCheckOptions& options) {
    return detail::CompareOnSupport(strategy, options.samplePdfTolerance, options.seed + 6,
                                    [](const PlanarSample& s) { return s.p; });
}

std::vector<CheckResult> RunPlanarChecks(const PlanarStrategy& strategy, const PlanarRegion& region,
                                         const PlanarCheckOptions& options) {
    std::vector<CheckResult> results = {
        ChiSquareTest(strategy, region, options), CheckNormalization(strategy, region, options),
        CheckSamplePDF(strategy, options),        CheckInverse(strategy, options),
        CheckSupport(strategy, region, options),  CheckFinite(strategy, options)};
    if (strategy.pdfOnSupport)
        results.push_back(CheckPdfOnSupport(strategy, options));
    return results;
}

} // namespace aether::stats
