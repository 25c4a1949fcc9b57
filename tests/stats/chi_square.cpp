#include "chi_square.h"

#include "incomplete_gamma.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace aether::stats {

double SidakAlpha(double alpha, int tests) {
    // -expm1(log1p(-alpha) / n) keeps precision where alpha / n is tiny.
    return -std::expm1(std::log1p(-alpha) / tests);
}

double DefaultSignificance() {
    return SidakAlpha(kFamilyAlpha, kChiSquareTestsInBinary);
}

PearsonResult PearsonChiSquare(const std::vector<double>& observed,
                               const std::vector<double>& expected) {
    PearsonResult result;
    std::vector<size_t> order(expected.size());
    std::iota(order.begin(), order.end(), size_t{0});
    std::sort(order.begin(), order.end(),
              [&](size_t a, size_t b) { return expected[a] < expected[b]; });

    int terms = 0;
    double pooledObserved = 0, pooledExpected = 0;
    for (size_t i : order) {
        double o = observed[i], e = expected[i];
        if (e <= 0) {
            if (o > 0) {
                result.failure = std::to_string(static_cast<long long>(o))
                                 + " samples in a cell of expected count 0 (cell "
                                 + std::to_string(i) + ")";
                return result;
            }
            continue;
        }
        // In ascending order: small cells fill the pool; the first cell after it is merged into
        // the pool if the pool is still below the minimum.
        if (e < kMinExpectedCount || (pooledExpected > 0 && pooledExpected < kMinExpectedCount)) {
            pooledObserved += o;
            pooledExpected += e;
            ++result.pooledCells;
            continue;
        }
        result.statistic += (o - e) * (o - e) / e;
        ++terms;
        ++result.keptCells;
    }
    if (pooledExpected > 0) {
        result.statistic +=
            (pooledObserved - pooledExpected) * (pooledObserved - pooledExpected) / pooledExpected;
        ++terms;
    }
    result.dof = terms - 1;
    if (result.dof < 1) {
        // One term: the total is fixed, nothing is tested beyond it.
        result.pValue = 1;
        return result;
    }
    result.pValue = ChiSquarePValue(result.statistic, result.dof);
    return result;
}

} // namespace aether::stats
