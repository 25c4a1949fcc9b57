// The base class of passes that rewrite expressions (Halide's IRMutator): one virtual hook per
// node kind, generated from node_kinds.def. The default hook rewrites the operands and rebuilds
// the node only if one of them changed, so an untouched subtree comes back as the same node.
// Results are memoised per node, so shared subexpressions are visited once.
#pragma once

#include "symbolic/expr.h"

#include <unordered_map>
#include <vector>

namespace aether::symbolic {

// e with its operands replaced, through the canonicalising builder of e's kind.
Expr Rebuild(Expr e, std::vector<Expr> operands);

class Mutator {
public:
    virtual ~Mutator() = default;
    Expr Mutate(Expr e);

protected:
#define AETHER_NODE_KIND(name, arity)                                                              \
    virtual Expr Visit##name(Expr e) { return MutateOperands(e); }
#include "symbolic/node_kinds.def"
#undef AETHER_NODE_KIND

    Expr MutateOperands(Expr e);

private:
    Expr Dispatch(Expr e);
    std::unordered_map<const Node*, Expr> memo_;
};

} // namespace aether::symbolic
