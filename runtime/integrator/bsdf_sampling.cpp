#include "integrator/bsdf_sampling.h"

#include "math/sampling.h"

#include <cmath>
#include <numbers>
#include <type_traits>
#include <variant>

namespace aether::rt {

namespace {

constexpr float kInvPi = std::numbers::inv_pi_v<float>;

struct Supports {
    bool operator()(const DiffuseBsdf&) const { return true; }
    bool operator()(const RoughConductorBsdf&) const { return true; }
    bool operator()(const TwoSidedBsdf& b) const {
        return std::visit(*this, b.Side(false)) && std::visit(*this, b.Side(true));
    }
    template <class B>
    bool operator()(const B&) const {
        return false;
    }
};

struct DirectionSampler {
    Vec3f wo;
    Vec2f u;
    std::optional<BsdfSample> operator()(const DiffuseBsdf&) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        const Vec2f d = SampleUniformDiskConcentric(u);
        const float z = std::sqrt(std::max(0.0f, 1 - d.x * d.x - d.y * d.y));
        return BsdfSample{{d.x, d.y, z}, z * kInvPi};
    }
    std::optional<BsdfSample> operator()(const RoughConductorBsdf& b) const {
        if (wo.z <= 0) {
            return std::nullopt;
        }
        const MicrofacetDistribution& m = b.Distribution();
        const Vec3f wm = m.SampleVisibleNormal(wo, u);
        const Vec3f wi = Reflect(wo, wm);
        const float dot = Dot(wo, wm);
        if (wi.z <= 0 || dot <= 0) {
            return std::nullopt;
        }
        return BsdfSample{wi, m.VisibleNormalPDF(wo, wm) / (4 * dot)};
    }
    std::optional<BsdfSample> operator()(const TwoSidedBsdf& b) const {
        const bool back = wo.z < 0;
        const DirectionSampler side{back ? Vec3f{wo.x, wo.y, -wo.z} : wo, u};
        std::optional<BsdfSample> s = std::visit(side, b.Side(back));
        if (s && back) {
            s->wi.z = -s->wi.z;
        }
        return s;
    }
    template <class B>
    std::optional<BsdfSample> operator()(const B&) const {
        return std::nullopt;
    }
};

struct Density {
    Vec3f wo, wi;
    float operator()(const DiffuseBsdf&) const {
        return wo.z > 0 && wi.z > 0 ? wi.z * kInvPi : 0.0f;
    }
    float operator()(const RoughConductorBsdf& b) const {
        if (wo.z <= 0 || wi.z <= 0) {
            return 0;
        }
        const Vec3f h = wo + wi;
        if (!(LengthSquared(h) > 0)) {
            return 0;
        }
        const Vec3f wm = Normalize(h);
        const float dot = Dot(wo, wm);
        return dot > 0 ? b.Distribution().VisibleNormalPDF(wo, wm) / (4 * dot) : 0.0f;
    }
    float operator()(const TwoSidedBsdf& b) const {
        const bool back = wo.z < 0;
        const Density side =
            back ? Density{{wo.x, wo.y, -wo.z}, {wi.x, wi.y, -wi.z}} : Density{wo, wi};
        return std::visit(side, b.Side(back));
    }
    template <class B>
    float operator()(const B&) const {
        return 0;
    }
};

} // namespace

bool SupportsSampling(const Bsdf& bsdf) {
    return std::visit(Supports{}, bsdf.Material());
}

std::optional<BsdfSample> SampleBsdfDirection(const Bsdf& bsdf, Vec3f wo, Vec2f u) {
    return std::visit(DirectionSampler{wo, u}, bsdf.Material());
}

float BsdfDirectionPdf(const Bsdf& bsdf, Vec3f wo, Vec3f wi) {
    return std::visit(Density{wo, wi}, bsdf.Material());
}

} // namespace aether::rt
