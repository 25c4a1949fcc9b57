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
    // unguarded; pdf is the sum of these under their forward guards.
    std::vector<Expr> densities;
};

// 0 <= u_j < 1 for every j, and |f(u) - x|^2 <= tol^2 (1 + |x|^2) with tol = 1e-7: far above
// the rounding error of the round trip (~1e-15 relative) and far below the distance of any
// other branch's image.
Expr ForwardGuard(Expr output, Expr point, const Preimage& preimage);

Result<PdfForm> DerivePdf(Expr output, Expr point);

// The pdf from a density and an inverse found elsewhere (a user-supplied inverse).
PdfForm AssemblePdf(Expr output, Expr point, const Density& density, const Inverse& inverse);

} // namespace aether::symbolic
