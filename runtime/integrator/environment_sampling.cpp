#include "integrator/environment_sampling.h"

#include "math/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

namespace aether::rt {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

// The largest sin(π t) over [t0, t1] within [0, 1].
float MaxSin(float t0, float t1) {
    if (t0 <= 0.5f && t1 >= 0.5f) {
        return 1;
    }
    return std::max(std::sin(kPi * t0), std::sin(kPi * t1));
}

} // namespace

EnvironmentDistribution::EnvironmentDistribution(const Emitter& emitter) {
    if (const auto* constant = std::get_if<ConstantEmitter>(&emitter)) {
        meanLuminance_ = std::max(constant->Le({}).Luminance(), 0.0f);
        return;
    }
    envmap_ = std::get_if<EnvmapEmitter>(&emitter);
    if (!envmap_) {
        return;
    }
    const int w = envmap_->Width(), h = envmap_->Height();
    const int rows = h - 1;
    std::vector<float> weights(static_cast<size_t>(w) * static_cast<size_t>(rows));
    double luminance = 0, solidAngle = 0;
    for (int y = 0; y < rows; ++y) {
        const float t0 = static_cast<float>(y) / static_cast<float>(rows);
        const float t1 = static_cast<float>(y + 1) / static_cast<float>(rows);
        const float sinMax = MaxSin(t0, t1);
        const float sinMid = std::sin(kPi * 0.5f * (t0 + t1));
        for (int x = 0; x < w; ++x) {
            const float corners[4] = {
                envmap_->Texel(x, y).Luminance(), envmap_->Texel(x + 1, y).Luminance(),
                envmap_->Texel(x, y + 1).Luminance(), envmap_->Texel(x + 1, y + 1).Luminance()};
            const float brightest = std::max(*std::max_element(corners, corners + 4), 0.0f);
            weights[static_cast<size_t>(y) * static_cast<size_t>(w) + static_cast<size_t>(x)] =
                brightest * sinMax;
            luminance += 0.25 * (corners[0] + corners[1] + corners[2] + corners[3]) * sinMid;
            solidAngle += sinMid;
        }
    }
    meanLuminance_ = solidAngle > 0 ? static_cast<float>(luminance / solidAngle) : 0.0f;
    if (std::any_of(weights.begin(), weights.end(), [](float v) { return v > 0; })) {
        table_.emplace(std::span<const float>(weights), w, rows);
    }
}

Vec3f EnvironmentDistribution::Sample(Vec2f u, float* pdf) const {
    if (!table_) {
        *pdf = 1 / (4 * kPi);
        return SampleUniformSphere(u);
    }
    float tablePdf = 0;
    const Vec2f cell = table_->Sample(u, &tablePdf);
    // Table coordinates start at the first texel column's centre.
    float s = cell.x + 0.5f / static_cast<float>(envmap_->Width());
    s -= std::floor(s);
    const float sinTheta = std::sin(kPi * cell.y);
    *pdf = sinTheta > 0 ? tablePdf / (2 * kPi * kPi * sinTheta) : 0.0f;
    return envmap_->DirectionFromLookup({s, cell.y});
}

float EnvironmentDistribution::Pdf(Vec3f dir) const {
    if (!table_) {
        return 1 / (4 * kPi);
    }
    const Vec2f st = envmap_->LookupFromDirection(dir);
    float s = st.x - 0.5f / static_cast<float>(envmap_->Width());
    s -= std::floor(s);
    const float sinTheta = std::sin(kPi * st.y);
    return sinTheta > 0 ? table_->PDF({s, st.y}) / (2 * kPi * kPi * sinTheta) : 0.0f;
}

} // namespace aether::rt
