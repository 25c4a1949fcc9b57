// Fresnel reflectance of smooth interfaces, as Mitsuba 3 defines it (render/fresnel.h), so that
// the microfacet and smooth materials built on it agree with Mitsuba's to float rounding.
#pragma once

#include "math/rgb.h"
#include "math/vector.h"

#include <cmath>

namespace aether::rt {

struct FresnelDielectricResult {
    float reflectance = 0;
    float cosThetaT = 0; // signed: the transmitted direction lies on the other side
    float etaIt = 1;     // relative IOR in the direction of travel, and its inverse
    float etaTi = 1;
};

// Unpolarized reflectance of a dielectric with relative IOR eta = n_int / n_ext for a direction
// with cosine cosThetaI to the normal; cosThetaI < 0 means the ray arrives from inside.
// Total internal reflection gives reflectance 1 and cosThetaT 0.
inline FresnelDielectricResult FresnelDielectric(float cosThetaI, float eta) {
    const bool outside = cosThetaI >= 0;
    const float etaIt = outside ? eta : 1 / eta;
    const float etaTi = outside ? 1 / eta : eta;
    const float cosThetaTSqr = 1 - (1 - cosThetaI * cosThetaI) * etaTi * etaTi;
    const float cosI = std::abs(cosThetaI);
    const float cosT = std::sqrt(Max(cosThetaTSqr, 0.0f));
    float r;
    if (eta == 1) {
        r = 0;
    } else if (cosI == 0) {
        r = 1;
    } else {
        const float as = (cosI - etaIt * cosT) / (cosI + etaIt * cosT);
        const float ap = (cosT - etaIt * cosI) / (cosT + etaIt * cosI);
        r = 0.5f * (as * as + ap * ap);
    }
    return {r, outside ? -cosT : cosT, etaIt, etaTi};
}

// Unpolarized reflectance of a conductor with complex IOR eta + i k, per colour channel
// (Moeller, "Optics", 1988); cosThetaI >= 0.
inline float FresnelConductor(float cosThetaI, float eta, float k) {
    const float cos2 = cosThetaI * cosThetaI;
    const float sin2 = 1 - cos2;
    const float sin4 = sin2 * sin2;
    const float temp1 = eta * eta - k * k - sin2;
    const float a2pb2 = std::sqrt(Max(temp1 * temp1 + 4 * k * k * eta * eta, 0.0f));
    const float a = std::sqrt(Max(0.5f * (a2pb2 + temp1), 0.0f));
    const float term1 = a2pb2 + cos2;
    const float term2 = 2 * cosThetaI * a;
    const float rs = (term1 - term2) / (term1 + term2);
    const float term3 = a2pb2 * cos2 + sin4;
    const float term4 = term2 * sin2;
    const float rp = rs * (term3 - term4) / (term3 + term4);
    return 0.5f * (rs + rp);
}

inline Rgb FresnelConductor(float cosThetaI, Rgb eta, Rgb k) {
    return {FresnelConductor(cosThetaI, eta.r, k.r), FresnelConductor(cosThetaI, eta.g, k.g),
            FresnelConductor(cosThetaI, eta.b, k.b)};
}

// Hemispherical average of the dielectric reflectance under cosine-weighted incidence: the
// polynomial fits Mitsuba uses (Egan and Hilgeman 1973 for eta >= 1; d'Eon et al. 2014 below).
inline float FresnelDiffuseReflectance(float eta) {
    if (eta < 1) {
        return -1.4399f * eta * eta + 0.7099f * eta + 0.6681f + 0.0636f / eta;
    }
    const float inv = 1 / eta, inv2 = inv * inv, inv3 = inv2 * inv, inv4 = inv3 * inv,
                inv5 = inv4 * inv;
    return 0.919317f - 3.4793f * inv + 6.75335f * inv2 - 7.80989f * inv3 + 4.98554f * inv4
           - 1.36881f * inv5;
}

// Mirror reflection of w about the unit normal n.
constexpr Vec3f Reflect(Vec3f w, Vec3f n) {
    return 2 * Dot(w, n) * n - w;
}

// Refraction of w through the interface with normal n, given FresnelDielectric's signed
// cosThetaT and etaTi for the cosine Dot(w, n).
constexpr Vec3f Refract(Vec3f w, Vec3f n, float cosThetaT, float etaTi) {
    return n * (Dot(w, n) * etaTi + cosThetaT) - w * etaTi;
}

} // namespace aether::rt
