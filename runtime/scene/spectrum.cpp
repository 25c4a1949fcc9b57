#include "scene/spectrum.h"

#include <algorithm>
#include <cmath>

namespace aether::rt {

namespace {

constexpr double kCieMin = 360.0, kCieMax = 830.0;
constexpr int kSteps = 1000;

// Piecewise Gaussian with different widths left and right of the mean.
double Lobe(double lambda, double mean, double sigmaLeft, double sigmaRight) {
    const double t = (lambda - mean) / (lambda < mean ? sigmaLeft : sigmaRight);
    return std::exp(-0.5 * t * t);
}

// CIE 1931 2-degree colour-matching functions as the multi-lobe fit of Wyman, Sloan and Shirley
// 2013 ("Simple Analytic Approximations to the CIE XYZ Color Matching Functions"), within about
// 1 % of the tabulated curves in integrated colour.
struct Xyz {
    double x, y, z;
};
Xyz Cie1931(double lambda) {
    return {1.056 * Lobe(lambda, 599.8, 37.9, 31.0) + 0.362 * Lobe(lambda, 442.0, 16.0, 26.7)
                - 0.065 * Lobe(lambda, 501.1, 20.4, 26.2),
            0.821 * Lobe(lambda, 568.8, 46.9, 40.5) + 0.286 * Lobe(lambda, 530.9, 16.3, 31.1),
            1.217 * Lobe(lambda, 437.0, 11.8, 36.0) + 0.681 * Lobe(lambda, 459.0, 26.0, 13.8)};
}

double StepWavelength(int i) {
    return kCieMin + (kCieMax - kCieMin) * i / (kSteps - 1);
}

// Sum of y-bar over the integration grid, so that a constant spectrum of 1 integrates to Y = 1.
double YNormalization() {
    double sum = 0;
    for (int i = 0; i < kSteps; ++i) {
        sum += Cie1931(StepWavelength(i)).y;
    }
    return sum;
}

} // namespace

SpectrumToRgbResult SpectrumToRgb(std::span<const float> wavelengths, std::span<const float> values,
                                  bool bounded) {
    static const double yNormalization = YNormalization();
    double x = 0, y = 0, z = 0;
    size_t segment = 0;
    for (int i = 0; i < kSteps; ++i) {
        const double lambda = StepWavelength(i);
        if (lambda < wavelengths.front() || lambda > wavelengths.back()) {
            continue;
        }
        while (segment + 2 < wavelengths.size() && lambda > wavelengths[segment + 1]) {
            ++segment;
        }
        const double l0 = wavelengths[segment], l1 = wavelengths[segment + 1];
        const double t = (lambda - l0) / (l1 - l0);
        const double v = (1 - t) * values[segment] + t * values[segment + 1];
        const Xyz cmf = Cie1931(lambda);
        x += cmf.x * v;
        y += cmf.y * v;
        z += cmf.z * v;
    }
    x /= yNormalization;
    y /= yNormalization;
    z /= yNormalization;
    // XYZ to linear sRGB (D65 white), the matrix Mitsuba uses.
    Rgb rgb(static_cast<float>(3.240479 * x - 1.537150 * y - 0.498535 * z),
            static_cast<float>(-0.969256 * x + 1.875991 * y + 0.041556 * z),
            static_cast<float>(0.055648 * x - 0.204043 * y + 1.057311 * z));
    // Out-of-gamut colours are clamped, to [0, 1] for reflectances and to >= 0 for emission.
    SpectrumToRgbResult result{rgb, false};
    for (int c = 0; c < 3; ++c) {
        const float clamped = bounded ? std::clamp(rgb[c], 0.0f, 1.0f) : std::max(rgb[c], 0.0f);
        result.clamped |= clamped != rgb[c];
        result.rgb[c] = clamped;
    }
    return result;
}

} // namespace aether::rt
