// SampleNAME: the choices drawn from tables of their weights in a tree of ifs, then the
// branch's map (through the tables it samples) and its density.
#include "codegen/cpp/spelling.h"
#include "symbolic/simplify.h"

#include <utility>

namespace aether::codegen::cpp::detail {

using symbolic::Expr;

namespace {

// The sample of one branch, once its choices are made (their probability is `pmf`, a C++
// product such as "pmf0 * pmf1", empty without choices): the value and its density.
std::string EmitSampleLeaf(const StrategyKernel& s, const KernelBranch& b, const std::string& pmf,
                           const std::string& indent, Precision precision, int& temporaries) {
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision, indent, temporaries);
    BindLeaves(emitter, s, &b, /*withPoint=*/false);
    // Each table warps its dimensions first; the map reads the warped values.
    std::string warps;
    std::string warpPdfs;
    for (std::size_t i = 0; i < b.warps.size(); ++i) {
        const KernelWarp& w = b.warps[i];
        const std::string name = "warp" + std::to_string(i);
        std::vector<std::string> u;
        for (int c = 0; c < w.count; ++c) {
            u.push_back(UniformText(s, w.dimension + c));
            emitter.BindUniform(EngineIndex(b, w.dimension + c), Unpack(name, w.count, c));
        }
        warps += indent + "Float " + name + "Pdf;\n" + indent + "const "
                 + (w.count == 1 ? std::string("Float") : "Vec" + std::to_string(w.count)) + " "
                 + name + " = " + CppName(w.table) + ".Sample(" + Pack(u) + ", &" + name
                 + "Pdf);\n";
        warpPdfs += name + "Pdf * ";
    }
    Scalarizer scalars;
    const std::vector<Expr> x = Components(scalars, b.output);
    for (Expr c : x) {
        emitter.CountUses(c);
    }
    Expr density;
    if (s.oneToOne) {
        density = Prepare(scalars.Scalar(b.form.density.atSample));
        emitter.CountUses(density);
    }
    const std::vector<std::string> xs = EmitAll(emitter, x);
    std::string code;
    if (s.oneToOne) {
        std::string pdf = (pmf.empty() ? "" : pmf + " * ") + warpPdfs + emitter.Emit(density);
        const std::string one = " * " + FloatLiteral(1, precision);
        if (density->IsLiteral(symbolic::Rational(1)) && pdf.size() > one.size()) {
            pdf.resize(pdf.size() - one.size()); // pmf0 * warp0Pdf, not pmf0 * warp0Pdf * 1.0f
        }
        code = warps + emitter.Statements() + indent + "return {" + Construct(s.OutputShape(), xs)
               + ", " + pdf + "};\n";
    } else {
        // Several preimages may reach x (the branches of a mixture overlap): the density at x
        // is their sum, which only the pdf knows. A sample this branch rejects has density 0
        // even where another branch's image reaches.
        std::string call = n.pdfFn + "(value";
        for (Expr p : s.parameters) {
            call += ", " + CppName(p->name());
        }
        std::string rejected;
        if (b.accepted) {
            const Expr accepted = Prepare(scalars.Scalar(b.accepted));
            emitter.CountUses(accepted);
            rejected = indent + "if (!(" + emitter.Emit(accepted) + ")) {\n" + indent
                       + "    return {value, 0};\n" + indent + "}\n";
        }
        code = warps + emitter.Statements() + indent + "const " + n.out
               + " value = " + Construct(s.OutputShape(), xs) + ";\n" + rejected + indent
               + "return {value, " + call + ")};\n";
    }
    temporaries = emitter.NextTemporary();
    return code;
}

// The choices of the branches `group` from the `depth`-th on, as a tree of ifs: at each node
// the choice the branches share there is drawn from the table of its weights.
std::string EmitSampleTree(const StrategyKernel& s, const std::vector<std::size_t>& group,
                           std::size_t depth, const std::string& pmf, const std::string& indent,
                           Precision precision, int& temporaries, const SampleLeaf& leaf) {
    const KernelBranch& first = s.branches[group.front()];
    if (first.choices.size() == depth) {
        return leaf(first, pmf, indent, temporaries);
    }
    const KernelChoice& site = first.choices[depth];
    const std::string d = std::to_string(depth);
    ExpressionEmitter emitter(precision, indent, temporaries);
    BindLeaves(emitter, s, nullptr, /*withPoint=*/false);
    std::vector<Expr> weights;
    for (Expr w : site.weights) {
        weights.push_back(Prepare(symbolic::Simplify(w)));
        emitter.CountUses(weights.back());
    }
    const std::vector<std::string> ws = EmitAll(emitter, weights);
    std::string table;
    for (const std::string& w : ws) {
        table += (table.empty() ? "" : ", ") + w;
    }
    std::string code = emitter.Statements();
    temporaries = emitter.NextTemporary();
    code += indent + "const Float choice" + d + "[" + std::to_string(ws.size()) + "] = {" + table
            + "};\n";
    code += indent + "Float pmf" + d + ";\n";
    code += indent + "const int item" + d + " = SampleDiscrete(choice" + d + ", "
            + UniformText(s, site.dimension) + ", &pmf" + d + ");\n";
    // The branches by the item they take here, in order.
    std::vector<std::pair<int, std::vector<std::size_t>>> children;
    for (std::size_t b : group) {
        const int item = s.branches[b].choices[depth].outcome;
        if (children.empty() || children.back().first != item) {
            children.push_back({item, {}});
        }
        children.back().second.push_back(b);
    }
    const std::string inner = indent + "    ";
    const std::string pmfHere = (pmf.empty() ? "" : pmf + " * ") + "pmf" + d;
    for (std::size_t i = 0; i < children.size(); ++i) {
        const bool last = i + 1 == children.size();
        code += indent + (i ? "} else " : "")
                + (last && i > 0
                       ? "{\n"
                       : "if (item" + d + " == " + std::to_string(children[i].first) + ") {\n");
        code += EmitSampleTree(s, children[i].second, depth + 1, pmfHere, inner, precision,
                               temporaries, leaf);
    }
    code += indent + "}\n";
    if (children.size() == 1) {
        // A choice of one item always takes it; the return only keeps compilers from warning.
        code += indent + "return {};\n";
    }
    return code;
}

} // namespace

std::string EmitChoiceTree(const StrategyKernel& s, Precision precision, int& temporaries,
                           const SampleLeaf& leaf) {
    std::vector<std::size_t> all;
    for (std::size_t b = 0; b < s.branches.size(); ++b) {
        all.push_back(b);
    }
    return EmitSampleTree(s, all, 0, "", "    ", precision, temporaries, leaf);
}

void EmitSample(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    int temporaries = 0;
    out += "// " + s.location + ": " + s.declaration + "\n";
    out += SampleSignature(n) + " {\n"
           + EmitChoiceTree(s, precision, temporaries,
                            [&](const KernelBranch& b, const std::string& pmf,
                                const std::string& indent,
                                int& t) { return EmitSampleLeaf(s, b, pmf, indent, precision, t); })
           + "}\n\n";
}

// The pdf: the sum over the branches of their choices' probability times their guarded density.

} // namespace aether::codegen::cpp::detail
