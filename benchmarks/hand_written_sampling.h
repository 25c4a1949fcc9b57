// Closed-form Sample/PDF pairs written by hand the way pbrt-v4 writes them, compiled in their
// own translation unit like the generated code they are compared with (so both pay one call).
#pragma once

#include "math/piecewise_constant.h"
#include "math/vector.h"

namespace aether::bench {

struct DirectionSample {
    rt::Vec3f x;
    float pdf;
};

DirectionSample SampleCosineHemisphere(rt::Vec2f u);
float CosineHemispherePDF(rt::Vec3f x);

DirectionSample SampleUniformTriangle(rt::Vec2f u, rt::Vec3f p0, rt::Vec3f p1, rt::Vec3f p2);
float UniformTrianglePDF(rt::Vec3f x, rt::Vec3f p0, rt::Vec3f p1, rt::Vec3f p2);
// The same density with the contract of generated PDFs, 0 off the triangle: x on the plane
// (relative tolerance 1e-3, as generated float code) and inside the edges, by barycentrics from
// cross products.
float UniformTrianglePDFChecked(rt::Vec3f x, rt::Vec3f p0, rt::Vec3f p1, rt::Vec3f p2);

DirectionSample SampleBeckmannNormal(rt::Vec2f u, float alpha);
float BeckmannNormalPDF(rt::Vec3f h, float alpha);

DirectionSample SampleGGXNormal(rt::Vec2f u, float alpha);
float GGXNormalPDF(rt::Vec3f h, float alpha);

// A direction through a table over a latitude-longitude map (Mitsuba's layout: y up,
// phi = atan2(x, -z)), as pbrt-v4's image infinite light samples it.
DirectionSample SampleEnvironment(rt::Vec2f u, const kernel::PiecewiseConstant2D<float>& table);
float EnvironmentPDF(rt::Vec3f x, const kernel::PiecewiseConstant2D<float>& table);

} // namespace aether::bench
