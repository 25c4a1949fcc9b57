// The inverter's vector patterns: piecewise alternatives, scaled unit vectors (ray-plane hits,
// reflection and refraction half vectors), normalized vectors and linear combinations of
// constant directions.
#include "symbolic/context.h"
#include "symbolic/derivative.h"
#include "symbolic/invert_state.h"
#include "symbolic/jacobian.h"
#include "symbolic/ops.h"
#include "symbolic/range.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <algorithm>
#include <bit>

namespace aether::symbolic {
namespace {

bool IsUnit(Expr v) {
    return Simplify(Dot(v, v))->IsLiteral(Rational(1));
}

// The selects on `condition` in e, mapped to their then and else sides.
void CollectSelects(Expr e, Expr condition, Replacements& thenSide, Replacements& elseSide) {
    if (e->Is(NodeKind::Select) && e->operand(0) == condition) {
        thenSide.emplace(e, e->operand(1));
        elseSide.emplace(e, e->operand(2));
    }
    for (Expr x : e->operands()) {
        CollectSelects(x, condition, thenSide, elseSide);
    }
}

// The first select in e, in pre-order (so the choice does not depend on hashing).
Expr FirstSelect(Expr e) {
    if (e->Is(NodeKind::Select)) {
        return e;
    }
    for (Expr x : e->operands()) {
        if (Expr found = FirstSelect(x)) {
            return found;
        }
    }
    return Expr();
}

// Whether e is real-analytic where it is defined (no piecewise node but abs, which is zero only
// where its operand is): then, unless it is constant, each of its level sets has measure zero.
bool Analytic(Expr e) {
    switch (e->kind()) {
    case NodeKind::Sign:
    case NodeKind::Min:
    case NodeKind::Max:
    case NodeKind::Select:
        return false;
    default:
        break;
    }
    if (e->shape().IsBool()) {
        return false;
    }
    return std::all_of(e->operands().begin(), e->operands().end(), Analytic);
}

// Whether `condition` holds only on a set of uniforms of measure zero: a == b with a - b an
// analytic function that varies with some unsolved uniform.
bool HoldsOnNullSet(const InversionState& s, Expr condition) {
    if (!condition->Is(NodeKind::Eq)) {
        return false;
    }
    Expr difference = Simplify(condition->operand(0) - condition->operand(1));
    const std::uint64_t unknowns = Unsolved(s, difference);
    if (unknowns == 0 || !Analytic(difference)) {
        return false;
    }
    Context& ctx = difference->context();
    for (int j = 0; j < 64; ++j) {
        if (((unknowns >> j) & 1) && !IsZero(Simplify(Differentiate(difference, ctx.Uniform(j))))) {
            return true;
        }
    }
    return false;
}

// Whether the side of a select on `condition` (then: taken = true) is reached only on a set of
// measure zero.
bool NullSide(const InversionState& s, Expr condition, bool taken) {
    if (condition->Is(NodeKind::Not)) {
        return NullSide(s, condition->operand(0), !taken);
    }
    if (condition->Is(NodeKind::Ne)) {
        return NullSide(s, Eq(condition->operand(0), condition->operand(1)), !taken);
    }
    return taken && HoldsOnNullSet(s, condition);
}

} // namespace

// select(c, a, b) = x: both sides are alternatives (piecewise hoisting), taken consistently in
// every equation that selects on the same condition; the forward guard keeps a preimage only
// where the forward map takes the side it was solved for.
PatternResult Piecewise(const InversionState& s) {
    for (const Equation& eq : s.equations) {
        Expr select = FirstSelect(eq.lhs);
        if (!select) {
            continue;
        }
        Expr condition = select->operand(0);
        Replacements thenSide;
        Replacements elseSide;
        for (const Equation& other : s.equations) {
            CollectSelects(other.lhs, condition, thenSide, elseSide);
        }
        States next;
        for (const Replacements* side : {&thenSide, &elseSide}) {
            InversionState n = s;
            n.negligible = s.negligible || NullSide(s, condition, side == &thenSide);
            // Where the pieces meet continuously (the concentric disk's diagonals) the other
            // side's candidate maps back within a float tolerance, so the side is checked at
            // the preimage too. Not where the other side has measure zero (b != 0 before
            // dividing by b): its points, the disk's centre, are reached through this side.
            if (!NullSide(s, condition, true) && !NullSide(s, condition, false)) {
                n.sides.push_back(side == &thenSide ? condition : Not(condition));
            }
            for (Equation& e : n.equations) {
                e.lhs = Substitute(e.lhs, *side);
                if (e.lhs->shape().IsScalar()) {
                    e.lhs = Simplify(e.lhs);
                }
            }
            next.push_back(std::move(n));
        }
        return Result<States>(std::move(next));
    }
    return std::nullopt;
}

// o + s h = x with h a unit vector (s any scalar, possibly 1): h = +-normalize(x - o). This is
// the ray-plane hit (h the direction, s the distance), a point on a sphere around o, and a
// microfacet reflection -wo + 2 (wo.h) h or refraction -eta wo + s h (h the half vector).
PatternResult ScaledUnitVector(const InversionState& s) {
    for (std::size_t i = 0; i < s.equations.size(); ++i) {
        const Equation& eq = s.equations[i];
        if (!eq.lhs->shape().IsVector()) {
            continue;
        }
        Context& ctx = eq.lhs->context();
        Expr offset = Zero(ctx, eq.lhs->shape());
        Expr scaled = eq.lhs;
        if (eq.lhs->Is(NodeKind::Add) && eq.lhs->arity() == 2) {
            for (int k = 0; k < 2; ++k) {
                if (IsConstant(eq.lhs->operand(static_cast<std::size_t>(k)))) {
                    offset = eq.lhs->operand(static_cast<std::size_t>(k));
                    scaled = eq.lhs->operand(static_cast<std::size_t>(1 - k));
                }
            }
        }
        if (!scaled->Is(NodeKind::Mul) && IsZero(offset)) {
            continue;
        }
        Expr h = scaled->Is(NodeKind::Mul) ? scaled->operands().back() : scaled;
        if (IsConstant(h) || !IsUnit(h)) {
            continue;
        }
        // The scale is then +-|x - o| with the same sign; it is a new equation unless it is a
        // function of h alone (the hit distance, 2 wo.h), which becomes a consistency check.
        Expr distance = Length(eq.rhs - offset);
        Expr direction = Normalize(eq.rhs - offset);
        Expr scale = scaled->Is(NodeKind::Mul)
                         ? Simplify(Mul(std::vector<Expr>(scaled->operands().begin(),
                                                          scaled->operands().end() - 1)))
                         : eq.lhs->context().Literal(1);
        // Where a component of h has a sign over the unit cube (a normal about +z), the
        // candidate direction must have it too: the two candidates differ exactly in sign, and
        // for a reflection (s = 2 wo.h) both map back to x, within a float tolerance near the
        // pole, whatever h the sampler can produce.
        RangeAnalysis ranges;
        std::vector<std::pair<int, int>> signs; // (component, +1 non-negative or -1)
        if (h->shape().IsVector()) {
            for (int k = 0; k < h->shape().rows; ++k) {
                const Interval bounds = ranges.Of(Simplify(Index(h, k)));
                if (bounds.IsNonNegative()) {
                    signs.emplace_back(k, 1);
                } else if (bounds.IsNonPositive()) {
                    signs.emplace_back(k, -1);
                }
            }
        }
        States next;
        for (int sign : {1, -1}) {
            Expr candidate = sign > 0 ? direction : -direction;
            std::vector<Equation> parts{{h, candidate}};
            if (!IsConstant(scale)) {
                parts.push_back({scale, sign > 0 ? distance : -distance});
            }
            next.push_back(Replace(s, i, parts));
            Expr zero = ctx.Literal(0);
            for (const auto& [k, positive] : signs) {
                Expr c = Index(candidate, k);
                next.back().conditions.push_back(positive > 0 ? Le(zero, c) : Le(c, zero));
            }
        }
        return Result<States>(std::move(next));
    }
    return std::nullopt;
}

// normalize(v) = x, where v has a constant component c along an axis w (a camera ray
// (a, b, 1)): v = lambda x with lambda = c / (x.w).
PatternResult NormalizedVector(const InversionState& s) {
    for (std::size_t i = 0; i < s.equations.size(); ++i) {
        const Equation& eq = s.equations[i];
        Expr l = eq.lhs;
        if (!l->shape().IsVector() || !l->Is(NodeKind::Mul) || l->arity() != 2) {
            continue;
        }
        Expr scale = l->operand(0);
        Expr v = l->operand(1);
        if (!(scale == Pow(Dot(v, v), Rational(-1, 2)))) {
            continue;
        }
        for (const LinearTerm& t : Linearize(v)) {
            const int axis = AxisOf(t.direction);
            if (axis >= 0 && IsConstant(t.coefficient) && !IsZero(t.coefficient)) {
                Expr lambda = t.coefficient / Index(eq.rhs, axis);
                return Result<States>(States{Replace(s, i, {{v, lambda * eq.rhs}})});
            }
        }
    }
    return std::nullopt;
}

// offset + sum_k c_k(u) w_k = x over constant directions w_k: the coefficients from the normal
// equations G c = W^T (x - offset), G = W^T W. Over the axes these are the components; over an
// orthonormal frame, G = I and this is the transpose (to_local); over two triangle edges it is
// the barycentric solve, whose coplanarity guard is the forward check (x must be reproduced).
PatternResult LinearVector(const InversionState& s) {
    for (std::size_t i = 0; i < s.equations.size(); ++i) {
        const Equation& eq = s.equations[i];
        if (!eq.lhs->shape().IsVector()) {
            continue;
        }
        std::vector<LinearTerm> terms = Linearize(Simplify(eq.lhs));
        if (std::popcount(Unsolved(s, eq.lhs)) < std::ssize(terms)
            && !std::all_of(terms.begin(), terms.end(),
                            [](const LinearTerm& t) { return AxisOf(t.direction) >= 0; })) {
            terms = RebaseAffine(std::move(terms));
        }
        Expr rest = eq.rhs;
        std::vector<LinearTerm> varying;
        for (const LinearTerm& t : terms) {
            if (IsConstant(t.coefficient)) {
                rest = rest - t.coefficient * t.direction;
            } else {
                varying.push_back(t);
            }
        }
        if (varying.empty() || varying.size() > static_cast<std::size_t>(eq.lhs->shape().rows)) {
            continue;
        }
        std::vector<Equation> scalars;
        bool axes = true;
        for (const LinearTerm& t : varying) {
            axes &= AxisOf(t.direction) >= 0;
        }
        if (axes) {
            for (const LinearTerm& t : varying) {
                scalars.push_back({t.coefficient, Simplify(Index(rest, AxisOf(t.direction)))});
            }
        } else {
            ExprMatrix g(varying.size());
            std::vector<Expr> b;
            for (std::size_t a = 0; a < varying.size(); ++a) {
                for (std::size_t c = 0; c < varying.size(); ++c) {
                    g[a].push_back(Simplify(Dot(varying[a].direction, varying[c].direction)));
                }
                b.push_back(Dot(varying[a].direction, rest));
            }
            const std::vector<Expr> solution = Cramer(g, b);
            for (std::size_t a = 0; a < varying.size(); ++a) {
                scalars.push_back({varying[a].coefficient, solution[a]});
            }
        }
        return Result<States>(States{Replace(s, i, scalars)});
    }
    return std::nullopt;
}

} // namespace aether::symbolic
