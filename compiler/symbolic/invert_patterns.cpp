// The inverter's ordered pattern table, its scalar patterns (polar pairs, one unknown, linear
// systems) and the helpers the patterns share. Each entry recognises a shape of sub-equation
// and replaces it by simpler ones; the first applicable pattern wins, so the specific geometric
// patterns come before the generic linear and scalar ones.
#include "symbolic/context.h"
#include "symbolic/cost.h"
#include "symbolic/derivative.h"
#include "symbolic/invert_state.h"
#include "symbolic/ops.h"
#include "symbolic/range.h"
#include "symbolic/rational_function.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <algorithm>
#include <bit>
#include <numbers>

namespace aether::symbolic {

std::uint64_t Unsolved(const InversionState& s, Expr e) {
    std::uint64_t mask = e->uniformMask();
    for (const auto& [j, value] : s.solved) {
        mask &= ~(std::uint64_t{1} << j);
    }
    return mask;
}

// The state with equation i replaced by `replacement`.
InversionState Replace(const InversionState& s, std::size_t i, std::vector<Equation> replacement) {
    InversionState next = s;
    next.equations.erase(next.equations.begin() + static_cast<std::ptrdiff_t>(i));
    next.equations.insert(next.equations.end(), replacement.begin(), replacement.end());
    return next;
}

int AxisOf(Expr v) {
    if (!v->Is(NodeKind::MakeVector)) {
        return -1;
    }
    int axis = -1;
    for (std::size_t i = 0; i < v->arity(); ++i) {
        Expr c = v->operand(i);
        if (c->IsLiteral(Rational(1)) && axis < 0) {
            axis = static_cast<int>(i);
        } else if (!c->IsLiteral(Rational(0))) {
            return -1;
        }
    }
    return axis;
}

// Solves the symmetric system G a = b by Cramer's rule (sizes 1 to 3).
std::vector<Expr> Cramer(const ExprMatrix& g, const std::vector<Expr>& b) {
    Expr det = SimplifyFully(Determinant(g));
    std::vector<Expr> a;
    for (std::size_t k = 0; k < b.size(); ++k) {
        ExprMatrix m = g;
        for (std::size_t r = 0; r < b.size(); ++r) {
            m[r][k] = b[r];
        }
        a.push_back(Simplify(Determinant(m) / det));
    }
    return a;
}

namespace {

// The factor cos(theta) or sin(theta) of a product, and the rest of the product.
struct TrigFactor {
    Expr angle;
    Expr rest;
};

std::optional<TrigFactor> FindTrig(Expr e, NodeKind kind) {
    Context& ctx = e->context();
    if (e->Is(kind)) {
        return TrigFactor{e->operand(0), ctx.Literal(1)};
    }
    if (!e->Is(NodeKind::Mul)) {
        return std::nullopt;
    }
    for (std::size_t i = 0; i < e->arity(); ++i) {
        if (e->operand(i)->Is(kind)) {
            std::vector<Expr> rest;
            for (std::size_t j = 0; j < e->arity(); ++j) {
                if (j != i) {
                    rest.push_back(e->operand(j));
                }
            }
            return TrigFactor{e->operand(i)->operand(0), Mul(std::move(rest))};
        }
    }
    return std::nullopt;
}

// r cos(theta) = X, r sin(theta) = Y: r = hypot(X, Y), theta = atan2(Y, X) + 2 pi k (and, if r
// may be negative, r = -hypot, theta = atan2(-Y, -X) + 2 pi k). With r = 1 this is the sin/cos
// pair.
// Whether e is a number: literals and pi only.
bool IsNumber(Expr e) {
    if (e->Is(NodeKind::Parameter) || e->Is(NodeKind::Uniform) || e->Is(NodeKind::Wild)) {
        return false;
    }
    for (Expr x : e->operands()) {
        if (!IsNumber(x)) {
            return false;
        }
    }
    return true;
}

// When the sampled angle is a + b u_j, sweeping one full turn [start, start + 2 pi) as u_j
// goes over [0, 1), with start in (-pi, pi]: the angle of (x, y) in that range, from
// atan2 in (-pi, pi], as one expression. It replaces three periodic candidates (and their
// guards) by one, and no point on the seam is reached twice.
std::optional<Expr> AngleInSampledRange(Expr angle, Expr atan2) {
    if (std::popcount(angle->uniformMask()) != 1) {
        return std::nullopt;
    }
    Context& ctx = angle->context();
    Expr u = ctx.Uniform(std::countr_zero(angle->uniformMask()));
    Expr at0 = Simplify(Substitute(angle, {{u, ctx.Literal(0)}}));
    Expr at1 = Simplify(Substitute(angle, {{u, ctx.Literal(1)}}));
    if (!IsNumber(at0) || !IsNumber(at1) || !IsZero(Simplify(angle - (at0 + (at1 - at0) * u)))) {
        return std::nullopt;
    }
    const Expr sweep = Simplify(at1 - at0);
    Expr start;
    if (IsZero(Simplify(sweep - 2 * ctx.Pi()))) {
        start = at0;
    } else if (IsZero(Simplify(sweep + 2 * ctx.Pi()))) {
        start = at1;
    } else {
        return std::nullopt;
    }
    RangeAnalysis ranges;
    const Interval s = ranges.Of(start);
    if (!(s.lo == s.hi && s.lo > -std::numbers::pi && s.lo <= std::numbers::pi)) {
        return std::nullopt;
    }
    return Simplify(Select(Lt(atan2, start), atan2 + 2 * ctx.Pi(), atan2));
}

PatternResult PolarPair(const InversionState& s) {
    for (std::size_t a = 0; a < s.equations.size(); ++a) {
        const Equation& ea = s.equations[a];
        if (!ea.lhs->shape().IsScalar()) {
            continue;
        }
        const auto c = FindTrig(Simplify(ea.lhs), NodeKind::Cos);
        if (!c) {
            continue;
        }
        for (std::size_t b = 0; b < s.equations.size(); ++b) {
            const Equation& eb = s.equations[b];
            if (b == a || !eb.lhs->shape().IsScalar()) {
                continue;
            }
            const auto sn = FindTrig(Simplify(eb.lhs), NodeKind::Sin);
            if (!sn || sn->angle != c->angle || sn->rest != c->rest) {
                continue;
            }
            Context& ctx = ea.lhs->context();
            Expr x = ea.rhs;
            Expr y = eb.rhs;
            Expr hyp = Sqrt(x * x + y * y);
            InversionState base = s;
            base.equations.clear();
            for (std::size_t k = 0; k < s.equations.size(); ++k) {
                if (k != a && k != b) {
                    base.equations.push_back(s.equations[k]);
                }
            }
            States next;
            RangeAnalysis ranges;
            const bool nonNegative = ranges.IsNonNegative(c->rest);
            for (int sign : {1, -1}) {
                if (sign < 0 && nonNegative) {
                    break;
                }
                Expr angle = sign > 0 ? Atan2(y, x) : Atan2(-y, -x);
                // The sign of r at the preimage decides the branch: solving r(u) = -hypot may
                // square the sign away (sqrt(u0) = -h / R), and the image of the wrong branch,
                // -x, passes a float round trip near the centre.
                InversionState branch = base;
                if (!IsConstant(c->rest)) {
                    Expr zero = ctx.Literal(0);
                    branch.conditions.push_back(sign > 0 ? Le(zero, c->rest) : Lt(c->rest, zero));
                }
                if (const auto wrapped = AngleInSampledRange(c->angle, angle)) {
                    InversionState n = branch;
                    if (!IsConstant(c->rest)) {
                        n.equations.push_back({c->rest, sign > 0 ? hyp : -hyp});
                    }
                    n.equations.push_back({c->angle, *wrapped});
                    next.push_back(std::move(n));
                    continue;
                }
                for (int k : kPeriods) {
                    InversionState n = branch;
                    if (!IsConstant(c->rest)) {
                        n.equations.push_back({c->rest, sign > 0 ? hyp : -hyp});
                    }
                    n.equations.push_back({c->angle, Simplify(angle + k * 2 * ctx.Pi())});
                    next.push_back(std::move(n));
                }
            }
            return Result<States>(std::move(next));
        }
    }
    return std::nullopt;
}

std::vector<int> Indices(std::uint64_t mask) {
    std::vector<int> r;
    for (int j = 0; j < 64; ++j) {
        if ((mask >> j) & 1) {
            r.push_back(j);
        }
    }
    return r;
}

// The scalar equation with one unknown and the cheapest left side, solved for all roots.
PatternResult SingleUnknown(const InversionState& s) {
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < s.equations.size(); ++i) {
        const Equation& eq = s.equations[i];
        if (eq.lhs->shape().IsScalar() && std::popcount(Unsolved(s, eq.lhs)) == 1
            && (!best || Cost(eq.lhs) < Cost(s.equations[*best].lhs))) {
            best = i;
        }
    }
    if (!best) {
        return std::nullopt;
    }
    const Equation& eq = s.equations[*best];
    const int j = std::countr_zero(Unsolved(s, eq.lhs));
    Expr u = eq.lhs->context().Uniform(j);
    Result<std::vector<Expr>> roots = SolveScalar(eq.lhs, eq.rhs, u);
    if (!roots) {
        return Result<States>(roots.error());
    }
    States next;
    for (Expr root : *roots) {
        InversionState n = Replace(s, *best, {});
        n.solved[j] = root;
        next.push_back(std::move(n));
    }
    return Result<States>(std::move(next));
}

// Scalar equations linear in two or three unknowns with constant coefficients (and none with a
// single unknown): Cramer's rule.
PatternResult LinearSystem(const InversionState& s) {
    std::uint64_t mask = 0;
    for (const Equation& eq : s.equations) {
        mask |= Unsolved(s, eq.lhs);
    }
    const std::vector<int> unknowns = Indices(mask);
    if (unknowns.size() < 2 || unknowns.size() > 3) {
        return std::nullopt;
    }
    ExprMatrix a;
    std::vector<Expr> b;
    std::vector<std::size_t> used;
    for (std::size_t i = 0; i < s.equations.size() && a.size() < unknowns.size(); ++i) {
        const Equation& eq = s.equations[i];
        if (!eq.lhs->shape().IsScalar()) {
            continue;
        }
        Context& ctx = eq.lhs->context();
        std::vector<Expr> row;
        Replacements zero;
        for (int j : unknowns) {
            row.push_back(SimplifyFully(Differentiate(eq.lhs, ctx.Uniform(j))));
            zero.emplace(ctx.Uniform(j), ctx.Literal(0));
        }
        Expr c = Simplify(Substitute(eq.lhs, zero));
        std::vector<Expr> terms{c};
        bool linear = IsConstant(c);
        for (std::size_t k = 0; k < unknowns.size(); ++k) {
            linear &= IsConstant(row[k]);
            terms.push_back(row[k] * ctx.Uniform(unknowns[k]));
        }
        if (!linear || !IsZero(SimplifyFully(eq.lhs - Add(terms)))) {
            continue;
        }
        a.push_back(row);
        b.push_back(eq.rhs - c);
        used.push_back(i);
    }
    if (a.size() < unknowns.size() || IsZero(SimplifyFully(Determinant(a)))) {
        return std::nullopt;
    }
    const std::vector<Expr> solution = Cramer(a, b);
    InversionState n;
    n.solved = s.solved;
    for (std::size_t i = 0; i < s.equations.size(); ++i) {
        if (std::find(used.begin(), used.end(), i) == used.end()) {
            n.equations.push_back(s.equations[i]);
        }
    }
    for (std::size_t k = 0; k < unknowns.size(); ++k) {
        n.solved[unknowns[k]] = solution[k];
    }
    return Result<States>(States{std::move(n)});
}

} // namespace

const std::vector<InversionPattern>& InversionPatterns() {
    static const std::vector<InversionPattern> table = {
        {"piecewise", Piecewise},
        {"scaled-unit-vector", ScaledUnitVector},
        {"normalized-vector", NormalizedVector},
        {"linear-vector", LinearVector},
        {"polar-pair", PolarPair},
        {"single-unknown", SingleUnknown},
        {"linear-system", LinearSystem},
    };
    return table;
}

} // namespace aether::symbolic
