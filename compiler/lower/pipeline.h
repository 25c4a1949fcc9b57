// The compiler's passes after semantic analysis, in one flat list (as Halide's Lower.cpp):
// `aethc compile --print-passes` prints it, `--dump-after=PASS` prints the IR after a pass.
// compile, explain and render all run it: an integrator goes through every integrator pass
// (lower-integrator, then the IR-to-IR passes of lower/integrator_passes.h) before a back end
// prints it; a strategy through lower-strategy and derive-density (driver's derivation).
#pragma once

#include "frontend/diagnostics.h"
#include "lower/integrator_ir.h"
#include "sema/module_loader.h"
#include "sema/semantics.h"

#include <functional>
#include <optional>
#include <ostream>
#include <span>
#include <string>
#include <string_view>

namespace aether::lower {

enum class PassSubject : uint8_t { Integrator, Strategy };

struct Pass {
    std::string_view name;
    PassSubject subject;
    std::string_view description;
    // The integrator passes after lowering; null for the others (run where named).
    void (*run)(ir::Integrator&);
};

std::span<const Pass> Passes();
const Pass* FindPass(std::string_view name);

struct PipelineOptions {
    std::string dumpAfter; // a pass's name: print the IR after it to `dump`
    std::ostream* dump = nullptr;
};

// The module's integrator (named, or its only one) through every integrator pass.
std::optional<ir::Integrator>
RunIntegratorPasses(const sema::Program& program, const sema::LoadedModule& module,
                    const sema::Semantics& semantics, std::string_view name,
                    frontend::DiagnosticEngine& diags, const PipelineOptions& options = {});

} // namespace aether::lower
