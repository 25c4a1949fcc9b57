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
#include "symbolic/pdf.h"

#include <map>
#include <string>
#include <vector>

namespace aether::codegen::cpp {

// A discrete choice on a branch's way: the uniform dimension it draws, its items' weights and
// the item the branch takes.
struct KernelChoice {
    int dimension = 0;
    std::vector<symbolic::Expr> weights;
    int outcome = 0;
};

// A table's sample on a branch's way: the dimensions [dimension, dimension + count) are
// warped by the table parameter `table` before the map reads them.
struct KernelWarp {
    std::string table;
    int dimension = 0;
    int count = 1;
};

// One combination of choices: its continuous map in the engine's uniforms u0, u1, ..., which
// stand for the strategy's dimensions `dimensions`, the probability of its choices, its pdf.
struct KernelBranch {
    std::vector<KernelChoice> choices;
    std::vector<KernelWarp> warps;
    symbolic::Expr probability;
    symbolic::Expr output;
    std::vector<int> dimensions;
    symbolic::PdfForm form;
    symbolic::Expr accepted; // its require(...)s in the engine's uniforms; null without
};

struct StrategyKernel {
    std::string name;        // as in the source: cosine_hemisphere
    std::string location;    // where it is defined: hemisphere.aeth:13
    std::string declaration; // its signature as written, for the comment
    int uniformCount = 0;
    std::vector<symbolic::Expr> parameters; // in declaration order
    std::map<std::string, int> tables;      // the parameters that are tables: their dimension
    symbolic::Expr point;
    std::vector<KernelBranch> branches; // one, without choices, for most strategies
    bool oneToOne = false; // the choices' probability times the density at the sample is the pdf

    symbolic::Shape OutputShape() const { return point->shape(); }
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
