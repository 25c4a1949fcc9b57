#include "symbolic/invert.h"

#include "symbolic/context.h"
#include "symbolic/invert_state.h"
#include "symbolic/ops.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"
#include "symbolic/trace.h"

#include <algorithm>
#include <bit>

namespace aether::symbolic {
namespace {

// More branches than any sampler needs (a trigonometric peel multiplies them by six); beyond
// this the strategy is rejected rather than compiled into a huge density.
constexpr std::size_t kMaxStates = 512;

// Plugs the solved uniforms into the equations and drops those left without unknowns: they
// are consistency conditions, which the forward-map guard checks for each preimage.
InversionState Settle(InversionState s, Context& ctx) {
    Replacements solved;
    for (const auto& [j, value] : s.solved) {
        solved.emplace(ctx.Uniform(j), value);
    }
    std::vector<Equation> open;
    for (Equation eq : s.equations) {
        eq.lhs = Substitute(eq.lhs, solved);
        // Scalar sides are simplified, which drops dependencies that cancel (0 * u1); vector
        // sides keep the structure the geometric patterns look for.
        if (eq.lhs->shape().IsScalar()) {
            eq.lhs = Simplify(eq.lhs);
        }
        if (!IsConstant(eq.lhs)) {
            open.push_back(eq);
        }
    }
    s.equations = std::move(open);
    return s;
}

} // namespace

Result<Inverse> Invert(Expr output, Expr point) {
    if (!(point->shape() == output->shape())) {
        return DerivationError::At(output, "the query point has another shape than the output");
    }
    const std::uint64_t mask = output->uniformMask();
    if (mask == 0) {
        return DerivationError::At(output, "the output does not depend on any uniform");
    }
    const int n = 64 - std::countl_zero(mask);
    Context& ctx = output->context();
    Inverse inverse;
    std::vector<InversionState> work{InversionState{{{output, point}}, {}, false, {}, {}}};
    std::size_t created = 1;
    while (!work.empty()) {
        InversionState s = Settle(std::move(work.back()), ctx);
        work.pop_back();
        if (s.equations.empty()) {
            Preimage p;
            Replacements solved;
            for (const auto& [j, value] : s.solved) {
                solved.emplace(ctx.Uniform(j), value);
            }
            for (Expr c : s.conditions) {
                p.conditions.push_back(Simplify(Substitute(c, solved)));
            }
            for (Expr c : s.sides) {
                p.sides.push_back(Simplify(Substitute(c, solved)));
            }
            for (int j = 0; j < n; ++j) {
                auto it = s.solved.find(j);
                if (it != s.solved.end()) {
                    p.u.push_back(Simplify(it->second));
                } else if ((mask >> j) & 1) {
                    if (s.negligible) {
                        break;
                    }
                    return DerivationError::At(ctx.Uniform(j),
                                               "this uniform is not determined by the output");
                } else {
                    p.u.push_back(ctx.Literal(0)); // unused by the strategy: any value will do
                }
            }
            // Two routes through the patterns may reach the same candidate (hash-consing makes
            // equal expressions the same node); it is one preimage, counted once.
            const bool seen = std::any_of(inverse.preimages.begin(), inverse.preimages.end(),
                                          [&](const Preimage& q) { return q.u == p.u; });
            if (p.u.size() == static_cast<std::size_t>(n) && !seen) {
                inverse.preimages.push_back(std::move(p));
            }
            continue;
        }
        bool applied = false;
        for (const InversionPattern& pattern : InversionPatterns()) {
            PatternResult r = pattern.apply(s);
            if (!r) {
                continue;
            }
            if (!*r) {
                if (s.negligible) {
                    applied = true; // dropped: a branch of probability zero
                    break;
                }
                return r->error();
            }
            if (std::find(inverse.patterns.begin(), inverse.patterns.end(), pattern.name)
                == inverse.patterns.end()) {
                inverse.patterns.push_back(pattern.name);
                Trace(TraceKind::Pattern, pattern.name);
            }
            created += (*r)->size();
            if (created > kMaxStates) {
                return DerivationError::At(output, "the inverse has too many branches");
            }
            for (const InversionState& next : **r) {
                work.push_back(next);
            }
            applied = true;
            break;
        }
        if (!applied && !s.negligible) {
            return DerivationError::At(s.equations.front().lhs,
                                       "no inversion pattern applies to this subexpression");
        }
    }
    return inverse;
}

} // namespace aether::symbolic
