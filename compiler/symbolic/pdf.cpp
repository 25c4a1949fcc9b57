#include "symbolic/pdf.h"

#include "symbolic/context.h"
#include "symbolic/mutator.h"
#include "symbolic/ops.h"
#include "symbolic/range.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"
#include "symbolic/trace.h"

#include <algorithm>
#include <functional>
#include <span>
#include <unordered_map>

namespace aether::symbolic {
namespace {

Replacements Binding(Context& ctx, const Preimage& p) {
    Replacements r;
    for (std::size_t j = 0; j < p.u.size(); ++j) {
        r.emplace(ctx.Uniform(static_cast<int>(j)), p.u[j]);
    }
    return r;
}

Expr SquaredNorm(Expr v) {
    return v->shape().IsScalar() ? v * v : Dot(v, v);
}

bool Mentions(Expr e, Expr leaf, std::unordered_map<const Node*, bool>& memo) {
    if (e == leaf) {
        return true;
    }
    if (auto it = memo.find(e.get()); it != memo.end()) {
        return it->second;
    }
    bool found = false;
    for (Expr o : e->operands()) {
        found = found || Mentions(o, leaf, memo);
    }
    memo.emplace(e.get(), found);
    return found;
}

// Where e's form is defined: every factor of a denominator (a negative power's base) and every
// logarithm's argument that may vanish is non-zero. Factors come with abs and positive powers
// peeled off; those that do not depend on what `varies` says, that the range analysis proves
// non-zero, or that are exp (never 0 in the reals) are left out. Inside a select each side is
// checked only where it is taken.
class DefinedWhere {
public:
    explicit DefinedWhere(std::function<bool(Expr)> varies) : varies_(std::move(varies)) {}

    Expr Of(Expr e) {
        if (auto it = memo_.find(e.get()); it != memo_.end()) {
            return it->second;
        }
        Context& ctx = e->context();
        Expr defined = ctx.Bool(true);
        if (e->Is(NodeKind::Select)) {
            Expr c = e->operand(0);
            // A boolean select, not (!c || a) && (c || b): the C++ emitter writes a || b && c
            // without the parentheses that -Wparentheses asks for.
            defined = Select(c, Of(e->operand(1)), Of(e->operand(2)));
        } else {
            std::vector<Expr> vanishing;
            if (e->Is(NodeKind::Pow) && e->operand(1)->IsLiteral()
                && e->operand(1)->value() < Rational(0)) {
                Factor(e->operand(0), vanishing);
            }
            // log 0 = -inf makes a form undefined as a vanishing denominator does.
            if (e->Is(NodeKind::Log)) {
                Factor(e->operand(0), vanishing);
            } else if (e->Is(NodeKind::Log1p)) {
                Factor(Simplify(1 + e->operand(0)), vanishing);
            }
            for (Expr b : vanishing) {
                defined = And(defined, Ne(b, ctx.Literal(0)));
            }
            for (Expr o : e->operands()) {
                defined = And(defined, Of(o));
            }
        }
        defined = Simplify(defined);
        memo_.emplace(e.get(), defined);
        return defined;
    }

private:
    void Factor(Expr b, std::vector<Expr>& out) {
        if (b->Is(NodeKind::Mul)) {
            for (Expr f : b->operands()) {
                Factor(f, out);
            }
            return;
        }
        if (b->Is(NodeKind::Abs)) {
            Factor(b->operand(0), out);
            return;
        }
        if (b->Is(NodeKind::Pow) && b->operand(1)->IsLiteral()) {
            if (Rational(0) < b->operand(1)->value()) {
                Factor(b->operand(0), out);
            }
            return; // a negative power is 0 only where its own base is, checked there
        }
        if (b->IsLiteral(Rational(0))) {
            out.push_back(b); // 1 / 0 where a side of a select has no Jacobian (a point)
            return;
        }
        if (b->Is(NodeKind::Exp) || b->IsLiteral() || b->Is(NodeKind::Constant) || !varies_(b)
            || ranges_.IsPositive(b) || ranges_.IsNegative(b)) {
            return;
        }
        if (std::find(out.begin(), out.end(), b) == out.end()) {
            out.push_back(b);
        }
    }

