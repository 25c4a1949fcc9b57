// The inverter: all preimages u of a point x under a strategy's output map f, as expressions
// in x. The equation f(u) = x is decomposed into sub-equations that are solved in dependency
// order by an ordered table of patterns (invert_patterns.cpp; docs/symbolic.md lists them).
// Patterns that have several solutions (both roots of a quadratic, both signs of a square
// root, every period of an angle) return all of them; the forward-map guard (pdf.h) then keeps
// those that lie in the unit cube and map back to x.
#pragma once

#include "symbolic/error.h"
#include "symbolic/expr.h"

#include <string>
#include <vector>

namespace aether::symbolic {

struct Preimage {
    std::vector<Expr> u; // u[j] as an expression in the point
    // Conditions in the point besides the round trip, which the forward guard also checks:
    // h = -normalize(x + wo) reflects wo to the same x as h = normalize(x + wo), and only the
    // sign of h_z tells which of the two the sampled normal can be.
    std::vector<Expr> conditions = {};
    // The sides of the map's selects this candidate was solved for, in the point: checked with
    // a slack of a few ulps (pdf.h), since where the pieces meet the candidate may round to
    // either side.
    std::vector<Expr> sides = {};
};

struct Inverse {
    std::vector<Preimage> preimages;
    std::vector<std::string> patterns; // the patterns applied, in order (for explain and tests)
};

// `point` is the parameter standing for x (the shape of `output`). Fails with the
// subexpression that no pattern could solve.
Result<Inverse> Invert(Expr output, Expr point);

} // namespace aether::symbolic
