// Pearson's chi-square test of a histogram against expected counts, and the significance level
// each test of the stats binary uses.
#pragma once

#include <string>
#include <vector>

namespace aether::stats {

// Family-wise significance: a correct strategy fails some test of the binary with probability
// at most 1%, as in pbrt-v4's bsdfs_test and Mitsuba's chi2.py.
inline constexpr double kFamilyAlpha = 0.01;

// The number of chi-square tests the correction assumes for the stats binary: an upper bound on
// the 53 it runs (19 closed-form directions, 24 reflection lobes, 2 float, 2 planar, 3 harness,
// 3 negative; count them when adding tests). Over-counting only lowers the false-failure rate
// further, at a little power.
inline constexpr int kChiSquareTestsInBinary = 64;

// Sidak: 1 - (1 - alpha)^(1/n), the per-test level for a family-wise level alpha over n
// independent tests.
double SidakAlpha(double alpha, int tests);

// The per-test level of this binary (~1.57e-4).
double DefaultSignificance();

// Cells with an expected count below this are pooled: below ~5 the chi-square distribution no
// longer approximates Pearson's statistic (Cochran's rule, used by pbrt and Mitsuba).
inline constexpr double kMinExpectedCount = 5;

struct PearsonResult {
    double statistic = 0;
    int dof = 0;
    double pValue = 1;
    int keptCells = 0;   // cells that are their own term
    int pooledCells = 0; // cells merged into pooled terms
    std::string failure; // non-empty: the histogram is impossible under the expectation
};

// Sorts the cells by expectation, pools the small ones (as Mitsuba's chi2.py) and computes the
// statistic with dof = terms - 1. A sample in a cell of zero expectation is a failure outright.
PearsonResult PearsonChiSquare(const std::vector<double>& observed,
                               const std::vector<double>& expected);

} // namespace aether::stats
