// The integrator back end: integrator IR (lower/integrator_ir.h), after every pass of
// lower/pipeline.h, as the C++ source of a plugin (runtime/integrator/plugin.h) that
// `aethc render` compiles into a shared object. It prints the IR and only that: every error
// was found before it.
#pragma once

#include "lower/integrator_ir.h"

#include <string>

namespace aether::codegen {

std::string EmitIntegratorPlugin(const lower::ir::Integrator& integrator);

} // namespace aether::codegen
