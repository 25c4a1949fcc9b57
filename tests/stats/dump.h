// On a failed chi-square test, the pdf, histogram and difference images (Mitsuba's chi2.py
// practice), written as PFM to $AETHER_STATS_DUMP when that is set.
#pragma once

#include <string>
#include <vector>

namespace aether::stats {

// observed and expected hold width x height cells row by row (extra trailing cells ignored).
void DumpHistogram(const std::string& name, int width, int height,
                   const std::vector<double>& observed, const std::vector<double>& expected);

} // namespace aether::stats
