// Reconstruction filters for the film, separable as in Mitsuba: box (1 inside its radius) and
// Gaussian (Mitsuba's: standard deviation 0.5 px, truncated at 4 sigma and shifted to reach
// zero there, so that it has no step at its edge).
#pragma once

#include "math/vector.h"

#include <cmath>

namespace aether::rt {

class PixelFilter {
public:
    static PixelFilter Box(float radius = 0.5f) { return {Kind::Box, radius, 0}; }
    static PixelFilter Gaussian(float stddev = 0.5f) {
        return {Kind::Gaussian, 4 * stddev, stddev};
    }

    float Radius() const { return radius_; }

    // The 1D weight at distance x from the pixel centre (0 outside the radius).
    float Evaluate1D(float x) const {
        if (std::abs(x) > radius_) {
            return 0;
        }
        if (kind_ == Kind::Box) {
            return 1;
        }
        const float a = 1 / (2 * stddev_ * stddev_);
        return std::max(0.0f, std::exp(-a * x * x) - std::exp(-a * radius_ * radius_));
    }
    float Evaluate(Vec2f offset) const { return Evaluate1D(offset.x) * Evaluate1D(offset.y); }

private:
    enum class Kind { Box, Gaussian };
    PixelFilter(Kind kind, float radius, float stddev)
        : kind_(kind), radius_(radius), stddev_(stddev) {}

    Kind kind_;
    float radius_;
    float stddev_;
};

} // namespace aether::rt
