// A strategy as the strategy passes leave it for a back end (lower/pipeline.h: lower-strategy,
// then derive-density): its name, signature and parameters, and per branch of its discrete
// choices the choices and table warps on the way, their probability, the continuous map and
// its pdf. Symbolic expressions only: a back end that prints it needs nothing of the syntax
// tree.
#pragma once

#include "lower/vertex_inputs.h"
#include "symbolic/pdf.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aether::lower {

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
    // A vertex strategy's ray cast (accepted then includes its forward condition), and the
    // branch where the ray reaches no surface: the vertex at infinity in its direction, of the
    // direction's density per unit solid angle (none where the direction has none).
    std::shared_ptr<const ConstantCall> cast;
    std::optional<symbolic::PdfForm> environment;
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
    std::optional<VertexInputs> vertex; // for a vertex strategy: what it reads of its path

    symbolic::Shape OutputShape() const { return point->shape(); }
};

} // namespace aether::lower
