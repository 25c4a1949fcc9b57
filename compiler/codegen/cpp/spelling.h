// What the emitters of Sample, PDF and Invert share: how a strategy's names, types,
// parameters, uniforms and packed values are spelled in the generated C++.
#pragma once

#include "codegen/cpp/cpp_emitter.h"
#include "codegen/cpp/expression_emitter.h"
#include "codegen/cpp/scalarize.h"

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace aether::codegen::cpp::detail {

inline constexpr const char* kComponents[] = {"x", "y", "z", "w"};

// A parameter's name in C++: as in the source unless it is a C++ keyword or a name the
// generated code uses itself, then with '_' appended.
std::string CppName(const std::string& name);
// The C++ type of a value of `shape`, by the aliases the header declares.
std::string TypeOf(symbolic::Shape shape);
// Up to four uniforms as a vector; more (a strategy with several choices) as an array.
std::string UniformType(int count);
// Parameters as C++ arguments: ", Float alpha, Vec3 wo"; those `unused` names are
// [[maybe_unused]] (a density that is constant on the support reads neither point nor all
// parameters).
std::string Arguments(const StrategyKernel& s,
                      const std::function<bool(const std::string&)>& unused = {});
// The spelling of the strategy's uniform dimension d.
std::string UniformText(const StrategyKernel& s, int d);
// Binds the parameters, the query point if asked, and the engine's uniforms of `branch` (none
// when it is null) to their spelling in the strategy's dimensions.
void BindLeaves(ExpressionEmitter& emitter, const StrategyKernel& s, const KernelBranch* branch,
                bool withPoint);
// The engine's index of the strategy's dimension d in branch b.
int EngineIndex(const KernelBranch& b, int d);
// A value of `count` scalars: "a" or "Vec2{a, b}".
std::string Pack(const std::vector<std::string>& parts);
// The components of a packed value named `name`: "name" or "name.x", "name.y".
std::string Unpack(const std::string& name, int count, int i);
std::string Join(const std::vector<std::string>& parts);
// A value of `shape` from its scalar components: "Vec3{a, b, c}" or "a".
std::string Construct(symbolic::Shape shape, const std::vector<std::string>& parts);
// A scalarized root, simplified (components of literal vectors fold away) and then rewritten
// for accuracy again, since simplifying may have undone some of those rewrites.
symbolic::Expr Prepare(symbolic::Expr scalar);
// The prepared scalar components of e (e itself when it is a scalar).
std::vector<symbolic::Expr> Components(Scalarizer& scalars, symbolic::Expr e);
std::vector<std::string> EmitAll(ExpressionEmitter& emitter,
                                 const std::vector<symbolic::Expr>& parts);

// The generated names of one strategy NAME and its C++ types.
struct Names {
    std::string camel, sample, sampleFn, pdfFn, pdfOnSupportFn, invertFn, maxPreimages, out,
        uniforms, args;
};
Names NamesOf(const StrategyKernel& s);
std::string SampleSignature(const Names& n);
std::string PdfSignature(const StrategyKernel& s, const Names& n);
std::string PdfOnSupportSignature(const StrategyKernel& s, const Names& n,
                                  const std::function<bool(const std::string&)>& unused = {});
std::string InvertSignature(const StrategyKernel& s, const Names& n);

std::size_t PreimageCount(const StrategyKernel& s); // over all branches
bool HasChoices(const StrategyKernel& s);
bool HasWarps(const StrategyKernel& s);

// What a sample does once its choices are made: the code of branch b, whose choices'
// probability is the C++ product `pmf` ("" without choices), indented by `indent`, numbering its
// temporaries from `temporaries` on (and leaving it past them).
using SampleLeaf = std::function<std::string(const KernelBranch& b, const std::string& pmf,
                                             const std::string& indent, int& temporaries)>;
// The strategy's choices as a tree of ifs, each drawn from the table of its weights (the
// strategy's uniforms are `u`), with `leaf` at the end of every branch.
std::string EmitChoiceTree(const StrategyKernel& s, Precision precision, int& temporaries,
                           const SampleLeaf& leaf);

// The definitions of SampleNAME, NAMEPDF, NAMEPDFOnSupport and InvertNAME, appended to `out`.
void EmitSample(const StrategyKernel& s, Precision precision, std::string& out);
void EmitPdf(const StrategyKernel& s, Precision precision, std::string& out);
void EmitPdfOnSupport(const StrategyKernel& s, Precision precision, std::string& out);
void EmitInvert(const StrategyKernel& s, Precision precision, std::string& out);

} // namespace aether::codegen::cpp::detail
