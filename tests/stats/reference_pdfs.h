// The analytic densities of Aether's reference list (solid angle, theta from +z), written in
// their textbook form in angles: deliberately not the algebra of closed_form.cpp, so agreement
// between the two is evidence about both.
#pragma once

#include "vec.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aether::stats::reference {

inline constexpr double kPi = std::numbers::pi;

inline double Theta(Vec3d x) {
    return std::acos(std::clamp(x.z / Length(x), -1.0, 1.0));
}

inline double UniformHemisphere(Vec3d x) {
    return x.z > 0 ? 1 / (2 * kPi) : 0;
}
inline double UniformSphere(Vec3d) {
    return 1 / (4 * kPi);
}
inline double Cosine(Vec3d x) {
    return x.z > 0 ? std::cos(Theta(x)) / kPi : 0;
}
inline double Phong(Vec3d x, double n) {
    return x.z > 0 ? (n + 1) * std::pow(std::cos(Theta(x)), n) / (2 * kPi) : 0;
}
inline double Cone(Vec3d x, double cosThetaMax) {
    return x.z >= cosThetaMax ? 1 / (2 * kPi * (1 - cosThetaMax)) : 0;
}
// D(h) cos theta_h, D = exp(-tan^2 theta / alpha^2) / (pi alpha^2 cos^4 theta).
inline double BeckmannNormal(Vec3d h, double alpha) {
    if (!(h.z > 0))
        return 0;
    double t = Theta(h), c = std::cos(t), tan = std::tan(t);
    return std::exp(-tan * tan / (alpha * alpha)) / (kPi * alpha * alpha * std::pow(c, 4)) * c;
}
// D(h) cos theta_h, D = alpha^2 / (pi cos^4 theta (alpha^2 + tan^2 theta)^2).
inline double GGXNormal(Vec3d h, double alpha) {
    if (!(h.z > 0))
        return 0;
    double t = Theta(h), c = std::cos(t), tan = std::tan(t), a2 = alpha * alpha;
    return a2 / (kPi * std::pow(c, 4) * (a2 + tan * tan) * (a2 + tan * tan)) * c;
}
// p_h(h) / (4 |o . h|), h = normalize(i + o), for reflection into the upper hemisphere.
template <typename NormalPDF>
double Reflection(Vec3d o, Vec3d i, NormalPDF normalPdf) {
    if (!(i.z > 0))
        return 0;
    Vec3d h = Normalize(i + o);
    return normalPdf(h) / (4 * std::abs(Dot(o, h)));
}

} // namespace aether::stats::reference
