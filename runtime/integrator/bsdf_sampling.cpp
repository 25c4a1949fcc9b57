#include "integrator/bsdf_sampling.h"

#include "bsdf/fresnel.h"
#include "math/sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <variant>

namespace aether::rt {

namespace {

constexpr float kInvPi = std::numbers::inv_pi_v<float>;

Vec3f Mirror(Vec3f wo) {
    return {-wo.x, -wo.y, wo.z};
}

Vec3f CosineHemisphere(Vec2f u) {
    const Vec2f d = SampleUniformDiskConcentric(u);
    return {d.x, d.y, std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y))};
}

float MicrofacetReflectionPdf(const MicrofacetDistribution& m, Vec3f wo, Vec3f wi) {
    if (wo.z <= 0 || wi.z <= 0) {
        return 0;
    }
    const Vec3f h = wo + wi;
    if (!(LengthSquared(h) > 0)) {
        return 0;
    }
    const Vec3f wm = Normalize(h);
    const float dot = Dot(wo, wm);
    return dot > 0 ? m.VisibleNormalPDF(wo, wm) / (4 * dot) : 0.0f;
}

std::optional<Vec3f> SampleMicrofacetReflection(const MicrofacetDistribution& m, Vec3f wo,
                                                Vec2f u) {
    const Vec3f wm = m.SampleVisibleNormal(wo, u);
    const Vec3f wi = Reflect(wo, wm);
    if (wi.z <= 0 || Dot(wo, wm) <= 0) {
        return std::nullopt;
    }
    return wi;
}

// The probability that a plastic chooses its coating at wo: the coating's reflectance against
// the base's albedo there, by luminance.
float CoatingProbability(Rgb coating, Rgb base) {
    const float c = std::max(coating.Luminance(), 0.0f), b = std::max(base.Luminance(), 0.0f);
    return c + b > 0 ? c / (c + b) : 0.0f;
}

float PlasticCoating(const PlasticBsdf& b, Vec3f wo) {
    return CoatingProbability(b.SpecularWeight(wo), b.Eval(wo, {0, 0, 1}, {}) * (1 / kInvPi));
}

float RoughPlasticCoating(const RoughPlasticBsdf& b, Vec3f wo) {
    return std::clamp(1 - b.ExternalTransmittance(wo.z), 0.0f, 1.0f);
}

// The same directions seen from wo's side: vectors times the sign of wo.z (a point reflection
// keeps dot products and the microfacet distribution, which is even), so that wo.z > 0 and
// the relative IOR is the one from wo's side into the other.
struct FromWoSide {
    Vec3f wo, wi;
    float eta;
};

FromWoSide WoSide(const RoughDielectricBsdf& b, Vec3f wo, Vec3f wi) {
    const bool outside = wo.z > 0;
    return outside ? FromWoSide{wo, wi, b.Eta()} : FromWoSide{-wo, -wi, 1 / b.Eta()};
}

// The density at wi (Walter et al. 2007, with visible normals): a visible normal wm, then
// reflection with wm's Fresnel reflectance F and refraction otherwise, so the normal's density
// times F or 1 - F times the Jacobian from normals to directions, of the half-vector for
// reflection and of the generalized one, wo + eta wi, for refraction.
float RoughDielectricPdf(const RoughDielectricBsdf& b, Vec3f wo, Vec3f wi) {
    if (wo.z == 0 || wi.z == 0) {
        return 0;
    }
    const FromWoSide side = WoSide(b, wo, wi);
    const Vec3f o = side.wo, i = side.wi;
    const bool reflect = i.z > 0;
    const Vec3f h = o + i * (reflect ? 1.0f : side.eta);
    if (!(LengthSquared(h) > 0)) {
        return 0;
    }
    Vec3f wm = Normalize(h);
    wm = wm.z < 0 ? -wm : wm;
    // Microfacets that face away from either direction reflect or refract neither.
    if (Dot(wm, o) <= 0 || Dot(wm, i) * i.z <= 0) {
        return 0;
    }
    const float pr = FresnelDielectric(Dot(o, wm), side.eta).reflectance;
    const float normal = b.Distribution().VisibleNormalPDF(o, wm);
    if (reflect) {
        return pr * normal / (4 * Dot(o, wm));
    }
    const float denominator = Dot(i, wm) + Dot(o, wm) / side.eta;
    return (1 - pr) * normal * std::abs(Dot(i, wm)) / (denominator * denominator);
}

// The direction a visible normal wm (seen from wo's side, o) reflects (uc < F) or refracts o
// into, none below the horizon.
std::optional<Vec3f> RoughDielectricDirection(Vec3f o, Vec3f wm, float eta, float uc) {
    const float cosO = Dot(o, wm);
    if (cosO <= 0) {
        return std::nullopt;
    }
    // Reflectance 1 beyond the critical angle: no refraction there.
    const FresnelDielectricResult fr = FresnelDielectric(cosO, eta);
    if (uc < fr.reflectance) {
        const Vec3f i = Reflect(o, wm);
        return i.z > 0 ? std::optional<Vec3f>(i) : std::nullopt;
    }
    const Vec3f i = Refract(o, wm, fr.cosThetaT, fr.etaTi);
    return i.z < 0 ? std::optional<Vec3f>(i) : std::nullopt;
}

// f |cos θi| / pdf for a sampled direction of the lobes Eval describes.
std::optional<BsdfSample> Weighted(const Bsdf& bsdf, Vec3f wo, Vec3f wi, float pdf) {
    if (!(pdf > 0)) {
        return std::nullopt;
    }
    return BsdfSample{wi, pdf, bsdf.Eval(wo, wi) * (std::abs(wi.z) / pdf), false};
}