    std::function<bool(Expr)> varies_;
    RangeAnalysis ranges_;
    std::unordered_map<const Node*, Expr> memo_;
};

// Finite wherever its leaves are: no negative power, logarithm or tangent inside.
bool FiniteForm(Expr e) {
    if ((e->Is(NodeKind::Pow) && e->operand(1)->IsLiteral() && e->operand(1)->value() < Rational(0))
        || e->Is(NodeKind::Log) || e->Is(NodeKind::Log1p) || e->Is(NodeKind::Tan)) {
        return false;
    }
    return std::all_of(e->operands().begin(), e->operands().end(), FiniteForm);
}

// c / X^k with X finite: where X vanishes the density is a plain pole (1 / sin(theta) at the
// poles of the (phi, theta) sphere), whose value there, inf, is its limit; nothing to guard.
bool PlainPole(Expr value, const std::function<bool(Expr)>& varies) {
    std::vector<Expr> factors;
    for (Expr f : value->Is(NodeKind::Mul) ? value->operands() : std::span<const Expr>(&value, 1)) {
        if (varies(f)) {
            factors.push_back(f);
        }
    }
    return factors.size() == 1 && factors[0]->Is(NodeKind::Pow)
           && factors[0]->operand(1)->IsLiteral() && factors[0]->operand(1)->value() < Rational(0)
           && FiniteForm(factors[0]->operand(0));
}

// A density's form is undefined where one of its denominators (or a logarithm's argument)
// vanishes: on a face of the unit cube that the map reaches only as a limit (Beckmann's
// log(1 - u0) and GGX's 1 / (1 - u0) at u0 = 1, which float rounding produces), or at the
// points that face maps to (the horizon z = 0 for a microfacet normal, x = -o for its
// reflection), where the form is 0 * inf. Those points have measure zero, so the density there
// is taken as 0, which is also the limit of the microfacet densities; elsewhere the value is
// unchanged.
Expr WhereDefined(Expr value, std::function<bool(Expr)> varies) {
    if (PlainPole(value, varies)) {
        return value->context().Bool(true);
    }
    return DefinedWhere(std::move(varies)).Of(value);
}

// A direction x lies on the unit sphere wherever a density in it is evaluated (its guard has
// passed), so tan^2 = 1 / z^2 - 1 = (1 - z^2) / z^2 is also (x^2 + y^2) / z^2. Near the pole
// 1 - z^2 cancels (1 - z of a float z near 1 has a relative error of ulp / (1 - z): 1e-3 for
// an alpha = 0.01 lobe) where the small components are exact to an ulp; towards the horizon
// 1 - z^2 is the accurate one (x^2 + y^2 rounds near 1, which exp(-tan^2 / alpha^2) amplifies).
// Each is taken on its side of z^2 = 1/2.
Replacements OnUnitSphere(Expr point) {
    Context& ctx = point->context();
    Replacements r;
    for (int i = 0; i < 3; ++i) {
        Expr xi = Index(point, i);
        Expr a = Index(point, (i + 1) % 3);
        Expr b = Index(point, (i + 2) % 3);
        Expr square = Pow(xi, ctx.Literal(2));
        Expr inverse = Pow(xi, ctx.Literal(-2));
        Expr sine = Select(Lt(ctx.Literal(1, 2), square), a * a + b * b, 1 - square);
        r.emplace(Simplify(inverse - 1), Simplify(sine * inverse));
        r.emplace(Simplify(1 - inverse), Simplify(-sine * inverse));
    }
    return r;
}

// For a direction x and a unit vector d (a frame's column), x.d - 1 = -|x - d|^2 / 2: near d
// the left side cancels (1 - x.d of a float x is off by ulp / (1 - x.d), the inverse of a narrow
// cone about d), the right side takes the small differences x - d, exact to an ulp; likewise
// x.(x + d) = |x + d|^2 / 2 near -d. Applied after simplification, which would expand the
// squares again.
class NearUnitVectors {
public:
    explicit NearUnitVectors(Expr point) : point_(point) {}

    Expr Of(Expr e) {
        if (auto it = memo_.find(e.get()); it != memo_.end()) {
            return it->second;
        }
        Expr r = Rewrite(e);
        if (!r) {
            std::vector<Expr> ops;
            bool changed = false;
            for (Expr o : e->operands()) {
                ops.push_back(Of(o));
                changed = changed || ops.back() != o;
            }
            r = changed ? Rebuild(e, std::move(ops)) : e;
        }
        memo_.emplace(e.get(), r);
        return r;
    }

private:
    // y with e = dot(point, y), or null.
    Expr PairedWithPoint(Expr e) {
        if (!e->Is(NodeKind::Dot)) {
            return Expr();
        }
        for (int k = 0; k < 2; ++k) {
            if (e->operand(static_cast<std::size_t>(k)) == point_) {
                return e->operand(static_cast<std::size_t>(1 - k));
            }
        }
        return Expr();
    }

    // A unit vector that does not depend on the point.
    bool UnitApart(Expr d) {
        return !Mentions(d, point_, mentions_) && Simplify(Dot(d, d))->IsLiteral(Rational(1));
    }

