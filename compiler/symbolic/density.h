// The density of a strategy's output with respect to the natural measure of the set it lands
// on, from the Jacobian J of the map from the uniforms: 1/|det J| for square maps (length,
// area, volume), 1/sqrt(det(J^T J)) for a 3-vector driven by 2 uniforms (surface area; solid
// angle when the output has unit length). A hit of a ray with a plane, o + t d with
// t = ((q - o).n) / (d.n) and d a unit direction, gets the density of d times the geometry term
// |cos theta'| / r^2, written in the hit point; a mirror image -c + 2 (c.h) h about a unit half
// vector h gets the density of h over 4 |c.h| (for unit c), written in the reflected point.
#pragma once

#include "symbolic/error.h"
#include "symbolic/expr.h"

#include <optional>

namespace aether::symbolic {

enum class Measure { Length, Area, Volume, SolidAngle };

struct Density {
    // The density at the sample u, as an expression in the uniforms.
    Expr atSample;
    // pdf(x) = factor(u) * pointFactor(x) at each preimage u of x. `factor` is rewritten in
    // the components of the point where it can be (the cosine density becomes x[2] / pi), so
    // it may use both; pointFactor uses only the point (1 unless the output is a plane hit).
    Expr factor;
    Expr pointFactor;
    Measure measure = Measure::Area;
};

// `point` is the parameter that stands for the query point (the shape of `output`).
Result<Density> DeriveDensity(Expr output, Expr point);

// The parts of a ray's hit on a locally constant plane, o + (P / dot(d, n)) d with o, P and n
// constant and d a unit direction of the uniforms, when `output` has that form.
struct PlaneHit {
    Expr origin;
    Expr normal;
    Expr direction;
};
std::optional<PlaneHit> MatchPlaneHit(Expr output);

} // namespace aether::symbolic
