// The passes over integrator IR after lowering, each a function from IR to IR that returns the
// nodes it leaves alone (lower/integrator_mutator.h). They are listed, in order, in
// lower/pipeline.h.
#pragma once

#include "lower/integrator_ir.h"

namespace aether::lower {

// integrand(p) / p.pdf() as p's contribution (the runtime forms it from the throughput it
// memoized while sampling), also as a factor of a product, and c.weight times it as a
// weighted contribution (the weight evaluated only where the contribution is not 0).
void FuseContributions(ir::Integrator& integrator);

// Slices that may read the slots of the path they come from instead of copying them: a slice
// read within one expression, a combine candidate of a path the loop leaves unassigned, and
// `var d = p.slice(i, j)` where the rest of d's block neither assigns p nor returns d.
void SliceViews(ir::Integrator& integrator);

// combine's candidates whose strategies the compiler knows (lower/path_form.h): the pairing
// that lets weights evaluate only the slots where candidates differ.
void PairCandidates(ir::Integrator& integrator);

// Range loops whose trip count is small by construction (their end at most a path's or an
// array's size plus a constant, from a start no lower than a small constant) need not check for
// an interrupted render at each iteration: they end soon anyway.
void BoundLoops(ir::Integrator& integrator);

} // namespace aether::lower