    // d with e = dot(point, d), d a unit vector that does not depend on the point.
    Expr UnitPartner(Expr e) {
        Expr d = PairedWithPoint(e);
        return d && UnitApart(d) ? d : Expr();
    }

    // x.(x + d) = |x + d|^2 / 2 for unit x and d: where x is near -d (a grazing reflection's
    // half vector) the left side is 1 + x.d, which cancels against the rounding of |x| = 1,
    // where the right side takes the small components of x + d as they are.
    Expr HalfVectorDot(Expr e) {
        Expr sum = PairedWithPoint(e);
        if (!sum || !UnitApart(Simplify(sum - point_))) {
            return Expr();
        }
        return e->context().Literal(1, 2) * Dot(sum, sum);
    }

    Expr Rewrite(Expr e) {
        if (Expr r = HalfVectorDot(e)) {
            return r;
        }
        if (!e->Is(NodeKind::Add) || e->arity() != 2) {
            return Expr();
        }
        Context& ctx = e->context();
        for (int k = 0; k < 2; ++k) {
            Expr c = e->operand(static_cast<std::size_t>(k));
            Expr t = e->operand(static_cast<std::size_t>(1 - k));
            if (c->IsLiteral(Rational(-1))) {
                if (Expr d = UnitPartner(t)) {
                    return ctx.Literal(-1, 2) * Dot(point_ - d, point_ - d);
                }
            }
            if (c->IsLiteral(Rational(1)) && t->Is(NodeKind::Mul) && t->arity() == 2
                && t->operand(0)->IsLiteral(Rational(-1))) {
                if (Expr d = UnitPartner(t->operand(1))) {
                    return ctx.Literal(1, 2) * Dot(point_ - d, point_ - d);
                }
            }
        }
        return Expr();
    }

