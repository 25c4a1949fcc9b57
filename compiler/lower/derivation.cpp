#include "lower/derivation.h"

#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <cmath>
#include <random>

namespace aether::lower {

using symbolic::Expr;

symbolic::Result<symbolic::PdfForm> PdfWithInverse(Expr output, Expr point,
                                                   const std::vector<Expr>& inverse) {
    symbolic::Result<symbolic::Density> density = symbolic::DeriveDensity(output, point);
    if (!density) {
        return density.error();
    }
    return symbolic::AssemblePdf(
        output, point, *density,
        symbolic::Inverse{{symbolic::Preimage{inverse}}, {"user-supplied"}});
}

std::optional<RoundTripFailure> VerifyInverse(const LoweredStrategy& strategy, Expr point,
                                              const std::vector<Expr>& inverse, int count) {
    // Parameters get fixed, moderate values: 0.5 for scalars, a tilted unit-scale vector, the
    // identity frame. A real inverse holds for all of them.
    symbolic::Bindings bindings;
    for (Expr p : strategy.parameters) {
        const symbolic::Shape shape = p->shape();
        symbolic::Value v;
        v.shape = shape;
        for (int i = 0; i < shape.Size(); ++i) {
            v[i] = shape.IsMatrix() ? (i % (shape.rows + 1) == 0 ? 1.0 : 0.0) : 0.5 + 0.1 * i;
        }
        bindings.parameters.emplace(p->name(), v);
    }
    std::mt19937_64 rng(20240611);
    // 1e-3 from the faces of the cube: polar and spherical maps lose their inverse at the
    // poles, where no round trip can be exact.
    std::uniform_real_distribution<double> uniform(1e-3, 1 - 1e-3);
    for (int n = 0; n < count; ++n) {
        bindings.uniforms.assign(size_t(strategy.uniformCount), 0.0);
        for (double& u : bindings.uniforms) {
            u = uniform(rng);
        }
        symbolic::Bindings back = bindings;
        back.parameters.insert_or_assign(point->name(),
                                         symbolic::Evaluate(strategy.output, bindings));
        RoundTripFailure result{bindings.uniforms, {}};
        bool ok = true;
        for (size_t j = 0; j < inverse.size(); ++j) {
            const double u = symbolic::EvaluateScalar(inverse[j], back);
            result.back.push_back(u);
            // 1e-6: far above the rounding of a double round trip, far below any real mismatch.
            ok = ok && std::abs(u - bindings.uniforms[j]) <= 1e-6;
        }
        if (!ok) {
            return result;
        }
    }
    return std::nullopt;
}

} // namespace aether::lower
