#include "bsdf/microfacet.h"

#include "bsdf/special_functions.h"
#include "math/sampling.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

} // namespace

float MicrofacetDistribution::D(Vec3f wm) const {
    const float cosTheta = wm.z;
    const float cos2 = cosTheta * cosTheta;
    const float sx = wm.x / alphaU_, sy = wm.y / alphaV_;
    float d;
    if (type_ == MicrofacetType::Beckmann) {
        d = std::exp(-(sx * sx + sy * sy) / cos2) / (kPi * alphaU_ * alphaV_ * cos2 * cos2);
    } else {
        const float t = sx * sx + sy * sy + cos2;
        d = 1 / (kPi * alphaU_ * alphaV_ * t * t);
    }
    // Mitsuba's guard: tiny values only cause trouble in the terms built on D.
    return d * cosTheta > 1e-20f ? d : 0.0f;
}

float MicrofacetDistribution::G1(Vec3f w, Vec3f wm) const {
    if (Dot(w, wm) * w.z <= 0) {
        return 0;
    }
    const float xyAlpha2 = (alphaU_ * w.x) * (alphaU_ * w.x) + (alphaV_ * w.y) * (alphaV_ * w.y);
    if (xyAlpha2 == 0) {
        return 1;
    }
    const float tanThetaAlpha2 = xyAlpha2 / (w.z * w.z);
    if (type_ == MicrofacetType::Beckmann) {
        const float a = 1 / std::sqrt(tanThetaAlpha2);
        return a >= 1.6f ? 1.0f : (3.535f * a + 2.181f * a * a) / (1 + 2.276f * a + 2.577f * a * a);
    }
    return 2 / (1 + std::sqrt(1 + tanThetaAlpha2));
}

Vec2f MicrofacetDistribution::SampleVisibleSlope11(float cosTheta, Vec2f u) const {
    if (type_ == MicrofacetType::Beckmann) {
        // Newton iterations in the erf domain: continuous in u, unlike the original inversion.
        const float tanTheta = std::sqrt(Max(1 - cosTheta * cosTheta, 0.0f)) / cosTheta;
        const float cotTheta = 1 / tanTheta;
        const float maxVal = std::erf(cotTheta);
        u = {Min(Max(u.x, 1e-6f), 1 - 1e-6f), Min(Max(u.y, 1e-6f), 1 - 1e-6f)};
        float x = maxVal - (maxVal + 1) * std::erf(std::sqrt(-std::log(u.x)));
        const float invSqrtPi = 1 / std::sqrt(kPi);
        const float target =
            u.x * (1 + maxVal + invSqrtPi * tanTheta * std::exp(-cotTheta * cotTheta));
        for (int i = 0; i < 3; ++i) {
            const float slope = ErfInv(x);
            const float value = 1 + x + invSqrtPi * tanTheta * std::exp(-slope * slope) - target;
            x -= value / (1 - slope * tanTheta);
        }
        return {ErfInv(x), ErfInv(2 * u.y - 1)};
    }
    Vec2f p = SampleUniformDiskConcentric(u);
    const float s = 0.5f * (1 + cosTheta);
    const float h = std::sqrt(Max(1 - p.x * p.x, 0.0f));
    p.y = h + (p.y - h) * s;
    const float z = std::sqrt(Max(1 - p.x * p.x - p.y * p.y, 0.0f));
    const float sinTheta = std::sqrt(Max(1 - cosTheta * cosTheta, 0.0f));
    const float norm = 1 / (sinTheta * p.y + cosTheta * z);
    return Vec2f(cosTheta * p.y - sinTheta * z, p.x) * norm;
}

Vec3f MicrofacetDistribution::SampleVisibleNormal(Vec3f wo, Vec2f u) const {
    // Stretch wo to the alpha = 1 configuration, sample a slope there, rotate and unstretch.
    const Vec3f wp = Normalize({alphaU_ * wo.x, alphaV_ * wo.y, wo.z});
    const float sin2 = 1 - wp.z * wp.z;
    float cosPhi = 1, sinPhi = 0;
    if (std::abs(sin2) > 4 * 1.1920929e-7f) {
        const float inv = 1 / std::sqrt(sin2);
        cosPhi = Min(Max(wp.x * inv, -1.0f), 1.0f);
        sinPhi = Min(Max(wp.y * inv, -1.0f), 1.0f);
    }
    Vec2f slope = SampleVisibleSlope11(wp.z, u);
    slope = {(cosPhi * slope.x - sinPhi * slope.y) * alphaU_,
             (sinPhi * slope.x + cosPhi * slope.y) * alphaV_};
    return Normalize({-slope.x, -slope.y, 1});
}

float MicrofacetDistribution::VisibleNormalPDF(Vec3f wo, Vec3f wm) const {
    return D(wm) * G1(wo, wm) * AbsDot(wo, wm) / wo.z;
}

} // namespace aether::rt
