#include "symbolic/pdf.h"

#include "symbolic/context.h"
#include "symbolic/ops.h"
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

Expr ForwardGuard(Expr output, Expr point, const Preimage& preimage) {
    Context& ctx = output->context();
    Expr zero = ctx.Literal(0);
    Expr one = ctx.Literal(1);
    Expr guard = ctx.Bool(true);
    for (Expr u : preimage.u) {
        guard = And(guard, And(Le(zero, u), Lt(u, one)));
    }
    const Rational tol2(1, 100000000000000); // (1e-7)^2
    Expr residual = Substitute(output, Binding(ctx, preimage)) - point;
    return Simplify(
        And(guard, Le(SquaredNorm(residual), ctx.Literal(tol2) * (1 + SquaredNorm(point)))));
}

Result<PdfForm> DerivePdf(Expr output, Expr point) {
    Result<Density> density = DeriveDensity(output, point);
    if (!density) {
        return density.error();
    }
    Result<Inverse> inverse = Invert(output, point);
    if (!inverse) {
        return inverse.error();
    }
    Context& ctx = output->context();
    std::vector<Expr> terms;
    for (const Preimage& p : inverse->preimages) {
        Expr value = Substitute(density->factor, Binding(ctx, p)) * density->pointFactor;
        terms.push_back(Select(ForwardGuard(output, point, p), Simplify(value), ctx.Literal(0)));
    }
    Expr pdf = terms.empty() ? ctx.Literal(0) : Simplify(Add(terms));
    return PdfForm{pdf, *density, *inverse};
}

} // namespace aether::symbolic
