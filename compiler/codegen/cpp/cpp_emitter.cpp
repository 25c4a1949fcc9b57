#include "codegen/cpp/cpp_emitter.h"

#include "codegen/cpp/scalarize.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"
#include "symbolic/simplify.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace aether::codegen::cpp {

using symbolic::Expr;
using symbolic::Shape;

namespace {

const char* const kComponents[] = {"x", "y", "z", "w"};

// A parameter's name in C++: as in the source unless it is a C++ keyword or a name the
// generated code uses itself, then with '_' appended.
std::string CppName(const std::string& name) {
    static const std::set<std::string> reserved = {
        // Names of the generated code.
        "u", "n", "value", "Float", "Vec2", "Vec3", "Vec4", "Mat3", "Table1D", "Table2D", "pdf",
        "warpDensity", "kPi", "SafeSqrt", "SafeAsin", "SafeAcos", "Sign", "std", "aether",
        // C++ keywords that are identifiers in the language.
        "alignas", "alignof", "and", "asm", "auto", "bitand", "bitor", "bool", "break", "case",
        "catch", "char", "class", "compl", "concept", "const", "consteval", "constexpr",
        "constinit", "continue", "co_await", "co_return", "co_yield", "decltype", "default",
        "delete", "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern",
        "false", "float", "for", "friend", "goto", "if", "inline", "int", "long", "mutable",
        "namespace", "new", "noexcept", "not", "nullptr", "operator", "or", "private", "protected",
        "public", "register", "requires", "return", "short", "signed", "sizeof", "static", "struct",
        "switch", "template", "this", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "while", "xor"};
    // Temporaries are t0, t1, ...; choice tables, their probabilities and items choice0,
    // pmf0, item0, ...; tables' samples, densities and inverses warp0, warp0Pdf, unwarped0.
    const auto numbered = [&](const std::string& prefix) {
        return name.size() > prefix.size() && name.compare(0, prefix.size(), prefix) == 0
               && std::all_of(name.begin() + std::ptrdiff_t(prefix.size()), name.end(),
                              [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    };
    const bool generated = numbered("t") || numbered("choice") || numbered("pmf")
                           || numbered("item") || numbered("warp") || numbered("unwarped")
                           || (name.size() > 7 && name.compare(0, 4, "warp") == 0
                               && name.compare(name.size() - 3, 3, "Pdf") == 0);
    return reserved.count(name) || generated ? name + "_" : name;
}

// The C++ type of a value of `shape`, by the aliases the header declares.
std::string TypeOf(Shape shape) {
    if (shape.IsScalar()) {
        return "Float";
    }
    if (shape.IsVector() && shape.rows <= 4) {
        return "Vec" + std::to_string(shape.rows);
    }
    if (shape.IsMatrix() && shape.rows == 3) {
        return "Mat3";
    }
    throw std::logic_error("emit: no C++ type for " + shape.ToString());
}

// Up to four uniforms as a vector; more (a strategy with several choices) as an array.
std::string UniformType(int count) {
    if (count > 4) {
        return "std::array<Float, " + std::to_string(count) + ">";
    }
    return count == 1 ? "Float" : "Vec" + std::to_string(count);
}

// Parameters as C++ arguments: ", Float alpha, Vec3 wo".
std::string Arguments(const StrategyKernel& s) {
    std::string a;
    for (Expr p : s.parameters) {
        if (const auto table = s.tables.find(p->name()); table != s.tables.end()) {
            a += ", const Table" + std::to_string(table->second) + "D& " + CppName(p->name());
            continue;
        }
        const std::string type = TypeOf(p->shape());
        a += ", " + (p->shape().IsMatrix() ? "const " + type + "&" : type) + " "
             + CppName(p->name());
    }
    return a;
}

// The spelling of the strategy's uniform dimension d.
std::string UniformText(const StrategyKernel& s, int d) {
    if (s.uniformCount > 4) {
        return "u[" + std::to_string(d) + "]";
    }
    return s.uniformCount == 1 ? std::string("u") : std::string("u.") + kComponents[d];
}

// Binds the parameters, the query point if asked, and the engine's uniforms of `branch` (none
// when it is null) to their spelling in the strategy's dimensions.
void BindLeaves(ExpressionEmitter& emitter, const StrategyKernel& s, const KernelBranch* branch,
                bool withPoint) {
    if (branch) {
        for (std::size_t j = 0; j < branch->dimensions.size(); ++j) {
            emitter.BindUniform(int(j), UniformText(s, branch->dimensions[j]));
        }
    }
    for (Expr p : s.parameters) {
        emitter.BindParameter(p->name(), CppName(p->name()));
    }
    if (withPoint) {
        emitter.BindParameter(s.point->name(), CppName(s.point->name()));
    }
}

// The engine's index of the strategy's dimension d in branch b.
int EngineIndex(const KernelBranch& b, int d) {
    const auto it = std::find(b.dimensions.begin(), b.dimensions.end(), d);
    if (it == b.dimensions.end()) {
        throw std::logic_error("emit: a table's dimension is not one of its branch's");
    }
    return int(it - b.dimensions.begin());
}

// A value of `count` scalars: "a" or "Vec2{a, b}".
std::string Pack(const std::vector<std::string>& parts) {
    if (parts.size() == 1) {
        return parts.front();
    }
    std::string s = "Vec" + std::to_string(parts.size()) + "{";
    for (std::size_t i = 0; i < parts.size(); ++i) {
        s += (i ? ", " : "") + parts[i];
    }
    return s + "}";
}

// The components of a packed value named `name`: "name" or "name.x", "name.y".
std::string Unpack(const std::string& name, int count, int i) {
    return count == 1 ? name : name + "." + kComponents[i];
}

std::string Join(const std::vector<std::string>& parts) {
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        s += (i ? ", " : "") + parts[i];
    }
    return s;
}

// A value of `shape` from its scalar components: "Vec3{a, b, c}" or "a".
std::string Construct(Shape shape, const std::vector<std::string>& parts) {
    if (parts.size() == 1) {
        return parts.front();
    }
    std::string s = TypeOf(shape) + "{";
    for (std::size_t i = 0; i < parts.size(); ++i) {
        s += (i ? ", " : "") + parts[i];
    }
    return s + "}";
}

// A scalarized root, simplified (components of literal vectors fold away) and then rewritten
// for accuracy again, since simplifying may have undone some of those rewrites.
Expr Prepare(Expr scalar) {
    return symbolic::RewriteForAccuracy(symbolic::Simplify(scalar));
}

std::vector<Expr> Components(Scalarizer& scalars, Expr e) {
    if (e->shape().IsScalar()) {
        return {Prepare(scalars.Scalar(e))};
    }
    std::vector<Expr> parts;
    for (int i = 0; i < e->shape().rows; ++i) {
        parts.push_back(Prepare(scalars.Component(e, i)));
    }
    return parts;
}

std::vector<std::string> EmitAll(ExpressionEmitter& emitter, const std::vector<Expr>& parts) {
    std::vector<std::string> texts;
    for (Expr p : parts) {
        texts.push_back(emitter.Emit(p));
    }
    return texts;
}

struct Names {
    std::string camel, sample, sampleFn, pdfFn, invertFn, maxPreimages, out, uniforms, args;
};

Names NamesOf(const StrategyKernel& s) {
    Names n;
    n.camel = CamelCase(s.name);
    n.sample = n.camel + "Sample";
    n.sampleFn = "Sample" + n.camel;
    n.pdfFn = n.camel + "PDF";
    n.invertFn = "Invert" + n.camel;
    n.maxPreimages = "k" + n.camel + "MaxPreimages";
    n.out = TypeOf(s.OutputShape());
    n.uniforms = UniformType(s.uniformCount);
    n.args = Arguments(s);
    return n;
}

std::string SampleSignature(const Names& n) {
    return n.sample + " " + n.sampleFn + "(" + n.uniforms + " u" + n.args + ")";
}
std::string PdfSignature(const StrategyKernel& s, const Names& n) {
    return "Float " + n.pdfFn + "(" + n.out + " " + CppName(s.point->name()) + n.args + ")";
}
std::string InvertSignature(const StrategyKernel& s, const Names& n) {
    return "int " + n.invertFn + "(" + n.out + " " + CppName(s.point->name()) + n.args + ", "
           + n.uniforms + "* u)";
}

std::size_t PreimageCount(const StrategyKernel& s) {
    std::size_t n = 0;
    for (const KernelBranch& b : s.branches) {
        n += b.form.inverse.preimages.size();
    }
    return n;
}

bool HasChoices(const StrategyKernel& s) {
    return s.branches.size() > 1 || !s.branches.front().choices.empty();
}

void EmitDeclarations(const StrategyKernel& s, std::string& out) {
    const Names n = NamesOf(s);
    out += "// " + s.location + ": " + s.declaration + "\n";
    // The density at each preimage (once each): x[2] / pi, not the guarded sum; with choices,
    // each branch's after the items it takes and their probability.
    for (const KernelBranch& b : s.branches) {
        std::string prefix = "// density: ";
        if (!b.choices.empty()) {
            std::string items;
            for (const KernelChoice& c : b.choices) {
                items += (items.empty() ? "" : ", ") + std::to_string(c.outcome);
            }
            prefix = "// items " + items + " (probability " + symbolic::ToString(b.probability)
                     + "): density ";
        }
        std::vector<std::string> densities;
        for (Expr d : b.form.densities) {
            const std::string text = symbolic::ToString(d);
            if (std::find(densities.begin(), densities.end(), text) == densities.end()) {
                densities.push_back(text);
            }
        }
        for (const std::string& d : densities) {
            out += prefix + d + "\n";
        }
    }
    out += "struct " + n.sample + " {\n    " + n.out + " x;\n    Float pdf;\n};\n";
    out += SampleSignature(n) + ";\n";
    out += PdfSignature(s, n) + ";\n";
    out +=
        "inline constexpr int " + n.maxPreimages + " = " + std::to_string(PreimageCount(s)) + ";\n";
    out += "// Writes at most " + n.maxPreimages + " preimages to u; returns how many.\n";
    out += InvertSignature(s, n) + ";\n\n";
}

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
        // is their sum, which only the pdf knows.
        std::string call = n.pdfFn + "(value";
        for (Expr p : s.parameters) {
            call += ", " + CppName(p->name());
        }
        code = warps + emitter.Statements() + indent + "const " + n.out
               + " value = " + Construct(s.OutputShape(), xs) + ";\n" + indent + "return {value, "
               + call + ")};\n";
    }
    temporaries = emitter.NextTemporary();
    return code;
}

