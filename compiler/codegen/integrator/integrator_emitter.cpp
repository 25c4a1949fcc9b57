#include "codegen/integrator/integrator_emitter.h"

namespace aether::codegen {

std::optional<std::string> EmitIntegratorPlugin(const sema::Program&, std::string_view,
                                                frontend::DiagnosticEngine&) {
    return std::nullopt;
}

} // namespace aether::codegen
