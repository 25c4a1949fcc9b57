// Questions the integrator passes ask of IR statements: whether they change a local, return
// it, or leave the loop they are in.
#pragma once

#include "lower/integrator_ir.h"

namespace aether::lower::ir {

// Assigning: an assignment to the variable (or its declaration). Mutating: also an append to
// it, a sample of it, or an append to it as an array.
enum class Change { Assigning, Mutating };

bool Changes(const Stmt& s, const Variable* v, Change change);
bool Changes(const Body& body, const Variable* v, Change change);
// Whether a statement returns the variable itself.
bool Returns(const Stmt& s, const Variable* v);
// Whether a loop body leaves its loop (break or continue outside loops of its own).
bool LeavesLoop(const Body& body);
// The locals an expression reads.
void LocalsRead(const Expr& e, std::vector<const Variable*>& out);

} // namespace aether::lower::ir