// The choices of the branches `group` from the `depth`-th on, as a tree of ifs: at each node
// the choice the branches share there is drawn from the table of its weights.
std::string EmitSampleTree(const StrategyKernel& s, const std::vector<std::size_t>& group,
                           std::size_t depth, const std::string& pmf, const std::string& indent,
                           Precision precision, int& temporaries) {
    const KernelBranch& first = s.branches[group.front()];
    if (first.choices.size() == depth) {
        return EmitSampleLeaf(s, first, pmf, indent, precision, temporaries);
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
                               temporaries);
    }
    code += indent + "}\n";
    if (children.size() == 1) {
        // A choice of one item always takes it; the return only keeps compilers from warning.
        code += indent + "return {};\n";
    }
    return code;
}

void EmitSample(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    std::vector<std::size_t> all;
    for (std::size_t b = 0; b < s.branches.size(); ++b) {
        all.push_back(b);
    }
    int temporaries = 0;
    out += "// " + s.location + ": " + s.declaration + "\n";
    out += SampleSignature(n) + " {\n"
           + EmitSampleTree(s, all, 0, "", "    ", precision, temporaries) + "}\n\n";
}

// The pdf: the sum over the branches of their choices' probability times their guarded density.
bool HasWarps(const StrategyKernel& s) {
    return std::any_of(s.branches.begin(), s.branches.end(),
                       [](const KernelBranch& b) { return !b.warps.empty(); });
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
        std::vector<std::pair<std::string, std::vector<Expr>>> lookups; // table, warped u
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
            for (const KernelWarp& w : b.warps) {
                std::vector<Expr> u;
                for (int c = 0; c < w.count; ++c) {
                    u.push_back(Prepare(scalars.Scalar(b.form.inverse.preimages[k].u[std::size_t(
                        EngineIndex(b, w.dimension + c))])));
                    emitter.CountUses(u.back());
                }
                t.lookups.emplace_back(w.table, std::move(u));
            }
            terms.push_back(std::move(t));
        }
    }
    // A table's density of 0 makes the term 0 even where the map's density is unbounded (the
    // poles of a latitude-longitude map), where the product would be 0 * inf.
    std::string body = "    Float pdf = 0;\n";
    for (const Term& t : terms) {
        std::string lookups;
        for (const auto& [table, u] : t.lookups) {
            lookups += (lookups.empty() ? "" : " * ") + CppName(table) + ".PDF("
                       + Pack(EmitAll(emitter, u)) + ")";
        }
        const std::string weight = t.weight->IsLiteral(symbolic::Rational(1))
                                       ? std::string()
                                       : " * " + emitter.Emit(t.weight);
        body += "    if (" + emitter.Emit(t.guard) + ") {\n        const Float warpDensity = "
                + lookups + ";\n        if (warpDensity > 0) {\n            pdf += warpDensity"
                + weight + ";\n        }\n    }\n";
    }
    out += PdfSignature(s, n) + " {\n" + emitter.Statements() + body + "    return pdf;\n}\n\n";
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

