// The emitters of a scene as one discrete distribution for direct lighting: every triangle of an
// emissive mesh and every emissive sphere is an entry, weighted by the power it emits
// (luminance × area × π × the emitter's sampling_weight); environment emitters are entries
// weighted by the power they would send through the scene's bounding sphere, point lights by
// the power they emit (luminance × 4π). Picking an entry
// is O(log n), the probability of a given one O(1).
#pragma once

#include "integrator/environment_sampling.h"
#include "math/piecewise_constant.h"
#include "raycast/scene_raycaster.h"
#include "scene/scene_description.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace aether::rt {

struct EmissivePrimitive {
    int emitter = -1;       // index into SceneDescription::emitters
    int shape = -1;         // the shape it lies on; -1 for an environment
    uint32_t primitive = 0; // the triangle within the shape's mesh (0 for a sphere)
    float area = 0;         // 0 for an environment
    bool sphere = false;
    bool point = false; // a point light (shape -1)
};

class EmitterTable {
public:
    EmitterTable() = default;
    // `environments` (per emitter) gives the environments' mean radiance.
    EmitterTable(const SceneDescription& scene, const SceneRaycaster& raycaster,
                 const std::vector<std::optional<EnvironmentDistribution>>& environments);

    bool Empty() const { return entries_.empty(); }
    // An entry and its probability, none without emitters. Inline: returned from a call, the
    // optional goes through memory in two narrow stores and one wide load, which stalls.
    std::optional<int> Sample(float u, float* pmf) const {
        if (!table_) {
            return std::nullopt;
        }
        return table_->SampleDiscrete(u, pmf);
    }
    const EmissivePrimitive& Entry(int i) const { return entries_[static_cast<size_t>(i)]; }
    // The probability of picking the entry of triangle `primitive` of `shape` (0 for a shape that
    // does not emit); of the environment emitter `emitter` for Environment().
    float ShapePMF(int shape, uint32_t primitive) const;
    float EnvironmentPMF(int emitter) const;
    // The density, per unit area, of choosing a point uniformly on the entry of the surface
    // (shape, primitive) after choosing the entry: ShapePMF / its area.
    float AreaDensity(int shape, uint32_t primitive) const;
    // The environment emitters' entries.
    const std::vector<int>& Environments() const { return environments_; }

private:
    std::vector<EmissivePrimitive> entries_;
    std::vector<int> shapeFirstEntry_; // per shape: its first entry, -1 when it does not emit
    std::vector<int> environments_;    // entries of environment emitters
    std::optional<kernel::PiecewiseConstant1D<float>> table_;
};

} // namespace aether::rt
