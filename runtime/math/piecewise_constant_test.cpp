#include "math/piecewise_constant.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

using namespace aether::kernel;

namespace {

// Weights with zero cells at both ends and inside, so that skipping them is exercised.
const std::vector<double> kWeights1D = {0, 2, 0.5, 0, 0, 3, 1, 0.25, 0, 4, 1.5, 0};

// 5 x 4, row-major (v rows of u), with an all-zero row and zero cells in the others.
constexpr int kNu = 5, kNv = 4;
const std::vector<double> kWeights2D = {1, 0, 2, 0.5, 3,    //
                                        0, 0, 0, 0,   0,    //
                                        3, 1, 0, 2,   0.25, //
                                        0, 4, 1, 0,   2};

template <class T>
std::vector<T> As(const std::vector<double>& w) {
    return std::vector<T>(w.begin(), w.end());
}

// Uniform in [0, 1) on the finest grid the type holds there, 1 excluded.
template <class T>
T Uniform(std::mt19937_64& rng) {
    if constexpr (sizeof(T) == sizeof(float)) {
        return static_cast<T>(rng() >> 40) * T(0x1p-24);
    } else {
        return static_cast<T>(rng() >> 11) * T(0x1p-53);
    }
}

// The Invert round trip loses about one ulp of x times n times the density.
template <class T>
constexpr T kInvertTolerance = sizeof(T) == sizeof(float) ? T(1e-5) : T(1e-12);

template <class T>
int CellOf(T x, int n) {
    return std::min(static_cast<int>(x * T(n)), n - 1);
}

// Pearson's statistic over the cells of positive weight; cells of zero weight are checked
// separately to be empty.
double ChiSquare(const std::vector<long>& counts, const std::vector<double>& weights, long total) {
    double sum = 0;
    for (double w : weights) {
        sum += w;
    }
    double chi2 = 0;
    for (std::size_t i = 0; i < weights.size(); ++i) {
        if (weights[i] > 0) {
            const double expected = static_cast<double>(total) * weights[i] / sum;
            const double d = static_cast<double>(counts[i]) - expected;
            chi2 += d * d / expected;
        }
    }
    return chi2;
}

int PositiveCount(const std::vector<double>& w) {
    int k = 0;
    for (double x : w) {
        k += x > 0;
    }
    return k;
}

// The samples come from a fixed seed, so each histogram test is deterministic. Its bound is the
// 1 - 1e-6 quantile of the chi-square distribution with (positive cells - 1) degrees of
// freedom: a correct sampler exceeds it for about one seed in a million, while a cell whose
// probability is off by 3% and that expects 1e5 of the 1e6 samples alone adds about 90.
constexpr double kChi2Bound6Dof = 38.26;  // 7 positive cells in kWeights1D
constexpr double kChi2Bound10Dof = 46.86; // 11 positive cells in kWeights2D
constexpr long kHistogramSamples = 1'000'000;

} // namespace

TEMPLATE_TEST_CASE("piecewise-constant 1D density integrates to one and follows the weights",
                   "[math]", float, double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d(As<T>(kWeights1D));
    const int n = d.size();
    REQUIRE(n == static_cast<int>(kWeights1D.size()));
    double sum = 0, mean = 0;
    for (double w : kWeights1D) {
        sum += w;
    }
    mean = sum / n;
    CHECK(d.Integral() == Approx(mean).epsilon(1e-6));
    double integral = 0, pmfSum = 0;
    for (int i = 0; i < n; ++i) {
        const T center = (T(i) + T(0.5)) / T(n);
        integral += static_cast<double>(d.PDF(center)) / n;
        pmfSum += static_cast<double>(d.DiscretePMF(i));
        CHECK(d.PDF(center) == Approx(kWeights1D[i] / mean).epsilon(1e-6));
        CHECK(d.DiscretePMF(i) == Approx(kWeights1D[i] / sum).epsilon(1e-6));
        if (kWeights1D[i] == 0) {
            CHECK(d.PDF(center) == 0);
            CHECK(d.DiscretePMF(i) == 0);
        }
    }
    CHECK(integral == Approx(1.0).epsilon(1e-6));
    CHECK(pmfSum == Approx(1.0).epsilon(1e-6));
    CHECK(d.PDF(T(-0.01)) == 0);
    CHECK(d.PDF(T(1.01)) == 0);
    CHECK(d.PDF(std::numeric_limits<T>::quiet_NaN()) == 0);
    CHECK(d.PDF(T(1)) == d.PDF(T(1) - T(0.5) / T(n)));
    CHECK(d.DiscretePMF(-1) == 0);
    CHECK(d.DiscretePMF(n) == 0);
}