std::string Preamble(const ModuleKernels& module, Precision precision) {
    return std::string("// Generated by aethc from ") + module.source + " ("
           + (precision == Precision::F32 ? "f32" : "f64")
           + "). Do not edit: edit the .aeth file and recompile.\n";
}

} // namespace

std::string CamelCase(const std::string& name) {
    std::string s;
    bool upper = true;
    for (const char c : name) {
        if (c == '_') {
            upper = true;
            continue;
        }
        s += upper ? static_cast<char>(std::toupper(static_cast<unsigned char>(c))) : c;
        upper = false;
    }
    return s;
}

CppFiles EmitCpp(const ModuleKernels& module, Precision precision) {
    const std::string f = precision == Precision::F32 ? "float" : "double";
    CppFiles files;
    std::string& h = files.header;
    h = Preamble(module, precision);
    const bool usesTables = std::any_of(module.strategies.begin(), module.strategies.end(),
                                        [](const StrategyKernel& s) { return !s.tables.empty(); });
    h += "#pragma once\n\n#include \"math/kernel.h\"\n";
    if (usesTables) {
        h += "#include \"math/piecewise_constant.h\"\n";
    }
    h += "\nnamespace " + module.cppNamespace + " {\n\n";
    h += "using Float = " + f + ";\n";
    h += "using Vec2 = aether::kernel::Types<Float>::Vec2;\n";
    h += "using Vec3 = aether::kernel::Types<Float>::Vec3;\n";
    h += "using Vec4 = aether::kernel::Vec4<Float>;\n";
    h += "using Mat3 = aether::kernel::Mat3<Float>;\n";
    if (usesTables) {
        h += "using Table1D = aether::kernel::PiecewiseConstant1D<Float>;\n";
        h += "using Table2D = aether::kernel::PiecewiseConstant2D<Float>;\n";
    }
    h += "\n";
    for (const StrategyKernel& s : module.strategies) {
        EmitDeclarations(s, h);
    }
    h += "} // namespace " + module.cppNamespace + "\n";

    std::string& c = files.source;
    c = Preamble(module, precision);
    c += "#include \"" + module.fileStem + ".h\"\n\n#include <algorithm>\n#include <cmath>\n\n";
    c += "namespace " + module.cppNamespace + " {\n\n";
    c += "using aether::kernel::SafeAcos;\nusing aether::kernel::SafeAsin;\n";
    c += "using aether::kernel::SafeSqrt;\nusing aether::kernel::Sign;\n";
    if (std::any_of(module.strategies.begin(), module.strategies.end(), HasChoices)) {
        c += "using aether::kernel::SampleDiscrete;\n";
    }
    c += "[[maybe_unused]] constexpr Float kPi = aether::kernel::kPi<Float>;\n\n";
    for (const StrategyKernel& s : module.strategies) {
        EmitSample(s, precision, c);
        EmitPdf(s, precision, c);
        EmitInvert(s, precision, c);
    }
    c += "} // namespace " + module.cppNamespace + "\n";
    return files;
}

} // namespace aether::codegen::cpp
