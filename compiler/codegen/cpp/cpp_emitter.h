// The C++ backend: one header and one source per module. Each strategy NAME becomes
//   struct NAMESample { Out x; Float pdf; };
//   NAMESample SampleNAME(U u, parameters...);          x = f(u) and its density
//   Float NAMEPDF(Out x, parameters...);                 the density at any point
//   int InvertNAME(Out x, parameters..., U* u);          the preimages that pass the guard
// with NAME in CamelCase (pbrt's Sample.../...PDF/Invert... naming), Out and U the value types
// of the output and the uniforms in the chosen precision. Output is deterministic: the same
// input gives byte-identical files.
#pragma once

#include "codegen/cpp/expression_emitter.h"
#include "symbolic/pdf.h"

#include <string>
#include <vector>

namespace aether::codegen::cpp {

struct StrategyKernel {
    std::string name;        // as in the source: cosine_hemisphere
    std::string location;    // where it is defined: hemisphere.aeth:13
    std::string declaration; // its signature as written, for the comment
    int uniformCount = 0;
    std::vector<symbolic::Expr> parameters; // in declaration order
    symbolic::Expr output;
    symbolic::Expr point;
    symbolic::PdfForm form;
    bool oneToOne = false; // the density at the sample is the pdf at the sampled point
};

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
