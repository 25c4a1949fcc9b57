// The density of a strategy at any point x: the sum, over the preimages u_i of x that lie in
// the unit cube and that the forward map sends back to x (within a relative tolerance), of the
// Jacobian density at u_i. Outside the image of the strategy every guard fails and the density
// is exactly 0 (never NaN): a select evaluates only the side its guard picks.
#pragma once

#include "symbolic/density.h"
#include "symbolic/error.h"
#include "symbolic/invert.h"

namespace aether::symbolic {

struct PdfForm {
    Expr pdf; // in the point parameter and the strategy's parameters
    Density density;
    Inverse inverse;
};

// 0 <= u_j < 1 for every j, and |f(u) - x|^2 <= tol^2 (1 + |x|^2) with tol = 1e-7: far above
// the rounding error of the round trip (~1e-15 relative) and far below the distance of any
// other branch's image.
Expr ForwardGuard(Expr output, Expr point, const Preimage& preimage);

Result<PdfForm> DerivePdf(Expr output, Expr point);

} // namespace aether::symbolic
