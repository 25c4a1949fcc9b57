// The inverter's working state and pattern interface, shared by the driver (invert.cpp) and
// the pattern table (invert_patterns.cpp, invert_scalar.cpp).
#pragma once

#include "symbolic/error.h"
#include "symbolic/expr.h"
#include "symbolic/jacobian.h"

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace aether::symbolic {

// lhs(u) = rhs, where rhs no longer depends on any unsolved uniform.
struct Equation {
    Expr lhs;
    Expr rhs;
};

struct InversionState {
    std::vector<Equation> equations;
    std::map<int, Expr> solved; // uniform index -> expression in the point
    // Reached only on a set of uniforms of measure zero (the side of a select where an equation
    // between non-constant expressions of the uniforms holds, as at the centre of the concentric
    // disk): it carries no probability, so if it cannot be solved it is dropped, not an error.
    bool negligible = false;
    // Conditions that the preimage must meet besides mapping back (pdf.h), in the point and the
    // uniforms (solved ones are substituted): the signs of a unit vector solved for where the
    // map's vector has a sign over the unit cube, the sign of a polar pair's radius.
    std::vector<Expr> conditions;
    // The sides of the selects the state was solved for (c or not c, in the uniforms).
    std::vector<Expr> sides;
};

// A pattern either does not apply (nullopt), or replaces the state by its successors (one per
// solution branch; none if it proves there is no solution), or fails with an error.
using PatternResult = std::optional<Result<std::vector<InversionState>>>;

struct InversionPattern {
    const char* name;
    std::function<PatternResult(const InversionState&)> apply;
};

using States = std::vector<InversionState>;

// The ordered pattern table (invert_patterns.cpp).
const std::vector<InversionPattern>& InversionPatterns();

// The vector patterns (invert_vector.cpp), documented there and in docs/symbolic.md.
PatternResult Piecewise(const InversionState& s);
PatternResult ScaledUnitVector(const InversionState& s);
PatternResult NormalizedVector(const InversionState& s);
PatternResult LinearVector(const InversionState& s);

// Helpers shared by the patterns: the uniforms of e not solved yet; the state with equation i
// replaced; the axis a vector is (-1 if none); the solution of g a = b by Cramer's rule.
std::uint64_t Unsolved(const InversionState& s, Expr e);
InversionState Replace(const InversionState& s, std::size_t i, std::vector<Equation> replacement);
int AxisOf(Expr v);
std::vector<Expr> Cramer(const ExprMatrix& g, const std::vector<Expr>& b);

// The solutions for uniform `u` of the scalar equation lhs(u) = rhs where lhs depends on no
// other unsolved uniform: peeling one operation at a time, quadratics in one atom with both
// roots. Fails naming the subexpression it could not peel.
Result<std::vector<Expr>> SolveScalar(Expr lhs, Expr rhs, Expr u);

// Constants for the periodic solutions of trigonometric equations: an angle is returned for
// each of these whole numbers of periods (enough for any angle range of width <= 4 pi that
// starts within a period of 0; the forward guard removes those outside the sampled range).
inline constexpr int kPeriods[] = {-1, 0, 1};

} // namespace aether::symbolic
