#include "bsdf/rough_plastic.h"

#include "bsdf/fresnel.h"
#include "bsdf/special_functions.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

namespace {

// Mitsuba's quadrature resolution: coarser outside, where the integrands are smoother.
int QuadratureResolution(float eta) {
    return eta > 1 ? 32 : 128;
}

// Light at wi refracted into the coating and not masked on the way in.
float RoughTransmittance(const MicrofacetDistribution& distrib, Vec3f wi, float eta) {
    const QuadratureRule rule = GaussLegendre(QuadratureResolution(eta));
    float sum = 0;
    for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
            const Vec2f u{rule.nodes[i] * 0.5f + 0.5f, rule.nodes[j] * 0.5f + 0.5f};
            const Vec3f wm = distrib.SampleVisibleNormal(wi, u);
            const FresnelDielectricResult fr = FresnelDielectric(Dot(wi, wm), eta);
            const Vec3f wt = Refract(wi, wm, fr.cosThetaT, fr.etaTi);
            if (wt.z * wi.z < 0) {
                sum += distrib.G1(wt, wm) * (1 - fr.reflectance) * rule.weights[i] * rule.weights[j]
                       * 0.25f;
            }
        }
    }
    return sum;
}

// Light at wi reflected by the coating and not masked on the way out.
float RoughReflectance(const MicrofacetDistribution& distrib, Vec3f wi, float eta) {
    const QuadratureRule rule = GaussLegendre(QuadratureResolution(eta));
    float sum = 0;
    for (std::size_t j = 0; j < rule.nodes.size(); ++j) {
        for (std::size_t i = 0; i < rule.nodes.size(); ++i) {
            const Vec2f u{rule.nodes[i] * 0.5f + 0.5f, rule.nodes[j] * 0.5f + 0.5f};
            const Vec3f wm = distrib.SampleVisibleNormal(wi, u);
            const Vec3f wr = Reflect(wi, wm);
            if (wr.z > 0 && wi.z > 0) {
                sum += distrib.G1(wr, wm) * FresnelDielectric(Dot(wi, wm), eta).reflectance
                       * rule.weights[i] * rule.weights[j] * 0.25f;
            }
        }
    }
    return sum;
}

} // namespace

RoughPlasticBsdf::RoughPlasticBsdf(MicrofacetDistribution distrib, float eta,
                                   Rgb diffuseReflectance, Rgb specularReflectance, bool nonlinear)
    : distrib_(distrib), eta_(eta), invEta2_(1 / (eta * eta)),
      diffuseReflectance_(diffuseReflectance), specularReflectance_(specularReflectance),
      nonlinear_(nonlinear) {
    // Tabulated at cosines j / 63 (the first raised to 1e-6), read by linear interpolation;
    // the internal reflectance is the cosine-weighted hemispherical mean of the reflectance
    // from inside, by the same rule Mitsuba uses.
    float internal = 0;
    for (int j = 0; j < kTableSize; ++j) {
        const float mu = Max(1e-6f, static_cast<float>(j) / (kTableSize - 1));
        const Vec3f wi{std::sqrt(1 - mu * mu), 0, mu};
        externalTransmittance_[j] = RoughTransmittance(distrib_, wi, eta_);
        internal += RoughReflectance(distrib_, wi, 1 / eta_) * mu;
    }
    internalReflectance_ = internal / kTableSize * 2;
}

float RoughPlasticBsdf::ExternalTransmittance(float cosTheta) const {
    const float x = cosTheta * (kTableSize - 1);
    const int index = Min(static_cast<int>(x), kTableSize - 2);
    const float t = x - static_cast<float>(index);
    return externalTransmittance_[index] * (1 - t) + externalTransmittance_[index + 1] * t;
}

Rgb RoughPlasticBsdf::Eval(Vec3f wo, Vec3f wi, TransportMode) const {
    if (wo.z <= 0 || wi.z <= 0) {
        return Rgb(0);
    }
    const Vec3f wm = Normalize(wo + wi);
    const float d = distrib_.D(wm);
    const float g = distrib_.G(wo, wi, wm);
    const float f = FresnelDielectric(Dot(wo, wm), eta_).reflectance;
    const Rgb specular = specularReflectance_ * (f * d * g / (4 * wo.z * wi.z));

    const Rgb& r = diffuseReflectance_;
    const float ri = internalReflectance_;
    const Rgb base = nonlinear_
                         ? Rgb(r.r / (1 - r.r * ri), r.g / (1 - r.g * ri), r.b / (1 - r.b * ri))
                         : r / (1 - ri);
    const float t = ExternalTransmittance(wo.z) * ExternalTransmittance(wi.z);
    return specular + base * (std::numbers::inv_pi_v<float> * invEta2_ * t);
}

} // namespace aether::rt
