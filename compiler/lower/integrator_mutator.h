// Rewrites of the integrator IR, as Halide's IRMutator: Mutate visits a node's children and
// returns the node itself where none of them changed, so a pass shares everything it leaves
// alone. A pass overrides the kinds it rewrites and calls the base for the rest.
#pragma once

#include "lower/integrator_ir.h"

namespace aether::lower::ir {

class Mutator {
public:
    virtual ~Mutator() = default;

    virtual ExprPtr Mutate(const ExprPtr& e);
    virtual StmtPtr Mutate(const StmtPtr& s);
    // The statements of a block, in order; the same vector's nodes where nothing changed.
    virtual Body MutateBody(const Body& body);

protected:
    // The node with its children mutated, the node itself where none changed.
    ExprPtr MutateOperands(const ExprPtr& e);
    StmtPtr MutateChildren(const StmtPtr& s);
};

// The statement with other operands or bodies, or the statement itself where they are the same.
StmtPtr WithChildren(const StmtPtr& s, std::vector<ExprPtr> operands, Body body, Body otherwise);

} // namespace aether::lower::ir
