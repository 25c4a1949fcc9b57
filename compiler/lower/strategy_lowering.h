// Lowering of a checked strategy to the symbolic engine: the body's lets, arithmetic, vector
// math, if-expressions and calls (of functions and other strategies, inlined) become one
// expression of the output in the uniforms u0, u1, ... and the strategy's parameters. The
// symbolic engine then derives the density and the inverse from that expression.
#pragma once

#include "frontend/ast.h"
#include "sema/module_loader.h"
#include "symbolic/context.h"
#include "symbolic/expr.h"

#include <string>
#include <variant>
#include <vector>

namespace aether::lower {

// Where each symbolic node came from: tags handed to the engine index this table, so that an
// error the engine reports about a subexpression can be shown at its source.
class SourceMap {
public:
    symbolic::SourceTag Add(frontend::SourceRange range) {
        ranges_.push_back(range);
        return ranges_.size() - 1;
    }
    frontend::SourceRange Range(symbolic::SourceTag tag) const { return ranges_.at(tag); }

private:
    std::vector<frontend::SourceRange> ranges_;
};

struct LoweredStrategy {
    symbolic::Expr output;
    int uniformCount = 0;
    std::vector<symbolic::Expr> parameters; // in declaration order
};

// A construct that lowering does not handle (yet or at all), at its place in the source.
struct LoweringError {
    frontend::SourceRange range;
    std::string message;
};

std::variant<LoweredStrategy, LoweringError> LowerStrategy(const frontend::StrategyItem& strategy,
                                                           const sema::LoadedModule& module,
                                                           symbolic::Context& context,
                                                           SourceMap& sources);

// The strategy's user-supplied inverse (`inverse (x: T) { ... }`, which it must have): the
// uniforms u0, u1, ... as expressions in `point`, which stands for the inverse's parameter.
std::variant<std::vector<symbolic::Expr>, LoweringError>
LowerInverse(const frontend::StrategyItem& strategy, const sema::LoadedModule& module,
             symbolic::Expr point, int uniformCount, symbolic::Context& context,
             SourceMap& sources);

} // namespace aether::lower