    Expr point_;
    std::unordered_map<const Node*, bool> mentions_;
    std::unordered_map<const Node*, Expr> memo_;
};

} // namespace

Expr ForwardGuard(Expr output, Expr point, const Preimage& preimage,
                  const GuardTolerance& tolerance, bool sole) {
    // A ray's hit on a plane is the point its direction reaches: the round trip is checked on
    // the direction towards the point, where the tolerance means what it means for directions.
    // On the point itself it would scale with the distance over the cosine at the plane, which
    // in float rejects true preimages of grazing hits; and the preimage -d, which reaches the
    // same point backwards (t < 0), fails it.
    if (const std::optional<PlaneHit> hit = MatchPlaneHit(output)) {
        const Expr r = point - hit->origin;
        return ForwardGuard(hit->direction, r * Pow(Dot(r, r), Rational(-1, 2)), preimage,
                            tolerance, sole);
    }
    Context& ctx = output->context();
    Expr zero = ctx.Literal(0);
    Expr one = ctx.Literal(1);
    Expr guard = ctx.Bool(true);
    // The upper bound is written 0 < 1 - u (the same test for a double u): 1 - u then
    // simplifies with the preimage, 1 - (1 - e^Y) to e^Y, where u < 1 would fail as soon as
    // u rounds to 1 (Beckmann's tails, e^Y < 2^-53, are then counted as 0).
    const Expr slack = Simplify(Neg(ctx.Literal(tolerance.cubeSlack)));
    for (Expr u : preimage.u) {
        guard = And(guard, sole ? And(Le(slack, u), Le(slack, one - u))
                                : And(Le(zero, u), Lt(zero, one - u)));
    }
    // Sign conditions from the image's bounds: near a sign boundary (z -> 0 on a hemisphere)
    // a mirrored point passes any relative tolerance, so the sign is checked exactly.
    RangeAnalysis ranges;
    const int components = output->shape().IsScalar() ? 1 : output->shape().rows;
    for (int i = 0; i < components; ++i) {
        Expr c = output->shape().IsScalar() ? output : Simplify(Index(output, i));
        Expr x = output->shape().IsScalar() ? point : Index(point, i);
        const Interval bounds = ranges.Of(c);
        if (bounds.IsNonNegative()) {
            guard = And(guard, Le(zero, x));
        } else if (bounds.IsNonPositive()) {
            guard = And(guard, Le(x, zero));
        }
    }
    for (Expr c : preimage.conditions) {
        guard = And(guard, c);
    }
    // A side a < b or a <= b is checked as a - b <= slack (|a| + |b|), the slack the squared
    // tolerance (1e-6 in float, 1e-14 in double: a few ulps of the rounded preimage):
    // candidates on either side of a seam within it both count, a band far narrower than the
    // round trip's.
    const Expr sideSlack = ctx.Literal(tolerance.squared);
    for (Expr c : preimage.sides) {
        Expr side = Simplify(c);
        if (side->Is(NodeKind::Lt) || side->Is(NodeKind::Le)) {
            Expr a = side->operand(0);
            Expr b = side->operand(1);
            side = Le(a - b, sideSlack * (Abs(a) + Abs(b)));
        }
        guard = And(guard, side);
    }
    Expr residual = Substitute(output, Binding(ctx, preimage)) - point;
    return Simplify(And(guard, Le(SquaredNorm(residual),
                                  ctx.Literal(tolerance.squared) * (1 + SquaredNorm(point)))));
}

Result<PdfForm> DerivePdf(Expr output, Expr point, const GuardTolerance& tolerance, Expr accepted) {
    TracePhase("density");
    Result<Density> density = DeriveDensity(output, point);
    if (!density) {
        return density.error();
    }
    TracePhase("inverse");
    Result<Inverse> inverse = Invert(output, point);
    if (!inverse) {
        return inverse.error();
    }
    TracePhase("pdf");
    return AssemblePdf(output, point, *density, *inverse, tolerance, accepted);
}

PdfForm AssemblePdf(Expr output, Expr point, const Density& density, const Inverse& inverse,
                    const GuardTolerance& tolerance, Expr accepted) {
    Context& ctx = output->context();
    PdfForm form{Expr(), density, inverse, {}, {}, Expr()};
    std::vector<Expr> terms;
    const bool sole = inverse.preimages.size() == 1;
    std::unordered_map<const Node*, bool> mentionsPoint;
    const auto inPoint = [&](Expr e) { return Mentions(e, point, mentionsPoint); };
    const bool direction = density.measure == Measure::SolidAngle && point->shape().IsVector()
                           && point->shape().rows == 3;
    const Replacements onSphere = direction ? OnUnitSphere(point) : Replacements();
    // A condition on the value's components (wi.z > 0) is checked on the point's, exactly; one
    // that needs the uniforms, at each preimage.
    Expr acceptedInPoint;
    if (accepted) {
        Replacements components;
        const int n = output->shape().IsScalar() ? 1 : output->shape().rows;
        for (int i = 0; i < n; ++i) {
            components.emplace(n == 1 ? Simplify(output) : Simplify(Index(output, i)),
                               n == 1 ? point : Index(point, i));
        }
        const Expr c = Simplify(Substitute(accepted, components));
        if (c->uniformMask() == 0) {
            acceptedInPoint = c;
        }
    }
    for (const Preimage& p : inverse.preimages) {
        Expr value = Simplify(Substitute(density.factor, Binding(ctx, p)) * density.pointFactor);
        if (direction) {
            value = Simplify(Substitute(value, onSphere));
        }
        Expr guard = ForwardGuard(output, point, p, tolerance, sole);
        if (accepted) {
            guard = Simplify(And(guard, acceptedInPoint ? acceptedInPoint
                                                        : Substitute(accepted, Binding(ctx, p))));
        }
        form.guards.push_back(guard);
        terms.push_back(
            Select(And(form.guards.back(), WhereDefined(value, inPoint)), value, ctx.Literal(0)));
        form.densities.push_back(RewriteForAccuracy(value));
    }
    NearUnitVectors nearUnit(point);
    const auto forDirections = [&](Expr e) { return direction ? nearUnit.Of(e) : e; };
    form.pdf =
        RewriteForAccuracy(terms.empty() ? ctx.Literal(0) : forDirections(Simplify(Add(terms))));
    if (!form.densities.empty()
        && std::all_of(form.densities.begin(), form.densities.end(),
                       [&](Expr d) { return d == form.densities.front(); })) {
        const Expr value = form.densities.front();
        form.commonDensity = RewriteForAccuracy(
            forDirections(Simplify(Select(WhereDefined(value, inPoint), value, ctx.Literal(0)))));
    }
    const Expr atSample =
        accepted ? Simplify(Select(accepted, density.atSample, ctx.Literal(0))) : density.atSample;
    const Expr defined = WhereDefined(atSample, [](Expr e) { return e->uniformMask() != 0; });
    form.density.atSample = RewriteForAccuracy(
        defined->IsLiteral() ? atSample : Simplify(Select(defined, atSample, ctx.Literal(0))));
    for (Preimage& p : form.inverse.preimages) {
        for (Expr& u : p.u) {
            u = RewriteForAccuracy(direction ? forDirections(Simplify(Substitute(u, onSphere)))
                                             : u);
        }
    }
    return form;
}

} // namespace aether::symbolic
