// The scalar solver: lhs(u) = rhs for one unknown u.
#include "symbolic/context.h"
#include "symbolic/derivative.h"
#include "symbolic/invert_state.h"
#include "symbolic/mutator.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"
#include "symbolic/range.h"
#include "symbolic/rational_function.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace aether::symbolic {
namespace {

// The largest subexpressions containing u that are not polynomial structure (sums, products,
// non-negative integer powers), e.g. u and sin(u) in u + sin(u).
void CollectAtoms(Expr e, Expr u, std::vector<Expr>& atoms) {
    if (!DependsOn(e, u->index())) {
        return;
    }
    const bool polynomial =
        e->Is(NodeKind::Add) || e->Is(NodeKind::Mul)
        || (e->Is(NodeKind::Pow) && e->operand(1)->IsLiteral() && e->operand(1)->value().IsInteger()
            && !e->operand(1)->value().IsNegative());
    if (!polynomial) {
        if (std::find(atoms.begin(), atoms.end(), e) == atoms.end()) {
            atoms.push_back(e);
        }
        return;
    }
    for (Expr x : e->operands()) {
        CollectAtoms(x, u, atoms);
    }
}

// The k for which `angle` stays within [offset + k pi, offset + (k + 1) pi] over the unit cube,
// if it does: there sin (offset -pi/2) and cos (offset 0) are one-to-one, so one branch of
// asin or acos is the only candidate, instead of copies a period apart that every guard
// would then have to reject (theta = pi u of spherical angles).
std::optional<int> HalfTurn(Expr angle, double offset) {
    const Interval range = RangeAnalysis().Of(angle);
    if (!std::isfinite(range.lo) || !std::isfinite(range.hi)) {
        return std::nullopt;
    }
    constexpr double kSlack = 1e-12; // bounds of pi u are pi times exact bounds, rounded
    const double a = (range.lo - offset) / std::numbers::pi;
    const double b = (range.hi - offset) / std::numbers::pi;
    const double k = std::floor(a + kSlack);
    if (b > k + 1 + kSlack) {
        return std::nullopt;
    }
    return int(k);
}

std::vector<Expr> Periodic(Expr angle, Expr period) {
    std::vector<Expr> r;
    for (int k : kPeriods) {
        r.push_back(angle + k * period);
    }
    return r;
}

class ScalarSolver {
public:
    explicit ScalarSolver(Expr u) : u_(u), ctx_(u->context()) {}

    Result<std::vector<Expr>> Solve(Expr lhs, Expr rhs, int depth = 0) {
        lhs = Simplify(lhs);
        if (lhs == u_) {
            return std::vector<Expr>{Simplify(rhs)};
        }
        if (depth > 64) {
            return DerivationError::At(lhs, "the equation does not reduce");
        }
        if (lhs->Is(NodeKind::Add) || lhs->Is(NodeKind::Mul)) {
            const auto occurrences =
                std::count_if(lhs->operands().begin(), lhs->operands().end(),
                              [&](Expr x) { return DependsOn(x, u_->index()); });
            if (occurrences == 1) {
                return Peel(lhs, rhs, depth);
            }
        }
        std::vector<Expr> atoms;
        CollectAtoms(lhs, u_, atoms);
        if (atoms.size() != 1) {
            return DerivationError::At(lhs, "cannot solve for " + std::string("u")
                                                + std::to_string(u_->index())
                                                + ": it occurs inside several functions");
        }
        Expr atom = atoms.front();
        if (atom != lhs) {
            // lhs is a polynomial in the atom: degree 1 or 2, both roots.
            Result<std::vector<Expr>> roots = SolvePolynomial(lhs, rhs, atom);
            if (!roots) {
                return roots;
            }
            return SolveEach(atom, *roots, depth);
        }
        return Peel(lhs, rhs, depth);
    }

private:
    Result<std::vector<Expr>> SolveEach(Expr lhs, const std::vector<Expr>& rhss, int depth) {
        std::vector<Expr> all;
        for (Expr r : rhss) {
            Result<std::vector<Expr>> s = Solve(lhs, r, depth + 1);
            if (!s) {
                return s;
            }
            all.insert(all.end(), s->begin(), s->end());
        }
        return all;
    }

    // a t^2 + b t + c = rhs, t the atom, by the coefficients read off with a fresh symbol.
    Result<std::vector<Expr>> SolvePolynomial(Expr lhs, Expr rhs, Expr atom) {
        Expr t = ctx_.Parameter("$t");
        Expr p = Simplify(Substitute(lhs, {{atom, t}}) - rhs);
        Expr zero = ctx_.Literal(0);
        Expr c = SimplifyFully(Substitute(p, {{t, zero}}));
        Expr dp = Differentiate(p, t);
        Expr b = SimplifyFully(Substitute(dp, {{t, zero}}));
        Expr a = SimplifyFully(Substitute(Differentiate(dp, t), {{t, zero}}) / 2);
        Expr check = SimplifyFully(p - (a * Pow(t, Rational(2)) + b * t + c));
        if (!IsZero(check) || DependsOn(a, u_->index()) || DependsOn(b, u_->index())) {
            return DerivationError::At(lhs,
                                       "not a polynomial of degree at most 2 in " + ToString(atom));
        }
        if (IsZero(a)) {
            return std::vector<Expr>{Simplify(-c / b)};
        }
        if (IsZero(b)) {
            Expr r = Sqrt(-c / a);
            return std::vector<Expr>{Simplify(r), Simplify(-r)};
        }
        // Both roots, without cancellation: q = -(b + sgn(b) sqrt(b^2 - 4ac)) / 2, roots q/a
        // and c/q (sgn never 0, so q is 0 only when both roots are).
        Expr s = Select(Lt(b, zero), ctx_.Literal(-1), ctx_.Literal(1));
        Expr q = Simplify(-(b + s * Sqrt(b * b - 4 * a * c)) / 2);
        return std::vector<Expr>{Simplify(q / a), Simplify(c / q)};
    }

