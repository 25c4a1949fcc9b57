// NAMEPDF: the sum over the branches of their choices' probability times their guarded
// densities (and the tables' densities at the warped preimages); NAMEPDFOnSupport.
#include "codegen/cpp/spelling.h"
#include "symbolic/ops.h"

#include <utility>

namespace aether::codegen::cpp::detail {

using symbolic::Expr;

namespace {

using Lookups = std::vector<std::pair<std::string, std::vector<Expr>>>; // table, warped u

// The tables' lookups of preimage k of branch b: each table at its dimensions' preimage
// uniforms, counted for the emitter.
Lookups WarpLookups(const KernelBranch& b, std::size_t k, Scalarizer& scalars,
                    ExpressionEmitter& emitter) {
    Lookups lookups;
    for (const KernelWarp& w : b.warps) {
        std::vector<Expr> u;
        for (int c = 0; c < w.count; ++c) {
            u.push_back(Prepare(scalars.Scalar(
                b.form.inverse.preimages[k].u[std::size_t(EngineIndex(b, w.dimension + c))])));
            emitter.CountUses(u.back());
        }
        lookups.emplace_back(w.table, std::move(u));
    }
    return lookups;
}

// The product of the tables' densities: "image.PDF(Vec2{...})".
std::string EmitLookups(const Lookups& lookups, ExpressionEmitter& emitter) {
    std::string text;
    for (const auto& [table, u] : lookups) {
        text += (text.empty() ? "" : " * ") + CppName(table) + ".PDF(" + Pack(EmitAll(emitter, u))
                + ")";
    }
    return text;
}

// With tables, term by term: each preimage that passes its guard adds its density times the

// tables' densities at its warped uniforms (a lookup the expressions cannot hold).

void EmitPdfWithWarps(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, nullptr, /*withPoint=*/true);
    Scalarizer scalars;
    struct Term {
        Expr guard, weight;
        Lookups lookups;
    };
    std::vector<Term> terms;
    for (const KernelBranch& b : s.branches) {
        for (std::size_t k = 0; k < b.form.guards.size(); ++k) {
            Term t{Prepare(scalars.Scalar(b.form.guards[k])),
                   Prepare(scalars.Scalar(symbolic::Mul(b.probability, b.form.densities[k]))),
                   {}};
            if (t.guard->IsLiteral(symbolic::Rational(0))) {
                continue;
            }
            emitter.CountUses(t.guard);
            emitter.CountUses(t.weight);
            t.lookups = WarpLookups(b, k, scalars, emitter);
            terms.push_back(std::move(t));
        }
    }
    // A table's density of 0 makes the term 0 even where the map's density is unbounded (the
    // poles of a latitude-longitude map), where the product would be 0 * inf.
    std::string body = "    Float pdf = 0;\n";
    for (const Term& t : terms) {
        const std::string lookups = EmitLookups(t.lookups, emitter);
        const std::string weight = t.weight->IsLiteral(symbolic::Rational(1))
                                       ? std::string()
                                       : " * " + emitter.Emit(t.weight);
        body += "    if (" + emitter.Emit(t.guard) + ") {\n        const Float warpDensity = "
                + lookups + ";\n        if (warpDensity > 0) {\n            pdf += warpDensity"
                + weight + ";\n        }\n    }\n";
    }
    out += PdfSignature(s, n) + " {\n" + emitter.Statements() + body + "    return pdf;\n}\n\n";
}

// The branch whose common density is the density on the support, or null: the branch of a
// strategy's only term, or the one branch of a one-to-one strategy (a point of its image has
// one preimage) whose candidate preimages all have the same density.
const KernelBranch* UnguardedBranch(const StrategyKernel& s) {
    const KernelBranch* found = nullptr;
    std::size_t terms = 0, live = 0;
    for (const KernelBranch& b : s.branches) {
        terms += b.form.guards.size();
        if (!b.form.guards.empty()) {
            found = &b;
            ++live;
        }
    }
    if (!found || !found->form.commonDensity) {
        return nullptr;
    }
    return terms == 1 || (live == 1 && s.oneToOne && found->warps.empty()) ? found : nullptr;
}

std::string CallArguments(const StrategyKernel& s) {
    std::string a = CppName(s.point->name());
    for (Expr p : s.parameters) {
        a += ", " + CppName(p->name());
    }
    return a;
}

} // namespace

// NAMEPDFOnSupport: the density of the point's one preimage without its guard (the caller
// vouches for what the guard tests); where the guards must tell which candidates are
// preimages (several terms of different densities, or of a map that is not one-to-one), it
// is NAMEPDF.
void EmitPdfOnSupport(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    const KernelBranch* b = UnguardedBranch(s);
    if (!b) {
        out += PdfOnSupportSignature(s, n) + " {\n    return " + n.pdfFn + "(" + CallArguments(s)
               + ");\n}\n\n";
        return;
    }
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, nullptr, /*withPoint=*/true);
    const auto unread = [&](const std::string& name) {
        return !emitter.Reads(name) && !s.tables.count(name);
    };
    Scalarizer scalars;
    if (b->warps.empty()) {
        const Expr pdf =
            Prepare(scalars.Scalar(symbolic::Mul(b->probability, b->form.commonDensity)));
        emitter.CountUses(pdf);
        const std::string value = emitter.Emit(pdf);
        out += PdfOnSupportSignature(s, n, unread) + " {\n" + emitter.Statements() + "    return "
               + value + ";\n}\n\n";
        return;
    }
    const Expr weight =
        Prepare(scalars.Scalar(symbolic::Mul(b->probability, b->form.densities.front())));
    emitter.CountUses(weight);
    const std::string density = EmitLookups(WarpLookups(*b, 0, scalars, emitter), emitter);
    const std::string factor =
        weight->IsLiteral(symbolic::Rational(1)) ? std::string() : " * " + emitter.Emit(weight);
    // As in NAMEPDF: a table's 0 is the term's 0 where the map's density is unbounded.
    out += PdfOnSupportSignature(s, n, unread) + " {\n" + emitter.Statements()
           + "    const Float warpDensity = " + density
           + ";\n    return warpDensity > 0 ? warpDensity" + factor + " : Float(0);\n}\n\n";
}

void EmitPdf(const StrategyKernel& s, Precision precision, std::string& out) {
    if (HasWarps(s)) {
        EmitPdfWithWarps(s, precision, out);
        return;
    }
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, nullptr, /*withPoint=*/true);
    Scalarizer scalars;
    std::vector<Expr> terms;
    for (const KernelBranch& b : s.branches) {
        terms.push_back(symbolic::Mul(b.probability, b.form.pdf));
    }
    const Expr pdf = Prepare(scalars.Scalar(symbolic::Add(terms)));
    emitter.CountUses(pdf);
    const std::string value = emitter.Emit(pdf);
    out += PdfSignature(s, n) + " {\n" + emitter.Statements() + "    return " + value + ";\n}\n\n";
}

} // namespace aether::codegen::cpp::detail
