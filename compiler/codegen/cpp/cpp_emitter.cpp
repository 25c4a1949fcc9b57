#include "codegen/cpp/cpp_emitter.h"

#include "codegen/cpp/scalarize.h"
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
        "u", "n", "value", "Float", "Vec2", "Vec3", "Mat3", "kPi", "SafeSqrt", "SafeAsin",
        "SafeAcos", "Sign", "std", "aether",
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
    // Temporaries are t0, t1, ...
    const bool temporary =
        name.size() > 1 && name[0] == 't' && std::all_of(name.begin() + 1, name.end(), [](char c) {
            return std::isdigit(static_cast<unsigned char>(c));
        });
    return reserved.count(name) || temporary ? name + "_" : name;
}

// The C++ type of a value of `shape`, by the aliases the header declares.
std::string TypeOf(Shape shape) {
    if (shape.IsScalar()) {
        return "Float";
    }
    if (shape.IsVector() && shape.rows <= 3) {
        return "Vec" + std::to_string(shape.rows);
    }
    if (shape.IsMatrix() && shape.rows == 3) {
        return "Mat3";
    }
    throw std::logic_error("emit: no C++ type for " + shape.ToString());
}

std::string UniformType(int count) {
    return count == 1 ? "Float" : "Vec" + std::to_string(count);
}

// Parameters as C++ arguments: ", Float alpha, Vec3 wo".
std::string Arguments(const StrategyKernel& s) {
    std::string a;
    for (Expr p : s.parameters) {
        const std::string type = TypeOf(p->shape());
        a += ", " + (p->shape().IsMatrix() ? "const " + type + "&" : type) + " "
             + CppName(p->name());
    }
    return a;
}

void BindLeaves(ExpressionEmitter& emitter, const StrategyKernel& s, bool withPoint) {
    for (int j = 0; j < s.uniformCount; ++j) {
        emitter.BindUniform(j, s.uniformCount == 1 ? std::string("u")
                                                   : std::string("u.") + kComponents[j]);
    }
    for (Expr p : s.parameters) {
        emitter.BindParameter(p->name(), CppName(p->name()));
    }
    if (withPoint) {
        emitter.BindParameter(s.point->name(), CppName(s.point->name()));
    }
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
    n.out = TypeOf(s.output->shape());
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

void EmitDeclarations(const StrategyKernel& s, std::string& out) {
    const Names n = NamesOf(s);
    out += "// " + s.location + ": " + s.declaration + "\n";
    // The density at each preimage (once each): x[2] / pi, not the guarded sum.
    std::vector<std::string> densities;
    for (Expr d : s.form.densities) {
        const std::string text = symbolic::ToString(d);
        if (std::find(densities.begin(), densities.end(), text) == densities.end()) {
            densities.push_back(text);
        }
    }
    for (const std::string& d : densities) {
        out += "// density: " + d + "\n";
    }
    out += "struct " + n.sample + " {\n    " + n.out + " x;\n    Float pdf;\n};\n";
    out += SampleSignature(n) + ";\n";
    out += PdfSignature(s, n) + ";\n";
    out += "inline constexpr int " + n.maxPreimages + " = "
           + std::to_string(s.form.inverse.preimages.size()) + ";\n";
    out += "// Writes at most " + n.maxPreimages + " preimages to u; returns how many.\n";
    out += InvertSignature(s, n) + ";\n\n";
}

void EmitSample(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, /*withPoint=*/false);
    Scalarizer scalars;
    const std::vector<Expr> x = Components(scalars, s.output);
    for (Expr c : x) {
        emitter.CountUses(c);
    }
    Expr density;
    if (s.oneToOne) {
        density = Prepare(scalars.Scalar(s.form.density.atSample));
        emitter.CountUses(density);
    }
    const std::vector<std::string> xs = EmitAll(emitter, x);
    std::string pdf;
    if (s.oneToOne) {
        pdf = emitter.Emit(density);
    }
    out += "// " + s.location + ": " + s.declaration + "\n";
    out += SampleSignature(n) + " {\n" + emitter.Statements();
    if (s.oneToOne) {
        out += "    return {" + Construct(s.output->shape(), xs) + ", " + pdf + "};\n}\n\n";
    } else {
        // Several preimages may reach x (the branches of a mixture overlap): the density at x
        // is their sum, which only the pdf knows.
        std::string call = n.pdfFn + "(value";
        for (Expr p : s.parameters) {
            call += ", " + CppName(p->name());
        }
        out += "    const " + n.out + " value = " + Construct(s.output->shape(), xs) + ";\n";
        out += "    return {value, " + call + ")};\n}\n\n";
    }
}

void EmitPdf(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, /*withPoint=*/true);
    Scalarizer scalars;
    const Expr pdf = Prepare(scalars.Scalar(s.form.pdf));
    emitter.CountUses(pdf);
    const std::string value = emitter.Emit(pdf);
    out += PdfSignature(s, n) + " {\n" + emitter.Statements() + "    return " + value + ";\n}\n\n";
}

void EmitInvert(const StrategyKernel& s, Precision precision, std::string& out) {
    const Names n = NamesOf(s);
    ExpressionEmitter emitter(precision);
    BindLeaves(emitter, s, /*withPoint=*/true);
    Scalarizer scalars;
    std::vector<Expr> guards;
    std::vector<std::vector<Expr>> preimages;
    for (std::size_t k = 0; k < s.form.guards.size(); ++k) {
        const Expr guard = Prepare(scalars.Scalar(s.form.guards[k]));
        if (guard->IsLiteral(symbolic::Rational(0))) {
            continue; // a branch no point reaches (u outside the unit cube)
        }
        guards.push_back(guard);
        emitter.CountUses(guards.back());
        preimages.emplace_back();
        for (Expr u : s.form.inverse.preimages[k].u) {
            preimages.back().push_back(Prepare(scalars.Scalar(u)));
            emitter.CountUses(preimages.back().back());
        }
    }
    std::string body = "    int n = 0;\n";
    for (std::size_t k = 0; k < guards.size(); ++k) {
        const std::string guard = emitter.Emit(guards[k]);
        const std::vector<std::string> u = EmitAll(emitter, preimages[k]);
        body += "    if (" + guard + ") {\n        u[n++] = "
                + (u.size() == 1 ? u.front() : Construct(Shape::Vector(int(u.size())), u))
                + ";\n    }\n";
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
    h +=
        "#pragma once\n\n#include \"math/kernel.h\"\n\nnamespace " + module.cppNamespace + " {\n\n";
    h += "using Float = " + f + ";\n";
    h += "using Vec2 = aether::kernel::Types<Float>::Vec2;\n";
    h += "using Vec3 = aether::kernel::Types<Float>::Vec3;\n";
    h += "using Mat3 = aether::kernel::Mat3<Float>;\n\n";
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
