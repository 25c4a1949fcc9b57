#include "dump.h"

#include <cctype>
#include <cstdio>
#include <cstdlib>

namespace aether::stats {
namespace {

void WritePFM(const std::string& path, int width, int height, const std::vector<float>& pixels) {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    if (!file)
        return;
    // Negative scale: little-endian; PFM rows run bottom to top, as the grid's cos theta does.
    std::fprintf(file, "Pf\n%d %d\n-1\n", width, height);
    std::fwrite(pixels.data(), sizeof(float), pixels.size(), file);
    std::fclose(file);
}

} // namespace

void DumpHistogram(const std::string& name, int width, int height,
                   const std::vector<double>& observed, const std::vector<double>& expected) {
    const char* directory = std::getenv("AETHER_STATS_DUMP");
    if (!directory || !*directory)
        return;
    std::string base = std::string(directory) + "/";
    for (char c : name)
        base += (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '.') ? c : '_';
    auto n = static_cast<size_t>(width) * static_cast<size_t>(height);
    std::vector<float> pdf(n), histogram(n), difference(n);
    for (size_t i = 0; i < n; ++i) {
        pdf[i] = static_cast<float>(expected[i]);
        histogram[i] = static_cast<float>(observed[i]);
        difference[i] = static_cast<float>(observed[i] - expected[i]);
    }
    WritePFM(base + "-pdf.pfm", width, height, pdf);
    WritePFM(base + "-histogram.pfm", width, height, histogram);
    WritePFM(base + "-difference.pfm", width, height, difference);
}

} // namespace aether::stats
