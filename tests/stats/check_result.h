// The outcome of one check: every check returns one, so positive tests require it to pass and
// negative tests require it to be rejected, with the statistic in the message either way.
#pragma once

#include <cstdio>
#include <limits>
#include <string>

namespace aether::stats {

struct CheckResult {
    std::string check;    // "chi-square", "normalisation", ...
    std::string strategy; // the strategy's name
    bool passed = false;
    double statistic = std::numeric_limits<double>::quiet_NaN(); // what was compared
    double pValue = std::numeric_limits<double>::quiet_NaN();    // chi-square only
    double threshold = std::numeric_limits<double>::quiet_NaN(); // tolerance or significance
    std::string message;

    std::string Describe() const {
        char numbers[160];
        std::snprintf(numbers, sizeof numbers, "statistic=%.6g p=%.4g threshold=%.4g", statistic,
                      pValue, threshold);
        return "[" + check + "] " + strategy + ": " + (passed ? "pass" : "REJECTED") + " ("
               + numbers + ") " + message;
    }
};

} // namespace aether::stats
