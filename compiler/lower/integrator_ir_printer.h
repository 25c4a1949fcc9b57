// The integrator IR as text, for `aethc compile --dump-after=PASS` and for tests: one
// statement per line, nested bodies indented, locals as name.id (shadowing made visible),
// integrator parameters as `params.name`, path operations by their node kind.
#pragma once

#include "lower/integrator_ir.h"

#include <string>

namespace aether::lower::ir {

std::string Print(const Integrator& integrator);
std::string Print(const Integrator& integrator, const Expr& e);

} // namespace aether::lower::ir
