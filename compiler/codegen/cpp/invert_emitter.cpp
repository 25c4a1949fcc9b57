// InvertNAME: the preimages of every branch that pass their guards, with the choices'
// dimensions in their items' intervals and the tables' dimensions unwarped.
#include "codegen/cpp/spelling.h"
#include "symbolic/ops.h"

namespace aether::codegen::cpp::detail {

using symbolic::Expr;

namespace {

// The dimensions of a preimage of branch b: the engine's u_j at dimensions[j], the middle of
// each choice's interval of the unit line at its dimension (where SampleDiscrete takes that
// item), 0 at the dimensions the branch does not draw.
std::vector<Expr> StrategyUniforms(const StrategyKernel& s, const KernelBranch& b,
                                   const std::vector<Expr>& u) {
    symbolic::Context& ctx = s.point->context();
    std::vector<Expr> all(std::size_t(s.uniformCount), ctx.Literal(0));
    for (std::size_t j = 0; j < b.dimensions.size(); ++j) {
        all[std::size_t(b.dimensions[j])] = u[j];
    }
    for (const KernelChoice& c : b.choices) {
        Expr before = ctx.Literal(0);
        Expr total = ctx.Literal(0);
        for (std::size_t i = 0; i < c.weights.size(); ++i) {
            if (int(i) < c.outcome) {
                before = symbolic::Add(before, c.weights[i]);
            }
            total = symbolic::Add(total, c.weights[i]);
        }
        const Expr half =
            symbolic::Mul(ctx.Literal(symbolic::Rational(1, 2)), c.weights[std::size_t(c.outcome)]);
        all[std::size_t(c.dimension)] = symbolic::Div(symbolic::Add(before, half), total);
    }
    return all;
}

} // namespace

void EmitInvert(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, nullptr, /*withPoint=*/true);
    Scalarizer scalars;
    std::vector<Expr> guards;
    std::vector<std::vector<Expr>> preimages;
    std::vector<const KernelBranch*> branches;
    for (const KernelBranch& b : s.branches) {
        for (std::size_t k = 0; k < b.form.guards.size(); ++k) {
            // A branch of probability 0 (an item of weight 0) has no preimage: no u takes it.
            const Expr taken =
                b.choices.empty()
                    ? b.form.guards[k]
                    : symbolic::And(b.form.guards[k],
                                    symbolic::Lt(s.point->context().Literal(0), b.probability));
            const Expr guard = Prepare(scalars.Scalar(taken));
            if (guard->IsLiteral(symbolic::Rational(0))) {
                continue; // a branch no point reaches (u outside the unit cube)
            }
            branches.push_back(&b);
            guards.push_back(guard);
            emitter.CountUses(guards.back());
            preimages.emplace_back();
            for (Expr u : StrategyUniforms(s, b, b.form.inverse.preimages[k].u)) {
                preimages.back().push_back(Prepare(scalars.Scalar(u)));
                emitter.CountUses(preimages.back().back());
            }
        }
    }
    std::string body = "    int n = 0;\n";
    for (std::size_t k = 0; k < guards.size(); ++k) {
        const std::string guard = emitter.Emit(guards[k]);
        std::vector<std::string> u = EmitAll(emitter, preimages[k]);
        // A table's dimensions: its inverse of the warped values.
        std::string unwarp;
        for (std::size_t i = 0; i < branches[k]->warps.size(); ++i) {
            const KernelWarp& w = branches[k]->warps[i];
            const std::string name = "unwarped" + std::to_string(i);
            std::vector<std::string> warped;
            for (int c = 0; c < w.count; ++c) {
                warped.push_back(u[std::size_t(w.dimension + c)]);
                u[std::size_t(w.dimension + c)] = Unpack(name, w.count, c);
            }
            unwarp += "        const "
                      + (w.count == 1 ? std::string("Float") : "Vec" + std::to_string(w.count))
                      + " " + name + " = " + CppName(w.table) + ".Invert(" + Pack(warped) + ");\n";
        }
        body += "    if (" + guard + ") {\n" + unwarp + "        u[n++] = "
                + (u.size() == 1 ? u.front() : n.uniforms + "{" + Join(u) + "}") + ";\n    }\n";
    }
    out += InvertSignature(s, n) + " {\n" + emitter.Statements() + body + "    return n;\n}\n\n";
}

} // namespace aether::codegen::cpp::detail
