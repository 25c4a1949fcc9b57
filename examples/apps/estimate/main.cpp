// Estimates the projected solid angle of the hemisphere, the integral of cos(theta) over it,
// which is pi, with directions from the generated mixture strategy: the mean of
// cos(theta) / pdf over the samples. Prints the estimate and its relative error.
#include "estimate.h"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

int main() {
    namespace e = aeth::estimate;
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uniform(0, 1);
    constexpr int kSamples = 1'000'000;
    double sum = 0;
    for (int i = 0; i < kSamples; ++i) {
        const e::Vec3 u{uniform(rng), uniform(rng), uniform(rng)};
        const e::DefensiveSample s = e::SampleDefensive(u, 0.8f);
        sum += s.pdf > 0 ? double(s.x.z) / double(s.pdf) : 0;
    }
    const double estimate = sum / kSamples;
    const double error = std::abs(estimate - std::numbers::pi) / std::numbers::pi;
    std::printf("estimate %.5f (pi = %.5f), relative error %.1e\n", estimate, std::numbers::pi,
                error);
    return error < 1e-2 ? 0 : 1;
}
