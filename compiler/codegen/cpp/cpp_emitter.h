// The C++ backend: one header and one source per module. Each strategy NAME becomes
//   struct NAMESample { Out x; Float pdf; };
//   NAMESample SampleNAME(U u, parameters...);          x = f(u) and its density
//   Float NAMEPDF(Out x, parameters...);                 the density at any point
//   int InvertNAME(Out x, parameters..., U* u);          the preimages that pass the guard
// A strategy with discrete choices samples each choice from a table of its weights
// (kernel::SampleDiscrete) and then its branch's map; its pdf is the sum over the branches of
// the choices' probability times the branch's density, each 0 where the branch's guard fails.
// A table parameter (Table1D, Table2D: kernel::PiecewiseConstant1D/2D) warps the uniforms its
// sample draws; its density at the preimage's warped uniforms multiplies the branch's.
// with NAME in CamelCase (pbrt's Sample.../...PDF/Invert... naming), Out and U the value types
// of the output and the uniforms in the chosen precision. Output is deterministic: the same
// input gives byte-identical files.
#pragma once

#include "codegen/cpp/expression_emitter.h"
#include "lower/strategy_kernel.h"
#include "symbolic/pdf.h"

#include <map>
#include <string>
#include <vector>

namespace aether::codegen::cpp {

// What a strategy is to this back end: lower/strategy_kernel.h, which the strategy passes
// produce.
using lower::KernelBranch;
using lower::KernelChoice;
using lower::KernelWarp;
using lower::StrategyKernel;

struct ModuleKernels {
    std::string source;       // the .aeth file, as named on the command line
    std::string cppNamespace; // e.g. aeth::hemisphere
    std::string fileStem;     // the generated files are fileStem.h and fileStem.cpp
    std::vector<StrategyKernel> strategies;
};

struct CppFiles {
    std::string header;
    std::string source;
};

CppFiles EmitCpp(const ModuleKernels& module, Precision precision);

// snake_case to CamelCase: cosine_hemisphere -> CosineHemisphere.
std::string CamelCase(const std::string& name);

} // namespace aether::codegen::cpp