    Result<std::vector<Expr>> Peel(Expr lhs, Expr rhs, int depth) {
        const int j = u_->index();
        auto solveAll = [&](Expr inner, std::vector<Expr> rhss) {
            return SolveEach(inner, rhss, depth);
        };
        switch (lhs->kind()) {
        case NodeKind::Add:
        case NodeKind::Mul: {
            std::vector<Expr> with;
            std::vector<Expr> without;
            for (Expr x : lhs->operands()) {
                (DependsOn(x, j) ? with : without).push_back(x);
            }
            Expr inner = with.size() == 1 ? with.front() : Rebuild(lhs, with);
            Expr rest = Rebuild(lhs, without);
            // Guarded by the forward check where the factor is 0 (a division by 0 gives a
            // non-finite candidate, which the check rejects).
            return solveAll(inner, {lhs->Is(NodeKind::Add) ? rhs - rest : rhs / rest});
        }
        case NodeKind::Pow: {
            Expr base = lhs->operand(0);
            Expr exponent = lhs->operand(1);
            if (DependsOn(exponent, j)) {
                if (DependsOn(base, j)) {
                    break;
                }
                return solveAll(exponent, {Log(rhs) / Log(base)});
            }
            if (exponent->IsLiteral() && exponent->value().num() % 2 == 0) {
                // An even power loses the sign: both square roots (the sign guard is the
                // forward check).
                Expr root = Pow(Abs(rhs), *Div(Rational(1), exponent->value()));
                return solveAll(base, {root, -root});
            }
            return solveAll(base, {Pow(rhs, Pow(exponent, Rational(-1)))});
        }
        case NodeKind::Exp:
            return solveAll(lhs->operand(0), {Log(rhs)});
        case NodeKind::Log:
            return solveAll(lhs->operand(0), {Exp(rhs)});
        case NodeKind::Expm1:
            return solveAll(lhs->operand(0), {Log1p(rhs)});
        case NodeKind::Log1p:
            return solveAll(lhs->operand(0), {Expm1(rhs)});
        case NodeKind::Sin: {
            if (const auto k = HalfTurn(lhs->operand(0), -std::numbers::pi / 2)) {
                const Expr turns = *k * ctx_.Pi();
                return solveAll(lhs->operand(0),
                                {*k % 2 == 0 ? turns + Asin(rhs) : turns - Asin(rhs)});
            }
            std::vector<Expr> r = Periodic(Asin(rhs), 2 * ctx_.Pi());
            std::vector<Expr> mirrored = Periodic(ctx_.Pi() - Asin(rhs), 2 * ctx_.Pi());
            r.insert(r.end(), mirrored.begin(), mirrored.end());
            return solveAll(lhs->operand(0), r);
        }
        case NodeKind::Cos: {
            if (const auto k = HalfTurn(lhs->operand(0), 0)) {
                return solveAll(lhs->operand(0), {*k % 2 == 0 ? *k * ctx_.Pi() + Acos(rhs)
                                                              : (*k + 1) * ctx_.Pi() - Acos(rhs)});
            }
            std::vector<Expr> r = Periodic(Acos(rhs), 2 * ctx_.Pi());
            std::vector<Expr> mirrored = Periodic(-Acos(rhs), 2 * ctx_.Pi());
            r.insert(r.end(), mirrored.begin(), mirrored.end());
            return solveAll(lhs->operand(0), r);
        }
        case NodeKind::Tan:
            return solveAll(lhs->operand(0), Periodic(Atan(rhs), ctx_.Pi()));
        case NodeKind::Asin:
            return solveAll(lhs->operand(0), {Sin(rhs)});
        case NodeKind::Acos:
            return solveAll(lhs->operand(0), {Cos(rhs)});
        case NodeKind::Atan:
            return solveAll(lhs->operand(0), {Tan(rhs)});
        case NodeKind::Abs:
            return solveAll(lhs->operand(0), {rhs, -rhs});
        default:
            break;
        }
        return DerivationError::At(lhs, std::string("no inverse for ") + KindName(lhs->kind()));
    }

    Expr u_;
    Context& ctx_;
};

} // namespace

Result<std::vector<Expr>> SolveScalar(Expr lhs, Expr rhs, Expr u) {
    return ScalarSolver(u).Solve(lhs, rhs);
}

} // namespace aether::symbolic
