#include "hand_written_sampling.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace aether::bench {

using rt::Vec2f;
using rt::Vec3f;

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

Vec3f FromSpherical(float cosTheta, float phi) {
    const float sinTheta = std::sqrt(std::fmax(0.0f, 1 - cosTheta * cosTheta));
    return {sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta};
}

} // namespace

DirectionSample SampleCosineHemisphere(Vec2f u) {
    const float r = std::sqrt(u.x);
    const float phi = 2 * kPi * u.y;
    const float z = std::sqrt(std::fmax(0.0f, 1 - u.x));
    return {{r * std::cos(phi), r * std::sin(phi), z}, z / kPi};
}

float CosineHemispherePDF(Vec3f x) {
    return x.z > 0 ? x.z / kPi : 0;
}

DirectionSample SampleUniformTriangle(Vec2f u, Vec3f p0, Vec3f p1, Vec3f p2) {
    const float s = std::sqrt(u.x);
    const float b1 = 1 - s;
    const float b2 = u.y * s;
    const Vec3f p = p0 * (1 - b1 - b2) + p1 * b1 + p2 * b2;
    return {p, 2 / Length(Cross(p1 - p0, p2 - p0))};
}

float UniformTrianglePDF(Vec3f, Vec3f p0, Vec3f p1, Vec3f p2) {
    return 2 / Length(Cross(p1 - p0, p2 - p0));
}

float UniformTrianglePDFChecked(Vec3f x, Vec3f p0, Vec3f p1, Vec3f p2) {
    const Vec3f e1 = p1 - p0, e2 = p2 - p0, d = x - p0;
    const Vec3f n = Cross(e1, e2);
    const float n2 = Dot(n, n);
    const float h = Dot(d, n);
    const float b1 = Dot(Cross(d, e2), n), b2 = Dot(Cross(e1, d), n);
    const bool inside =
        h * h <= 1e-6f * n2 * (1 + Dot(x, x)) && b1 >= 0 && b2 >= 0 && b1 + b2 <= n2;
    return inside ? 2 / std::sqrt(n2) : 0;
}

// D(h) cos(theta_h) for Beckmann: exp(-tan^2 / alpha^2) / (pi alpha^2 cos^3).
float BeckmannNormalPDF(Vec3f h, float alpha) {
    const float cos2 = h.z * h.z;
    if (h.z <= 0) {
        return 0;
    }
    const float tan2 = (1 - cos2) / cos2;
    return std::exp(-tan2 / (alpha * alpha)) / (kPi * alpha * alpha * cos2 * h.z);
}

DirectionSample SampleBeckmannNormal(Vec2f u, float alpha) {
    const float tan2 = -alpha * alpha * std::log1p(-u.x);
    const float cosTheta = 1 / std::sqrt(1 + tan2);
    const Vec3f h = FromSpherical(cosTheta, 2 * kPi * u.y);
    return {h, BeckmannNormalPDF(h, alpha)};
}

// D(h) cos(theta_h) for GGX: alpha^2 / (pi cos^3 (alpha^2 + tan^2)^2 cos^4) simplified.
float GGXNormalPDF(Vec3f h, float alpha) {
    if (h.z <= 0) {
        return 0;
    }
    const float cos2 = h.z * h.z;
    const float a2 = alpha * alpha;
    const float d = cos2 * (a2 - 1) + 1;
    return a2 * h.z / (kPi * d * d);
}

DirectionSample SampleGGXNormal(Vec2f u, float alpha) {
    const float tan2 = alpha * alpha * u.x / (1 - u.x);
    const float cosTheta = 1 / std::sqrt(1 + tan2);
    const Vec3f h = FromSpherical(cosTheta, 2 * kPi * u.y);
    return {h, GGXNormalPDF(h, alpha)};
}

DirectionSample SampleEnvironment(rt::Vec2f u, const kernel::PiecewiseConstant2D<float>& table) {
    float mapPdf;
    const rt::Vec2f uv = table.Sample(u, &mapPdf);
    const float phi = 2 * kPi * uv.x, theta = kPi * uv.y;
    const float sinTheta = std::sin(theta);
    const rt::Vec3f x{std::sin(phi) * sinTheta, std::cos(theta), -std::cos(phi) * sinTheta};
    return {x, sinTheta == 0 ? 0 : mapPdf / (2 * kPi * kPi * sinTheta)};
}

float EnvironmentPDF(rt::Vec3f x, const kernel::PiecewiseConstant2D<float>& table) {
    float u = std::atan2(x.x, -x.z) / (2 * kPi);
    u = u < 0 ? u + 1 : u;
    const float v = std::acos(std::clamp(x.y, -1.0f, 1.0f)) / kPi;
    const float sinTheta = std::sqrt(std::max(0.0f, 1 - x.y * x.y));
    return sinTheta == 0 ? 0 : table.PDF({u, v}) / (2 * kPi * kPi * sinTheta);
}

} // namespace aether::bench
