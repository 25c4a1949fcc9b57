#include "lower/pipeline.h"

#include "lower/integrator_ir_printer.h"
#include "lower/integrator_lowering.h"
#include "lower/integrator_passes.h"

#include <array>

namespace aether::lower {

namespace {

constexpr std::array<Pass, 7> kPasses = {{
    {"lower-strategy", PassSubject::Strategy,
     "a strategy's body as one symbolic expression per branch of its discrete choices", nullptr},
    {"derive-density", PassSubject::Strategy,
     "each branch's inverse (verified where given) and its density in the output's measure",
     nullptr},
    {"lower-integrator", PassSubject::Integrator,
     "an integrator as typed IR: names resolved by sema, paths and combine as nodes", nullptr},
    {"fuse-contributions", PassSubject::Integrator,
     "integrand(p) / p.pdf() as p's memoized contribution; weight * contribution fused",
     FuseContributions},
    {"slice-views", PassSubject::Integrator,
     "slices that can read their path's slots instead of copying them", SliceViews},
    {"pair-candidates", PassSubject::Integrator,
     "combine's candidates of known strategies: weights from the slots that differ",
     PairCandidates},
    {"bound-loops", PassSubject::Integrator,
     "range loops of a few iterations (up to a path's size) without the interrupt check",
     BoundLoops},
}};

} // namespace

std::span<const Pass> Passes() {
    return kPasses;
}

const Pass* FindPass(std::string_view name) {
    for (const Pass& p : kPasses) {
        if (p.name == name) {
            return &p;
        }
    }
    return nullptr;
}

std::optional<ir::Integrator>
RunIntegratorPasses(const sema::Program& program, const sema::LoadedModule& module,
                    const sema::Semantics& semantics, std::string_view name,
                    frontend::DiagnosticEngine& diags, const PipelineOptions& options) {
    std::optional<ir::Integrator> integrator =
        LowerIntegrator(program, module, semantics, name, diags);
    if (!integrator) {
        return std::nullopt;
    }
    for (const Pass& pass : kPasses) {
        if (pass.subject != PassSubject::Integrator) {
            continue;
        }
        if (pass.run) {
            pass.run(*integrator);
        }
        if (options.dump && pass.name == options.dumpAfter) {
            *options.dump << "; IR after " << pass.name << "\n" << ir::Print(*integrator);
        }
    }
    return integrator;
}

} // namespace aether::lower
