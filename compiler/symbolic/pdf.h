// The density of a strategy at any point x: the sum, over the preimages u_i of x that lie in
// the unit cube and that the forward map sends back to x (within a relative tolerance), of the
// Jacobian density at u_i. Outside the image of the strategy every guard fails and the density
// is exactly 0 (never NaN): a select evaluates only the side its guard picks.
#pragma once

#include "symbolic/density.h"
#include "symbolic/error.h"
#include "symbolic/invert.h"

namespace aether::symbolic {

// The forms code is generated from: after simplification, each is rewritten for accuracy
// (RewriteForAccuracy), so that 1 - exp(t) near t = 0 is -expm1(t), and so on.
struct PdfForm {
    Expr pdf; // in the point parameter and the strategy's parameters
    Density density;
    Inverse inverse;
    // densities[k]: the density at preimage k, in the point (factor at u_k times pointFactor),
    // unguarded; guards[k]: its forward guard; pdf is the sum of the densities under their
    // guards.
    std::vector<Expr> densities;
    std::vector<Expr> guards;
    // The density every preimage has (0 where it is undefined), or null where they differ. At
    // a point of the image that has one preimage (a sole candidate, or any point of a
    // one-to-one map) it is the pdf, without the guard: for a point known to lie in the image
    // (a sample, or a point found on the support otherwise, as a hit on the light sampled).
    Expr commonDensity;
};

// The relative tolerance of the forward guard's round trip, by the precision the pdf will be
// evaluated in: far above that precision's round-trip error, including where the inverse is
// ill-conditioned (z from x and y near the horizon: ~1e-12 in double, ~4e-4 in float at the
// most grazing float sample), and far below the distance of any other branch's image away
// from the sign boundaries, which the guard's sign conditions handle exactly.
// `cubeSlack` widens the sole preimage's cube to [-slack, 1 + slack]: a unit vector rounded to
// float is off the sphere by ~1e-7, which puts u0 = x^2 + y^2 of a grazing direction above 1
// (in double the band is ~1e-16 wide, and none is needed).
struct GuardTolerance {
    Rational squared;
    Rational cubeSlack;
    static GuardTolerance Double() { return {Rational(1, 100000000000000), Rational(0)}; }
    static GuardTolerance Float() { return {Rational(1, 1000000), Rational(1, 1000000)}; }
};

// 0 <= u_j < 1 for every j (-slack <= u_j <= 1 + slack for the sole preimage of a strategy,
// which no other candidate can double at the boundary; a rounded preimage of a valid point may
// land on or just past 1, as x^2 + y^2 does in float at the most grazing directions); x_i >= 0 (or
// <= 0) for each output component that is never negative (positive) over the unit cube, which makes
// a hemisphere's density exactly 0 below its horizon however close; and |f(u) - x|^2 <= tol^2 (1 +
// |x|^2).
Expr ForwardGuard(Expr output, Expr point, const Preimage& preimage,
                  const GuardTolerance& tolerance = GuardTolerance::Double(), bool sole = false);

// `accepted`, when given, is a condition in the uniforms under which the strategy produces a
// sample (its `require`s): each preimage's guard also checks it at the preimage, and the
// density at the sample is 0 where it fails (a rejected sample).
Result<PdfForm> DerivePdf(Expr output, Expr point,
                          const GuardTolerance& tolerance = GuardTolerance::Double(),
                          Expr accepted = {});

// The pdf from a density and an inverse found elsewhere (a user-supplied inverse).
PdfForm AssemblePdf(Expr output, Expr point, const Density& density, const Inverse& inverse,
                    const GuardTolerance& tolerance = GuardTolerance::Double(), Expr accepted = {});

} // namespace aether::symbolic
