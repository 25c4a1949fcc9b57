#include "codegen/cpp/spelling.h"

#include "codegen/cpp/cpp_keywords.h"
#include "symbolic/simplify.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

namespace aether::codegen::cpp::detail {

using symbolic::Expr;
using symbolic::Shape;

std::string CppName(const std::string& source) {
    // A record's field ("path.back().frame", "hit.ng") joins its words by '_'.
    std::string name;
    bool separate = false;
    for (const char c : source) {
        if (std::isalnum(static_cast<unsigned char>(c)) || c == '_') {
            name += separate && !name.empty() ? std::string("_") + c : std::string(1, c);
            separate = false;
        } else {
            separate = true;
        }
    }
    static const std::set<std::string> reserved = {
        // Names of the generated code.
        "u",        "n",        "value",   "Float", "Vec2",        "Vec3", "Vec4",
        "Mat3",     "Table1D",  "Table2D", "pdf",   "warpDensity", "kPi",  "SafeSqrt",
        "SafeAsin", "SafeAcos", "Sign",    "std",   "aether"};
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
    return reserved.count(name) || generated || IsCppKeyword(name) ? name + "_" : name;
}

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

std::string UniformType(int count) {
    if (count > 4) {
        return "std::array<Float, " + std::to_string(count) + ">";
    }
    return count == 1 ? "Float" : "Vec" + std::to_string(count);
}

std::string Arguments(const StrategyKernel& s,
                      const std::function<bool(const std::string&)>& unused) {
    std::string a;
    for (Expr p : s.parameters) {
        a += ", ";
        if (unused && unused(p->name())) {
            a += "[[maybe_unused]] ";
        }
        if (const auto table = s.tables.find(p->name()); table != s.tables.end()) {
            a += "const Table" + std::to_string(table->second) + "D& " + CppName(p->name());
            continue;
        }
        const std::string type = TypeOf(p->shape());
        a += (p->shape().IsMatrix() ? "const " + type + "&" : type) + " " + CppName(p->name());
    }
    return a;
}

std::string UniformText(const StrategyKernel& s, int d) {
    if (s.uniformCount > 4) {
        return "u[" + std::to_string(d) + "]";
    }
    return s.uniformCount == 1 ? std::string("u") : std::string("u.") + kComponents[d];
}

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
        if (s.branches.front().form.density.measure == symbolic::Measure::SolidAngle) {
            emitter.SetUnitPoint(s.point);
        }
    }
}

int EngineIndex(const KernelBranch& b, int d) {
    const auto it = std::find(b.dimensions.begin(), b.dimensions.end(), d);
    if (it == b.dimensions.end()) {
        throw std::logic_error("emit: a table's dimension is not one of its branch's");
    }
    return int(it - b.dimensions.begin());
}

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

Names NamesOf(const StrategyKernel& s) {
    Names n;
    n.camel = CamelCase(s.name);
    n.sample = n.camel + "Sample";
    n.sampleFn = "Sample" + n.camel;
    n.pdfFn = n.camel + "PDF";
    n.pdfOnSupportFn = n.camel + "PDFOnSupport";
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
std::string PdfOnSupportSignature(const StrategyKernel& s, const Names& n,
                                  const std::function<bool(const std::string&)>& unused) {
    const std::string point = CppName(s.point->name());
    return "Float " + n.pdfOnSupportFn + "("
           + (unused && unused(s.point->name()) ? "[[maybe_unused]] " : "") + n.out + " " + point
           + (unused ? Arguments(s, unused) : n.args) + ")";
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

bool HasWarps(const StrategyKernel& s) {
    return std::any_of(s.branches.begin(), s.branches.end(),
                       [](const KernelBranch& b) { return !b.warps.empty(); });
}

} // namespace aether::codegen::cpp::detail
