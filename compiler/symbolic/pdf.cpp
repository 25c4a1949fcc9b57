#include "symbolic/pdf.h"

#include "symbolic/context.h"
#include "symbolic/ops.h"
#include "symbolic/range.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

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

} // namespace

Expr ForwardGuard(Expr output, Expr point, const Preimage& preimage,
                  const GuardTolerance& tolerance, bool sole) {
    Context& ctx = output->context();
    Expr zero = ctx.Literal(0);
    Expr one = ctx.Literal(1);
    Expr guard = ctx.Bool(true);
    for (Expr u : preimage.u) {
        guard = And(guard, And(Le(zero, u), sole ? Le(u, one) : Lt(u, one)));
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
    Expr residual = Substitute(output, Binding(ctx, preimage)) - point;
    return Simplify(And(guard, Le(SquaredNorm(residual),
                                  ctx.Literal(tolerance.squared) * (1 + SquaredNorm(point)))));
}

Result<PdfForm> DerivePdf(Expr output, Expr point, const GuardTolerance& tolerance) {
    Result<Density> density = DeriveDensity(output, point);
    if (!density) {
        return density.error();
    }
    Result<Inverse> inverse = Invert(output, point);
    if (!inverse) {
        return inverse.error();
    }
    return AssemblePdf(output, point, *density, *inverse, tolerance);
}

PdfForm AssemblePdf(Expr output, Expr point, const Density& density, const Inverse& inverse,
                    const GuardTolerance& tolerance) {
    Context& ctx = output->context();
    PdfForm form{Expr(), density, inverse, {}, {}};
    std::vector<Expr> terms;
    const bool sole = inverse.preimages.size() == 1;
    for (const Preimage& p : inverse.preimages) {
        Expr value = Simplify(Substitute(density.factor, Binding(ctx, p)) * density.pointFactor);
        form.guards.push_back(ForwardGuard(output, point, p, tolerance, sole));
        terms.push_back(Select(form.guards.back(), value, ctx.Literal(0)));
        form.densities.push_back(RewriteForAccuracy(value));
    }
    form.pdf = RewriteForAccuracy(terms.empty() ? ctx.Literal(0) : Simplify(Add(terms)));
    form.density.atSample = RewriteForAccuracy(density.atSample);
    for (Preimage& p : form.inverse.preimages) {
        for (Expr& u : p.u) {
            u = RewriteForAccuracy(u);
        }
    }
    return form;
}

} // namespace aether::symbolic
