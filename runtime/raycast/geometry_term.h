// The geometry term of a connection between two surface points, G(x, y) = |cos θx| |cos θy| /
// |x − y|²: the Jacobian from solid angle at x to area at y, times the cosine at x. Mitsuba
// converts between the measures with the geometric normal (its PositionSample's n, as in
// `pdf_direction`); the shading normal's cosine belongs to the BSDF term (Bsdf::Eval excludes
// it, see bsdf/). Pass geometric normals for the pdf conversion, and the shading normal at a
// vertex only where an estimator folds the BSDF cosine into G. Normals are unit length; a
// zero normal (a point light, a pinhole) contributes a cosine of 1.
#pragma once

#include "math/vector.h"

#include <cmath>

namespace aether::rt {

inline float GeometryTerm(Vec3f x, Vec3f nx, Vec3f y, Vec3f ny) {
    const Vec3f d = y - x;
    const float dist2 = LengthSquared(d);
    // Coincident points have no defined direction; the connection carries nothing.
    if (!(dist2 > 0) || !std::isfinite(dist2)) {
        return 0;
    }
    const Vec3f w = d * (1 / std::sqrt(dist2));
    const float cosX = LengthSquared(nx) > 0 ? AbsDot(nx, w) : 1;
    const float cosY = LengthSquared(ny) > 0 ? AbsDot(ny, w) : 1;
    return cosX * cosY / dist2;
}

} // namespace aether::rt