TEMPLATE_TEST_CASE("piecewise-constant 1D samples report their density and invert", "[math]", float,
                   double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d(As<T>(kWeights1D));
    const int n = d.size();
    std::mt19937_64 rng(0x5eed1d);
    int inverted = 0;
    for (int k = 0; k < 100'000; ++k) {
        const T u = Uniform<T>(rng);
        T pdf = -1;
        int offset = -1;
        const T x = d.Sample(u, &pdf, &offset);
        REQUIRE(x >= 0);
        REQUIRE(x < 1);
        REQUIRE(offset == CellOf(x, n));
        REQUIRE(kWeights1D[static_cast<std::size_t>(offset)] > 0);
        REQUIRE(pdf > 0);
        REQUIRE(pdf == d.PDF(x));

        T pmf = -1, uRemapped = -1;
        REQUIRE(d.SampleDiscrete(u, &pmf, &uRemapped) == offset);
        REQUIRE(pmf == d.DiscretePMF(offset));
        REQUIRE(uRemapped >= 0);
        REQUIRE(uRemapped < 1);

        // Next to a cell edge the sample may have been nudged into its cell by an ulp.
        const T edgeDistance = std::abs(x * T(n) - std::round(x * T(n)));
        if (edgeDistance > T(1e-3)) {
            REQUIRE(std::abs(d.Invert(x) - u) <= kInvertTolerance<T>);
            ++inverted;
        }
    }
    CHECK(inverted > 99'000);
    CHECK(d.Invert(T(0)) == 0);
    CHECK(d.Invert(T(1)) == 1);
    CHECK(d.Invert(T(-0.5)) == 0);
    CHECK(d.Invert(T(1.5)) == 1);
}

TEMPLATE_TEST_CASE("piecewise-constant 1D samples next to CDF breakpoints stay in positive cells",
                   "[math]", float, double) {
    using T = TestType;
    // Many cells, with zero-weight cells after positive ones, so that rounding at the end of a
    // positive cell's CDF interval would land on a cell the sample must not reach.
    std::vector<T> w;
    for (int i = 0; i < 997; ++i) {
        w.push_back(i % 3 == 1 ? T(0) : T(1) + T(i % 7) / T(3));
    }
    const PiecewiseConstant1D<T> d(w);
    const int n = d.size();
    for (int i = 0; i <= n; ++i) {
        T u = d.Invert(T(i) / T(n));
        for (int s = 0; s < 3; ++s) {
            u = std::nextafter(u, T(0));
        }
        for (int s = 0; s < 7; ++s, u = std::nextafter(u, T(2))) {
            T pdf = 0;
            int offset = -1;
            const T x = d.Sample(u, &pdf, &offset);
            REQUIRE(x >= 0);
            REQUIRE(x < 1);
            REQUIRE(offset == CellOf(x, n));
            REQUIRE(w[static_cast<std::size_t>(offset)] > 0);
            REQUIRE(pdf == d.PDF(x));
            T uRemapped = -1;
            REQUIRE(w[static_cast<std::size_t>(d.SampleDiscrete(u, nullptr, &uRemapped))] > 0);
            REQUIRE(uRemapped < 1);
        }
    }
}

TEMPLATE_TEST_CASE("piecewise-constant 1D histogram matches the weights", "[math]", float, double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d(As<T>(kWeights1D));
    const int n = d.size();
    std::mt19937_64 rng(20240611);
    std::vector<long> continuous(kWeights1D.size()), discrete(kWeights1D.size());
    for (long k = 0; k < kHistogramSamples; ++k) {
        const T u = Uniform<T>(rng);
        ++continuous[static_cast<std::size_t>(CellOf(d.Sample(u), n))];
        ++discrete[static_cast<std::size_t>(d.SampleDiscrete(u))];
    }
    for (std::size_t i = 0; i < kWeights1D.size(); ++i) {
        if (kWeights1D[i] == 0) {
            CHECK(continuous[i] == 0);
            CHECK(discrete[i] == 0);
        }
    }
    REQUIRE(PositiveCount(kWeights1D) == 7);
    CHECK(ChiSquare(continuous, kWeights1D, kHistogramSamples) < kChi2Bound6Dof);
    CHECK(ChiSquare(discrete, kWeights1D, kHistogramSamples) < kChi2Bound6Dof);
    // The statistic does tell distributions apart: against equal weights on the same cells the
    // same histogram fails.
    std::vector<double> flat(kWeights1D.size());
    for (std::size_t i = 0; i < flat.size(); ++i) {
        flat[i] = kWeights1D[i] > 0 ? 1 : 0;
    }
    CHECK(ChiSquare(continuous, flat, kHistogramSamples) > kChi2Bound6Dof);
}

TEMPLATE_TEST_CASE("piecewise-constant 1D samples of u = 0, 1 - ulp, 1 and invalid u stay below 1 "
                   "in positive cells",
                   "[math]", float, double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d(As<T>(kWeights1D));
    const int n = d.size();
    const T below1 = std::nextafter(T(1), T(0));
    // The first and last positive cells of kWeights1D.
    const int first = 1, last = 10;
    T pdf = 0;
    int offset = -1;
    T x = d.Sample(T(0), &pdf, &offset);
    CHECK(offset == first);
    CHECK(CellOf(x, n) == first);
    CHECK(x == Approx(T(first) / T(n)).margin(1e-6));
    CHECK(pdf == d.PDF(x));
    x = d.Sample(below1, &pdf, &offset);
    CHECK(offset == last);
    CHECK(x < T(last + 1) / T(n));
    CHECK(CellOf(x, n) == last);
    CHECK(pdf == d.PDF(x));
    for (T u : {T(1), T(2), std::numeric_limits<T>::infinity()}) {
        CHECK(d.Sample(u) == d.Sample(below1));
        CHECK(d.SampleDiscrete(u) == last);
    }
    for (T u :
         {T(-0.5), -std::numeric_limits<T>::infinity(), std::numeric_limits<T>::quiet_NaN()}) {
        CHECK(d.Sample(u) == d.Sample(T(0)));
        CHECK(d.SampleDiscrete(u) == first);
    }
    // With weight in the last cell the largest u must still give a value below 1.
    const PiecewiseConstant1D<T> tail{T(1), T(0), T(1e-3)};
    x = tail.Sample(below1, &pdf, &offset);
    CHECK(offset == 2);
    CHECK(x < 1);
    CHECK(pdf == tail.PDF(x));
    CHECK(pdf > 0);
}

TEMPLATE_TEST_CASE("piecewise-constant 1D all-zero table is uniform", "[math]", float, double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d(std::vector<T>(4, T(0)));
    CHECK(d.Integral() == 0);
    for (int i = 0; i < 4; ++i) {
        CHECK(d.DiscretePMF(i) == T(0.25));
    }
    std::mt19937_64 rng(7);
    for (int k = 0; k < 1000; ++k) {
        const T u = Uniform<T>(rng);
        T pdf = 0;
        const T x = d.Sample(u, &pdf);
        CHECK(x == Approx(u).margin(1e-6));
        CHECK(pdf == 1);
        CHECK(d.PDF(x) == 1);
        CHECK(d.SampleDiscrete(u) == CellOf(x, 4));
    }
    const PiecewiseConstant1D<T> fallback;
    CHECK(fallback.size() == 1);
    CHECK(fallback.Sample(T(0.25)) == T(0.25));
    CHECK(fallback.PDF(T(0.25)) == 1);
}

TEMPLATE_TEST_CASE("piecewise-constant 1D single cell is the identity", "[math]", float, double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d{T(5)};
    CHECK(d.size() == 1);
    CHECK(d.Integral() == 5);
    for (T u : {T(0), T(0.3), T(0.75), std::nextafter(T(1), T(0))}) {
        T pdf = 0, pmf = 0, uRemapped = 0;
        int offset = -1;
        CHECK(d.Sample(u, &pdf, &offset) == u);
        CHECK(pdf == 1);
        CHECK(offset == 0);
        CHECK(d.Invert(u) == u);
        CHECK(d.SampleDiscrete(u, &pmf, &uRemapped) == 0);
        CHECK(pmf == 1);
        CHECK(uRemapped == u);
    }
    CHECK(d.PDF(T(1)) == 1);
    CHECK(d.PDF(T(1.5)) == 0);
}

TEMPLATE_TEST_CASE("piecewise-constant 1D treats negative and NaN weights as zero and rejects "
                   "unusable tables",
                   "[math]", float, double) {
    using T = TestType;
    const PiecewiseConstant1D<T> d{T(1), T(-2), std::numeric_limits<T>::quiet_NaN(), T(1)};
    CHECK(d.Integral() == T(0.5));
    CHECK(d.DiscretePMF(0) == T(0.5));
    CHECK(d.DiscretePMF(1) == 0);
    CHECK(d.DiscretePMF(2) == 0);
    CHECK(d.PDF(T(0.3)) == 0);
    CHECK(d.PDF(T(0.6)) == 0);
    CHECK(d.PDF(T(0.9)) == 2);
    CHECK_THROWS_AS(PiecewiseConstant1D<T>(std::vector<T>{}), std::invalid_argument);
    CHECK_THROWS_AS((PiecewiseConstant1D<T>{T(1), std::numeric_limits<T>::infinity()}),
                    std::invalid_argument);
    const std::vector<T> six(6, T(1));
    CHECK_THROWS_AS(PiecewiseConstant2D<T>(six, 4, 2), std::invalid_argument);
    CHECK_THROWS_AS(PiecewiseConstant2D<T>(six, 0, 6), std::invalid_argument);
    CHECK_NOTHROW(PiecewiseConstant2D<T>(six, 3, 2));
}

TEMPLATE_TEST_CASE("piecewise-constant 2D density integrates to one and follows the weights",
                   "[math]", float, double) {
    using T = TestType;
    using Vec2 = typename Types<T>::Vec2;
    const PiecewiseConstant2D<T> d(As<T>(kWeights2D), kNu, kNv);
    REQUIRE(d.ResolutionU() == kNu);
    REQUIRE(d.ResolutionV() == kNv);
    double sum = 0;
    for (double w : kWeights2D) {
        sum += w;
    }
    const double mean = sum / (kNu * kNv);
    CHECK(d.Integral() == Approx(mean).epsilon(1e-6));
    double integral = 0;
    for (int v = 0; v < kNv; ++v) {
        for (int u = 0; u < kNu; ++u) {
            const Vec2 center{(T(u) + T(0.5)) / T(kNu), (T(v) + T(0.5)) / T(kNv)};
            const double w = kWeights2D[static_cast<std::size_t>(v * kNu + u)];
            integral += static_cast<double>(d.PDF(center)) / (kNu * kNv);
            CHECK(d.PDF(center) == Approx(w / mean).epsilon(1e-6));
            if (w == 0) {
                CHECK(d.PDF(center) == 0);
            }
        }
    }
    CHECK(integral == Approx(1.0).epsilon(1e-6));
    CHECK(d.PDF(Vec2{T(-0.1), T(0.5)}) == 0);
    CHECK(d.PDF(Vec2{T(0.5), T(1.1)}) == 0);
    CHECK(d.PDF(Vec2{T(1), T(1)}) == d.PDF(Vec2{T(0.99), T(0.99)}));
}

TEMPLATE_TEST_CASE("piecewise-constant 2D samples report their density and invert", "[math]", float,
                   double) {
    using T = TestType;
    using Vec2 = typename Types<T>::Vec2;
    const PiecewiseConstant2D<T> d(As<T>(kWeights2D), kNu, kNv);
    std::mt19937_64 rng(0x5eed2d);
    int inverted = 0;
    for (int k = 0; k < 100'000; ++k) {
        const Vec2 u{Uniform<T>(rng), Uniform<T>(rng)};
        T pdf = -1;
        const Vec2 p = d.Sample(u, &pdf);
        REQUIRE(p.x >= 0);
        REQUIRE(p.x < 1);
        REQUIRE(p.y >= 0);
        REQUIRE(p.y < 1);
        const auto cell = static_cast<std::size_t>(CellOf(p.y, kNv) * kNu + CellOf(p.x, kNu));
        REQUIRE(kWeights2D[cell] > 0);
        REQUIRE(pdf > 0);
        REQUIRE(pdf == d.PDF(p));
        const T edgeX = std::abs(p.x * T(kNu) - std::round(p.x * T(kNu)));
        const T edgeY = std::abs(p.y * T(kNv) - std::round(p.y * T(kNv)));
        if (edgeX > T(1e-3) && edgeY > T(1e-3)) {
            const Vec2 back = d.Invert(p);
            REQUIRE(std::abs(back.x - u.x) <= kInvertTolerance<T>);
            REQUIRE(std::abs(back.y - u.y) <= kInvertTolerance<T>);
            ++inverted;
        }
    }
    CHECK(inverted > 99'000);
    const T below1 = std::nextafter(T(1), T(0));
    for (const Vec2 u : {Vec2{T(0), T(0)}, Vec2{below1, below1}, Vec2{T(0), below1},
                         Vec2{below1, T(0)}, Vec2{T(1), T(1)}}) {
        T pdf = 0;
        const Vec2 p = d.Sample(u, &pdf);
        CHECK(p.x >= 0);
        CHECK(p.x < 1);
        CHECK(p.y >= 0);
        CHECK(p.y < 1);
        CHECK(pdf > 0);
        CHECK(pdf == d.PDF(p));
    }
}

TEMPLATE_TEST_CASE("piecewise-constant 2D histogram matches the weights", "[math]", float, double) {
    using T = TestType;
    using Vec2 = typename Types<T>::Vec2;
    const PiecewiseConstant2D<T> d(As<T>(kWeights2D), kNu, kNv);
    std::mt19937_64 rng(19700101);
    std::vector<long> counts(kWeights2D.size());
    for (long k = 0; k < kHistogramSamples; ++k) {
        const Vec2 p = d.Sample(Vec2{Uniform<T>(rng), Uniform<T>(rng)});
        ++counts[static_cast<std::size_t>(CellOf(p.y, kNv) * kNu + CellOf(p.x, kNu))];
    }
    for (std::size_t i = 0; i < kWeights2D.size(); ++i) {
        if (kWeights2D[i] == 0) {
            CHECK(counts[i] == 0);
        }
    }
    REQUIRE(PositiveCount(kWeights2D) == 11);
    CHECK(ChiSquare(counts, kWeights2D, kHistogramSamples) < kChi2Bound10Dof);
    std::vector<double> flat(kWeights2D.size());
    for (std::size_t i = 0; i < flat.size(); ++i) {
        flat[i] = kWeights2D[i] > 0 ? 1 : 0;
    }
    CHECK(ChiSquare(counts, flat, kHistogramSamples) > kChi2Bound10Dof);
}

TEMPLATE_TEST_CASE("piecewise-constant 2D all-zero and single-cell tables are uniform", "[math]",
                   float, double) {
    using T = TestType;
    using Vec2 = typename Types<T>::Vec2;
    const PiecewiseConstant2D<T> zero(std::vector<T>(6, T(0)), 3, 2);
    const PiecewiseConstant2D<T> single(std::vector<T>{T(2)}, 1, 1);
    CHECK(zero.Integral() == 0);
    CHECK(single.Integral() == 2);
    std::mt19937_64 rng(11);
    for (int k = 0; k < 1000; ++k) {
        const Vec2 u{Uniform<T>(rng), Uniform<T>(rng)};
        T pdf = 0;
        Vec2 p = zero.Sample(u, &pdf);
        CHECK(p.x == Approx(u.x).margin(1e-6));
        CHECK(p.y == Approx(u.y).margin(1e-6));
        CHECK(pdf == 1);
        CHECK(zero.PDF(p) == 1);
        p = single.Sample(u, &pdf);
        CHECK(p.x == u.x);
        CHECK(p.y == u.y);
        CHECK(pdf == 1);
        CHECK(single.Invert(p).x == u.x);
        CHECK(single.Invert(p).y == u.y);
    }
}
