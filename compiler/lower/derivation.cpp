#include "lower/derivation.h"

#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <cmath>
#include <random>

namespace aether::lower {

using symbolic::Expr;

namespace {

// Moderate, distinct parameter values: scalars 0.5, 0.6, ...; vectors that differ per
// parameter (so that triangle vertices are not all one point), normalised when declared unit;
// the identity for frames. A real inverse holds for all of them.
symbolic::Bindings ModerateParameters(const std::vector<Expr>& parameters) {
    symbolic::Bindings b;
    for (std::size_t k = 0; k < parameters.size(); ++k) {
        const Expr p = parameters[k];
        const symbolic::Shape shape = p->shape();
        symbolic::Value v{shape, {}};
        double norm2 = 0;
        for (int i = 0; i < shape.Size(); ++i) {
            if (shape.IsMatrix()) {
                v[i] = i % (shape.rows + 1) == 0 ? 1.0 : 0.0;
            } else if (shape.IsScalar()) {
                v[i] = 0.5 + 0.1 * double(k);
            } else {
                v[i] = 0.3 + 0.1 * double(i) + ((std::size_t(i) + k) % 3 == 0 ? 0.6 : 0.0);
                norm2 += v[i] * v[i];
            }
        }
        if (shape.IsVector() && p->payload().orthonormal) {
            for (int i = 0; i < shape.Size(); ++i) {
                v[i] /= std::sqrt(norm2);
            }
        }
        b.parameters.emplace(p->name(), v);
    }
    return b;
}

// Seeded points of the unit cube 1e-3 away from its faces: polar and spherical maps lose their
// inverse at the poles, where no round trip can be exact, and a point on a seam may
// legitimately have two preimages.
class InteriorSamples {
public:
    InteriorSamples(int dimension, std::uint64_t seed) : dimension_(dimension), rng_(seed) {}
    std::vector<double> Next() {
        std::vector<double> u(static_cast<std::size_t>(dimension_));
        for (double& x : u) {
            x = uniform_(rng_);
        }
        return u;
    }

private:
    int dimension_;
    std::mt19937_64 rng_;
    std::uniform_real_distribution<double> uniform_{1e-3, 1 - 1e-3};
};

} // namespace

symbolic::Result<symbolic::PdfForm> PdfWithInverse(Expr output, Expr point,
                                                   const std::vector<Expr>& inverse,
                                                   const symbolic::GuardTolerance& tolerance,
                                                   Expr accepted) {
    symbolic::Result<symbolic::Density> density = symbolic::DeriveDensity(output, point);
    if (!density) {
        return density.error();
    }
    return symbolic::AssemblePdf(
        output, point, *density,
        symbolic::Inverse{{symbolic::Preimage{inverse}}, {"user-supplied"}}, tolerance, accepted);
}

bool IsOneToOne(const LoweredStrategy& strategy, Expr point,
                const std::vector<symbolic::PdfForm>& forms) {
    if (forms.size() == 1 && forms.front().guards.size() == 1) {
        return true; // a sampled point's one candidate is its preimage
    }
    symbolic::Bindings b = ModerateParameters(strategy.parameters);
    for (const LoweredBranch& branch : strategy.branches) {
        InteriorSamples samples(int(branch.dimensions.size()), 20261213);
        for (int n = 0; n < 64; ++n) {
            b.uniforms = samples.Next();
            if (branch.accepted && symbolic::EvaluateScalar(branch.accepted, b) == 0) {
                continue; // a rejected sample has no density to compare
            }
            b.parameters.insert_or_assign(point->name(), symbolic::Evaluate(branch.output, b));
            int valid = 0;
            for (const symbolic::PdfForm& form : forms) {
                for (Expr g : form.guards) {
                    valid += symbolic::EvaluateScalar(g, b) != 0;
                }
            }
            if (valid != 1) {
                return false;
            }
        }
    }
    return true;
}

std::optional<RoundTripFailure> VerifyInverse(const LoweredStrategy& strategy, Expr point,
                                              const std::vector<Expr>& inverse, int count) {
    symbolic::Bindings bindings = ModerateParameters(strategy.parameters);
    InteriorSamples samples(strategy.uniformCount, 20240611);
    for (int n = 0; n < count; ++n) {
        bindings.uniforms = samples.Next();
        symbolic::Bindings back = bindings;
        back.parameters.insert_or_assign(point->name(),
                                         symbolic::Evaluate(strategy.Output(), bindings));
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
