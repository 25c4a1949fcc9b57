// The integrator backend: an integrator of a checked program as the C++ source of a plugin
// (runtime/integrator/plugin.h) that `aethc render` compiles into a shared object.
#pragma once

#include "frontend/diagnostics.h"
#include "sema/module_loader.h"

#include <optional>
#include <string>
#include <string_view>

namespace aether::codegen {

// The plugin source for the integrator `name` of the program's first root module (an empty
// name: its only integrator). A missing or ambiguous integrator and constructs the backend
// cannot translate are errors at their source; the result is then empty.
std::optional<std::string> EmitIntegratorPlugin(const sema::Program& program, std::string_view name,
                                                frontend::DiagnosticEngine& diags);
// The same for one module of the program.
std::optional<std::string> EmitIntegratorPlugin(const sema::Program& program,
                                                const sema::LoadedModule& module,
                                                std::string_view name,
                                                frontend::DiagnosticEngine& diags);

// Whether the module defines an integrator.
bool DefinesIntegrator(const sema::LoadedModule& module);

} // namespace aether::codegen