struct DirectionSampler {
    const Bsdf& bsdf; // the whole material, for Eval
    Vec3f wo;
    float uc; // chooses a lobe
    Vec2f u;  // the direction in it
    std::optional<BsdfSample> operator()(const DiffuseBsdf&) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        const Vec3f wi = CosineHemisphere(u);
        return Weighted(bsdf, wo, wi, wi.z * kInvPi);
    }
    std::optional<BsdfSample> operator()(const RoughConductorBsdf& b) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        const std::optional<Vec3f> wi = SampleMicrofacetReflection(b.Distribution(), wo, u);
        return wi ? Weighted(bsdf, wo, *wi, MicrofacetReflectionPdf(b.Distribution(), wo, *wi))
                  : std::nullopt;
    }
    std::optional<BsdfSample> operator()(const ConductorBsdf& b) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        return BsdfSample{Mirror(wo), 1, b.SpecularWeight(wo), true};
    }
    std::optional<BsdfSample> operator()(const DielectricBsdf& b) const {
        const DielectricLobes lobes = b.SpecularWeights(wo, TransportMode::Radiance);
        const float r = std::max(lobes.reflection.Luminance(), 0.0f);
        const float t = std::max(lobes.transmission.Luminance(), 0.0f);
        if (!(r + t > 0)) {
            return std::nullopt;
        }
        const float pr = r / (r + t);
        if (uc < pr) {
            return BsdfSample{Mirror(wo), pr, lobes.reflection / pr, true};
        }
        return BsdfSample{lobes.refracted, 1 - pr, lobes.transmission / (1 - pr), true};
    }
    std::optional<BsdfSample> operator()(const PlasticBsdf& b) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        const float pc = PlasticCoating(b, wo);
        if (uc < pc) {
            return BsdfSample{Mirror(wo), pc, b.SpecularWeight(wo) / pc, true};
        }
        const Vec3f wi = CosineHemisphere(u);
        return Weighted(bsdf, wo, wi, (1 - pc) * wi.z * kInvPi);
    }
    std::optional<BsdfSample> operator()(const RoughPlasticBsdf& b) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        const float pc = RoughPlasticCoating(b, wo);
        const std::optional<Vec3f> wi =
            uc < pc ? SampleMicrofacetReflection(b.Distribution(), wo, u) : CosineHemisphere(u);
        if (!wi) {
            return std::nullopt;
        }
        const float pdf = pc * MicrofacetReflectionPdf(b.Distribution(), wo, *wi)
                          + (1 - pc) * std::max(wi->z, 0.0f) * kInvPi;
        return Weighted(bsdf, wo, *wi, pdf);
    }
    std::optional<BsdfSample> operator()(const RoughDielectricBsdf& b) const {
        if (wo.z == 0) {
            return std::nullopt;
        }
        const FromWoSide side = WoSide(b, wo, {});
        const Vec3f wm = b.Distribution().SampleVisibleNormal(side.wo, u);
        const std::optional<Vec3f> i = RoughDielectricDirection(side.wo, wm, side.eta, uc);
        if (!i) {
            return std::nullopt;
        }
        const Vec3f wi = wo.z > 0 ? *i : -*i;
        return Weighted(bsdf, wo, wi, RoughDielectricPdf(b, wo, wi));
    }
    std::optional<BsdfSample> operator()(const TwoSidedBsdf& b) const {
        const bool back = wo.z < 0;
        // The side's own Eval sees directions mirrored to its front, as TwoSidedBsdf::Eval
        // hands them over.
        const Vec3f o = back ? Vec3f{wo.x, wo.y, -wo.z} : wo;
        std::optional<BsdfSample> s = std::visit(
            [&](const auto& side) {
                const Bsdf one(side);
                return DirectionSampler{one, o, uc, u}(side);
            },
            b.Side(back));
        if (s && back) {
            s->wi.z = -s->wi.z;
        }
        return s;
    }
};

struct Density {
    Vec3f wo, wi;
    float operator()(const DiffuseBsdf&) const {
        return wo.z > 0 && wi.z > 0 ? wi.z * kInvPi : 0.0f;
    }
    float operator()(const RoughConductorBsdf& b) const {
        return MicrofacetReflectionPdf(b.Distribution(), wo, wi);
    }
    float operator()(const PlasticBsdf& b) const {
        return wo.z > 0 && wi.z > 0 ? (1 - PlasticCoating(b, wo)) * wi.z * kInvPi : 0.0f;
    }
    float operator()(const RoughPlasticBsdf& b) const {
        if (wo.z <= 0 || wi.z <= 0) {
            return 0;
        }
        const float pc = RoughPlasticCoating(b, wo);
        return pc * MicrofacetReflectionPdf(b.Distribution(), wo, wi) + (1 - pc) * wi.z * kInvPi;
    }
    float operator()(const RoughDielectricBsdf& b) const { return RoughDielectricPdf(b, wo, wi); }
    float operator()(const TwoSidedBsdf& b) const {
        const bool back = wo.z < 0;
        const Density side =
            back ? Density{{wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z}} : Density{wo, wi};
        return std::visit(side, b.Side(back));
    }
    // Dirac lobes only (conductor, dielectric).
    template <class B>
    float operator()(const B&) const {
        return 0;
    }
};

} // namespace

std::optional<BsdfSample> SampleBsdfDirection(const Bsdf& bsdf, Vec3f wo, float uc, Vec2f u) {
    return std::visit(DirectionSampler{bsdf, wo, uc, u}, bsdf.Material());
}

float BsdfDirectionPdf(const Bsdf& bsdf, Vec3f wo, Vec3f wi) {
    return std::visit(Density{wo, wi}, bsdf.Material());
}

} // namespace aether::rt
