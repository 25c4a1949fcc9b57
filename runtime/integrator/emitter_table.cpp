#include "integrator/emitter_table.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

namespace {

float TriangleArea(const TriangleMesh& mesh, const Triangle& t) {
    const Vec3f p0 = mesh.positions[t.v0], p1 = mesh.positions[t.v1], p2 = mesh.positions[t.v2];
    return 0.5f * Length(Cross(p1 - p0, p2 - p0));
}

// The radiance an emitter description gives off, as one number for its weight.
float EmittedLuminance(const EmitterDesc& e) {
    const Rgb radiance = e.type == EmitterDesc::Type::Envmap ? Rgb(e.scale) : e.radiance;
    return std::max(radiance.Luminance(), 0.0f);
}

} // namespace

EmitterTable::EmitterTable(
    const SceneDescription& scene, const SceneRaycaster& raycaster,
    const std::vector<std::optional<EnvironmentDistribution>>& environments) {
    constexpr float kPi = std::numbers::pi_v<float>;
    shapeFirstEntry_.assign(scene.shapes.size(), -1);
    std::vector<float> weights;
    for (size_t s = 0; s < scene.shapes.size(); ++s) {
        const int emitter = scene.shapes[s].emitter;
        if (emitter < 0) {
            continue;
        }
        const EmitterDesc& e = scene.emitters[static_cast<size_t>(emitter)];
        const float w = EmittedLuminance(e) * kPi * e.samplingWeight;
        shapeFirstEntry_[s] = static_cast<int>(entries_.size());
        if (const std::optional<Sphere> sphere = raycaster.SphereShape(static_cast<int>(s))) {
            const float area = 4 * kPi * sphere->radius * sphere->radius;
            entries_.push_back({emitter, static_cast<int>(s), 0, area, true});
            weights.push_back(w * area);
            continue;
        }
        const TriangleMesh& mesh = raycaster.Mesh(static_cast<int>(s));
        for (size_t t = 0; t < mesh.triangles.size(); ++t) {
            const float area = TriangleArea(mesh, mesh.triangles[t]);
            entries_.push_back(
                {emitter, static_cast<int>(s), static_cast<uint32_t>(t), area, false});
            weights.push_back(w * area);
        }
    }
    const Bounds3f& bounds = raycaster.Bounds();
    const float radius = bounds.IsEmpty() ? 1.0f : 0.5f * Length(bounds.max - bounds.min);
    for (size_t i = 0; i < scene.emitters.size(); ++i) {
        const EmitterDesc& e = scene.emitters[i];
        if (e.type == EmitterDesc::Type::Point) {
            entries_.push_back({static_cast<int>(i), -1, 0, 0, false, true});
            weights.push_back(std::max(e.intensity.Luminance(), 0.0f) * 4 * kPi * e.samplingWeight);
            continue;
        }
        if (e.type != EmitterDesc::Type::Constant && e.type != EmitterDesc::Type::Envmap) {
            continue;
        }
        environments_.push_back(static_cast<int>(entries_.size()));
        entries_.push_back({static_cast<int>(i), -1, 0, 0, false});
        const float luminance =
            environments[i] ? environments[i]->MeanLuminance() : EmittedLuminance(e);
        weights.push_back(luminance * kPi * kPi * radius * radius * e.samplingWeight);
    }
    if (entries_.empty()) {
        return;
    }
    // An emitter set that gives off nothing is still sampled, uniformly: its contributions
    // are 0, but a density of 0 for every entry would make MIS weights undefined.
    float total = 0;
    for (float w : weights) {
        total += w;
    }
    if (!(total > 0) || !std::isfinite(total)) {
        weights.assign(weights.size(), 1.0f);
    }
    table_.emplace(std::span<const float>(weights));
}

float EmitterTable::ShapePMF(int shape, uint32_t primitive) const {
    if (!table_ || shape < 0 || static_cast<size_t>(shape) >= shapeFirstEntry_.size()) {
        return 0;
    }
    const int first = shapeFirstEntry_[static_cast<size_t>(shape)];
    if (first < 0) {
        return 0;
    }
    const int entry =
        entries_[static_cast<size_t>(first)].sphere ? first : first + static_cast<int>(primitive);
    return table_->DiscretePMF(entry);
}

float EmitterTable::AreaDensity(int shape, uint32_t primitive) const {
    const float pmf = ShapePMF(shape, primitive);
    if (pmf == 0) {
        return 0;
    }
    const int first = shapeFirstEntry_[static_cast<size_t>(shape)];
    const EmissivePrimitive& e = entries_[static_cast<size_t>(
        entries_[static_cast<size_t>(first)].sphere ? first : first + static_cast<int>(primitive))];
    return e.area > 0 ? pmf / e.area : 0.0f;
}

float EmitterTable::EnvironmentPMF(int emitter) const {
    for (int entry : environments_) {
        if (entries_[static_cast<size_t>(entry)].emitter == emitter) {
            return table_->DiscretePMF(entry);
        }
    }
    return 0;
}

} // namespace aether::rt
