// Directions towards an environment emitter, for direct sampling: uniform on the sphere for a
// constant environment; for an environment map, in proportion to its radiance through a
// piecewise-constant table over its bilinear cells (each cell weighted by the brightest of the
// four texels it interpolates, times the largest sin θ in it, so that the density is positive
// wherever the map is), and the Jacobian 1 / (2π² sin θ) of its latitude-longitude mapping.
#pragma once

#include "emitter/emitter.h"
#include "math/piecewise_constant.h"
#include "math/vector.h"

#include <optional>

namespace aether::rt {

class EnvironmentDistribution {
public:
    // `emitter` is a constant or envmap emitter and must outlive the distribution.
    explicit EnvironmentDistribution(const Emitter& emitter);

    // A direction and its density per unit solid angle.
    Vec3f Sample(Vec2f u, float* pdf) const;
    float Pdf(Vec3f dir) const;
    // The radiance's luminance averaged over the sphere of directions.
    float MeanLuminance() const { return meanLuminance_; }

private:
    const EnvmapEmitter* envmap_ = nullptr;
    std::optional<kernel::PiecewiseConstant2D<float>> table_;
    float meanLuminance_ = 0;
};

} // namespace aether::rt
