#include "lower/strategy_lowering_impl.h"

namespace aether::lower {

using strategy_lowering::Failure;
using strategy_lowering::Lowering;
using namespace frontend;
using symbolic::Expr;

Expr ChoiceProbability(const LoweredBranch& branch, symbolic::Context& context) {
    Expr p = context.Literal(1);
    for (const DiscreteChoice& c : branch.choices) {
        Expr total = context.Literal(0);
        for (Expr w : c.weights) {
            total = symbolic::Add(total, w);
        }
        // Weights that may all be 0 choose nothing: probability 0, not 0 / 0.
        Expr share = symbolic::Div(c.weights[size_t(c.outcome)], total);
        total = symbolic::Simplify(total);
        if (!(total->IsLiteral() && total->value().Sign() > 0)) {
            share = symbolic::Select(symbolic::Lt(context.Literal(0), total), share,
                                     context.Literal(0));
        }
        p = symbolic::Mul(p, share);
    }
    return symbolic::Simplify(p);
}

Expr Accepted(const LoweredBranch& branch) {
    const Expr forward = branch.cast ? branch.cast->forward : Expr();
    if (!forward || !branch.accepted) {
        return forward ? forward : branch.accepted;
    }
    return symbolic::And(branch.accepted, forward);
}

std::variant<LoweredStrategy, LoweringError>
LowerStrategy(const StrategyItem& strategy, const sema::LoadedModule& module,
              const sema::Semantics& semantics, symbolic::Context& context, SourceMap& sources) {
    try {
        return Lowering(module, semantics, context, sources).Run(strategy);
    } catch (const Failure& f) {
        return f.error;
    }
}

std::variant<std::vector<Expr>, LoweringError>
LowerInverse(const StrategyItem& strategy, const sema::LoadedModule& module,
             const sema::Semantics& semantics, Expr point, int uniformCount,
             symbolic::Context& context, SourceMap& sources) {
    try {
        return Lowering(module, semantics, context, sources)
            .RunInverse(strategy, point, uniformCount);
    } catch (const Failure& f) {
        return f.error;
    }
}

} // namespace aether::lower
