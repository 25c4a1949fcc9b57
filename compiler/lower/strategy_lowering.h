// Lowering of a checked strategy to the symbolic engine: the body's lets, arithmetic, vector
// math, if-expressions and calls (of functions and other strategies, inlined) become one
// expression of the output in the uniforms u0, u1, ... and the strategy's parameters. The
// symbolic engine then derives the density and the inverse from that expression.
#pragma once

#include "frontend/ast.h"
#include "lower/vertex_inputs.h"
#include "sema/module_loader.h"
#include "sema/semantics.h"
#include "symbolic/context.h"
#include "symbolic/expr.h"

#include <map>
#include <memory>
#include <optional>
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

// A `choose(items, weights)` on a branch's way: the uniform dimension it draws, the items'
// weights (unnormalised; 1 each for a uniform choice), and the item this branch takes.
struct DiscreteChoice {
    int dimension = 0;
    std::vector<symbolic::Expr> weights;
    int outcome = 0;
    frontend::SourceRange range;
};

// `table.sample()` on a branch's way: the dimensions [dimension, dimension + count) it draws
// are warped by the table (a piecewise-constant density on [0, 1)^count) before the map
// uses them. The engine sees them as uniforms; the table's density multiplies the map's.
struct TableWarp {
    std::string table; // the parameter's name
    int dimension = 0;
    int count = 1;
    frontend::SourceRange range;
};

// One combination of discrete choices and the continuous map that follows from it. The map is
// written in u0, u1, ... for the engine: u_j stands for the strategy's uniform dimension
// dimensions[j] (choices draw dimensions of their own, and if-branches reuse theirs).
struct LoweredBranch {
    std::vector<DiscreteChoice> choices; // in the order drawn
    std::vector<TableWarp> warps;
    symbolic::Expr output;
    std::vector<int> dimensions;
    // The conjunction of the branch's require(condition)s, in the same uniforms; null without.
    symbolic::Expr accepted;
    // A vertex strategy's ray cast, whose record's point_from_ray is the output (null for
    // other strategies).
    std::shared_ptr<const ConstantCall> cast;
};

// What a sample of the branch must satisfy: its require(...)s and, in a vertex strategy, that
// its ray reaches the vertex going forward; null where nothing is required.
symbolic::Expr Accepted(const LoweredBranch& branch);

// The probability of a branch's choices: the product of w_outcome / sum(w) over them (0 for a
// choice whose weights are all 0, which Sample never takes).
symbolic::Expr ChoiceProbability(const LoweredBranch& branch, symbolic::Context& context);

struct LoweredStrategy {
    // One branch per combination of choices, in the order the choices' outcomes enumerate
    // (lexicographic); a strategy without choices has one branch and no choices.
    std::vector<LoweredBranch> branches;
    int uniformCount = 0;                   // dimensions drawn: the most any branch draws
    std::vector<symbolic::Expr> parameters; // in declaration order
    // The parameters that are tables, by name, with their dimension (1 or 2). In `parameters`
    // they are scalar placeholders that no expression uses.
    std::map<std::string, int> tables;
    // Set for a vertex strategy: its value is a Vertex (the position in the map), found by a ray
    // cast on every branch.
    std::optional<VertexInputs> vertex;

    bool HasChoices() const { return branches.size() > 1 || !branches.front().choices.empty(); }
    // The continuous map of a strategy without choices, in its own dimensions u0, u1, ...
    symbolic::Expr Output() const { return branches.front().output; }
};

// The number of combinations of discrete choices a strategy may have: each is one term of its
// density, so beyond this its pdf would be impractically slow; it is reported as an error.
inline constexpr std::size_t kMaxBranches = 256;

// A construct that lowering does not handle (yet or at all), at its place in the source.
struct LoweringError {
    frontend::SourceRange range;
    std::string message;
};

// `semantics` are the checker's tables for the program (sema/semantics.h): what the strategy's
// names and calls resolve to, and calls' arguments in parameter order.
std::variant<LoweredStrategy, LoweringError>
LowerStrategy(const frontend::StrategyItem& strategy, const sema::LoadedModule& module,
              const sema::Semantics& semantics, symbolic::Context& context, SourceMap& sources);

// The strategy's user-supplied inverse (`inverse (x: T) { ... }`, which it must have): the
// uniforms u0, u1, ... as expressions in `point`, which stands for the inverse's parameter.
std::variant<std::vector<symbolic::Expr>, LoweringError>
LowerInverse(const frontend::StrategyItem& strategy, const sema::LoadedModule& module,
             const sema::Semantics& semantics, symbolic::Expr point, int uniformCount,
             symbolic::Context& context, SourceMap& sources);

} // namespace aether::lower
