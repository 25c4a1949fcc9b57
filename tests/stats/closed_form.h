// Sampling strategies written by hand from their closed forms (pbrt-v4 sampling.h, Walter et al.
// 2007 for microfacets): the known-good inputs of the checks. Lobes are about +z; every strategy
// works in double precision and provides its inverse.
#pragma once

#include "strategy_under_test.h"

namespace aether::stats {

DirectionStrategy CosineHemisphere();
DirectionStrategy UniformHemisphere();
DirectionStrategy UniformSphere();
DirectionStrategy UniformCone(double cosThetaMax);
// Normals h with density D(h) cos theta_h (the normal distribution's projected-area form).
DirectionStrategy BeckmannNormals(double alpha);
DirectionStrategy GGXNormals(double alpha);
// (n + 1) cos^n theta / (2 pi).
DirectionStrategy PhongLobe(double exponent);

enum class MicrofacetDistribution { Beckmann, GGX };

// Reflection about a sampled normal h: wi = reflect(wo, h), density D(h) cos theta_h /
// (4 |wo . h|). Samples below the horizon (or with wo . h <= 0) are rejected, as pbrt's
// Sample_f does, so the density integrates to the acceptance rate.
DirectionStrategy MicrofacetReflection(MicrofacetDistribution distribution, double alpha, Vec3d wo);

// Points on the unit disk, r = sqrt(u0), phi = 2 pi u1; density 1/pi in area.
PlanarStrategy UniformDisk();
// Points on the triangle, b0 = 1 - sqrt(u0), b1 = u1 sqrt(u0); density 1/area.
AreaStrategy UniformTriangle(Vec3d v0, Vec3d v1, Vec3d v2);

} // namespace aether::stats
