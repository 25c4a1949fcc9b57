// The integrator's vertex strategies written in the language, as functions of the plugin that
// runtime/integrator/vertex_strategy.h's table points at. Each has the strategy's own NAMEPDF
// (codegen/cpp, from the derived density), a Sample that casts the strategy's ray between the
// map's two halves (the direction from the uniforms, then the vertex on the record's tangent
// plane), and a Pdf that reads the record from the query vertex: no ray is cast for a density.
#include "codegen/cpp/spelling.h"
#include "codegen/integrator/cpp_printer.h"
#include "language/runtime_interface.h"
#include "symbolic/ops.h"
#include "symbolic/simplify.h"

#include <algorithm>
#include <optional>
#include <stdexcept>
#include <unordered_set>

namespace aether::codegen {

namespace {

using namespace cpp::detail;
using cpp::CamelCase;
using cpp::ExpressionEmitter;
using cpp::Precision;
using cpp::Scalarizer;
using lower::RecordField;
using lower::StrategyKernel;
using symbolic::Expr;

// The C++ of field `f` of the vertex `vertex` ("back.", "v->", ...), or of the path the
// sampling extends (owner Path: what VertexSampling holds), in the kernel's types.
std::string FieldValue(const RecordField& f, language::InterfaceType owner,
                       const std::string& vertex) {
    if (owner == language::InterfaceType::Path) {
        if (f.field == "size()") {
            return "static_cast<Float>(s.size)";
        }
        const std::string name = f.field.substr(0, f.field.find('('));
        const language::RuntimeMethod* m = language::FindRuntimeMethod(owner, name);
        const std::string value = "s." + std::string(m->cpp);
        return m->result == language::InterfaceType::Rgb
                   ? "Vec3{" + value + ".r, " + value + ".g, " + value + ".b}"
                   : value;
    }
    const language::RuntimeField* field = language::FindRuntimeField(owner, f.field);
    const std::string member = f.field == "point" ? "p" : std::string(field->cpp);
    if (f.parameter->shape().IsMatrix()) {
        return "Mat3{" + vertex + member + ".s, " + vertex + member + ".t, " + vertex + member
               + ".n}";
    }
    return vertex + member;
}

// Declares the fields as locals named as the kernel's parameters.
std::string DeclareFields(const std::vector<RecordField>& fields, language::InterfaceType owner,
                          const std::string& vertex, const std::string& indent) {
    std::string code;
    for (const RecordField& f : fields) {
        code += indent + "[[maybe_unused]] const " + TypeOf(f.parameter->shape()) + " "
                + CppName(f.parameter->name()) + " = " + FieldValue(f, owner, vertex) + ";\n";
    }
    return code;
}

std::string DrawUniforms(int count) {
    if (count == 2) {
        return "    const Vec2 u = s.context->sampler->Get2D();\n";
    }
    std::string draws;
    for (int d = 0; d < count; ++d) {
        draws += std::string(d ? ", " : "") + "s.context->sampler->Get1D()";
    }
    return count == 1 ? "    const Float u = " + draws + ";\n"
                      : "    const " + UniformType(count) + " u{" + draws + "};\n";
}

// The parameters under e, each node visited once (the DAG shares subexpressions).
void CollectParameters(Expr e, std::unordered_set<const symbolic::Node*>& visited,
                       std::unordered_set<const symbolic::Node*>& found) {
    if (!visited.insert(e.get()).second) {
        return;
    }
    if (e->Is(symbolic::NodeKind::Parameter)) {
        found.insert(e.get());
    }
    for (Expr operand : e->operands()) {
        CollectParameters(operand, visited, found);
    }
}

// The strategy where its ray reaches no surface, NAME_environment: the ray direction's map
// and density (of the vertex at infinity), which read nothing of the record.
StrategyKernel EnvironmentKernel(const StrategyKernel& k) {
    StrategyKernel environment = k;
    environment.name = k.name + "_environment";
    for (lower::KernelBranch& b : environment.branches) {
        b.output = b.cast->direction;
        b.form = *b.environment;
    }
    // Only the parameters the direction's density and the choices' probabilities read (not
    // the record's, nor the origin).
    std::unordered_set<const symbolic::Node*> visited, read;
    for (const lower::KernelBranch& b : environment.branches) {
        CollectParameters(b.form.pdf, visited, read);
        CollectParameters(b.probability, visited, read);
    }
    std::erase_if(environment.parameters, [&](Expr p) { return !read.count(p.get()); });
    return environment;
}

// NAMEPDF(point, parameters...).
std::string PdfCall(const StrategyKernel& k, const std::string& point) {
    std::string call = CamelCase(k.name) + "PDF(" + point;
    for (Expr p : k.parameters) {
        call += ", " + CppName(p->name());
    }
    return call + ")";
}

// One branch of SampleNAME once its choices are made (their probability `pmf`): the ray, its
// cast, the vertex on the record's plane or at infinity, and its density.
// `environment` is the strategy where its ray reaches no surface (EnvironmentKernel), or null.
std::string EmitVertexLeaf(const StrategyKernel& k, const StrategyKernel* environment,
                           const lower::KernelBranch& b, const std::string& pmf,
                           const std::string& indent, int& temporaries) {
    // A branch that never produces a vertex (Russian roulette's end) casts no ray.
    if (b.accepted && symbolic::Simplify(b.accepted)->IsLiteral(symbolic::Rational(0))) {
        return indent + "return false;\n";
    }
    const lower::ConstantCall& cast = *b.cast;
    ExpressionEmitter emitter(Precision::F32, indent, temporaries);
    BindLeaves(emitter, k, &b, /*withPoint=*/false);
    Scalarizer scalars;
    const std::vector<Expr> origin = Components(scalars, cast.origin);
    const std::vector<Expr> direction = Components(scalars, cast.direction);
    const std::vector<Expr> x = Components(scalars, b.output);
    Expr density, accepted;
    for (const std::vector<Expr>* roots : {&origin, &direction, &x}) {
        for (Expr c : *roots) {
            emitter.CountUses(c);
        }
    }
    if (k.oneToOne) {
        density = Prepare(scalars.Scalar(b.form.density.atSample));
        emitter.CountUses(density);
    }
    if (b.accepted) {
        accepted = Prepare(scalars.Scalar(b.accepted));
        emitter.CountUses(accepted);
    }
    const std::string o = Construct(cast.origin->shape(), EmitAll(emitter, origin));
    const std::string d = Construct(cast.direction->shape(), EmitAll(emitter, direction));
    // The statements before the cast need only the uniforms and the path's fields.
    const std::string beforeCast = emitter.Statements();
    const std::string p = Construct(b.output->shape(), EmitAll(emitter, x));
    const std::string keep = accepted ? emitter.Emit(accepted) : std::string();
    const std::string atSample = density ? emitter.Emit(density) : std::string();
    const std::string afterCast = emitter.Statements().substr(beforeCast.size());
    temporaries = emitter.NextTemporary();
    const std::string in = indent + "    ";
    std::string code = beforeCast;
    code += indent + "const Vec3 origin = " + o + ";\n" + indent + "const Vec3 direction = " + d
            + ";\n";
    code += indent + "if (!aether::rt::IntersectScene(s, origin, direction, v)) {\n";
    if (environment) {
        code += in + "if (!aether::rt::EnvironmentInDirection(s, direction, v)) {\n" + in
                + "    return false;\n" + in + "}\n";
        code += in + "*pdf = " + PdfCall(*environment, "v->p") + ";\n" + in + "return true;\n";
    } else {
        code += in + "return false;\n";
    }
    code += indent + "}\n";
    code += DeclareFields(cast.fields, language::InterfaceType::Hit, "v->", indent) + afterCast;
    if (accepted) {
        code += indent + "if (!(" + keep + ")) {\n" + in + "return false;\n" + indent + "}\n";
    }
    code += indent + "v->p = " + p + ";\n";
    const std::string pdf =
        density ? (pmf.empty() ? "" : pmf + " * ") + atSample : PdfCall(k, "v->p");
    code += indent + "*pdf = " + pdf + ";\n" + indent + "return true;\n";
    return code;
}

// bool SampleNAME(s, v, pdf): the path's fields and the uniforms, then the choices and, on
// each branch, its ray and vertex.
std::string EmitVertexSample(const StrategyKernel& k, const StrategyKernel* environment) {
    std::string code = "// " + k.location + ": " + k.declaration + "\n";
    code += "bool Sample" + CamelCase(k.name)
            + "(const aether::rt::VertexSampling& s, aether::rt::Vertex* v, float* pdf) {\n";
    code += "    [[maybe_unused]] const aether::rt::Vertex& back = *s.back;\n";
    code += DeclareFields(k.vertex->back, language::InterfaceType::Vertex, "back.", "    ");
    code += DeclareFields(k.vertex->pathFields, language::InterfaceType::Path, "", "    ");
    code += DrawUniforms(k.uniformCount);
    int temporaries = 0;
    code += EmitChoiceTree(
        k, Precision::F32, temporaries,
        [&](const lower::KernelBranch& b, const std::string& pmf, const std::string& indent,
            int& t) { return EmitVertexLeaf(k, environment, b, pmf, indent, t); });
    return code + "}\n\n";
}

// float NAMEPdf(s, v): the derived density at the vertex, its record read from it.
std::string EmitPdfOfVertex(const StrategyKernel& k, const StrategyKernel* environment) {
    std::string code = "float " + CamelCase(k.name)
                       + "Pdf(const aether::rt::VertexSampling& s, const aether::rt::Vertex& v) "
                         "{\n";
    code += "    [[maybe_unused]] const aether::rt::Vertex& back = *s.back;\n";
    code += DeclareFields(k.vertex->back, language::InterfaceType::Vertex, "back.", "    ");
    code += DeclareFields(k.vertex->pathFields, language::InterfaceType::Path, "", "    ");
    std::vector<RecordField> fields; // every branch's record, read from the vertex
    for (const lower::KernelBranch& b : k.branches) {
        for (const RecordField& f : b.cast->fields) {
            if (std::none_of(fields.begin(), fields.end(),
                             [&](const RecordField& g) { return g.parameter == f.parameter; })) {
                fields.push_back(f);
            }
        }
    }
    code += DeclareFields(fields, language::InterfaceType::Hit, "v.", "    ");
    if (environment) {
        code += "    if (v.kind == aether::rt::Vertex::Kind::Environment) {\n        return "
                + PdfCall(*environment, "v.p") + ";\n    }\n";
    }
    code += "    return " + PdfCall(k, "v.p") + ";\n}\n\n";
    return code;
}

} // namespace

std::string EmitVertexStrategies(const std::vector<StrategyKernel>& strategies) {
    if (strategies.empty()) {
        return "";
    }
    std::string out = "// The vertex strategies written in the language, with the densities the "
                      "compiler derived.\nnamespace strategies {\n\n"
                      "using Float = float;\nusing Vec2 = aether::rt::Vec2f;\n"
                      "using Vec3 = aether::rt::Vec3f;\nusing Vec4 = aether::kernel::Vec4<Float>;\n"
                      "using Mat3 = aether::kernel::Mat3<Float>;\n"
                      "using aether::kernel::HalfVectorSum;\nusing aether::kernel::InverseLength;\n"
                      "using aether::kernel::SafeAcos;\nusing aether::kernel::SafeAsin;\n"
                      "using aether::kernel::SafeSqrt;\nusing "
                      "aether::kernel::SampleDiscrete;\nusing aether::kernel::Sign;\n"
                      "using aether::kernel::UnitExcess;\n"
                      "[[maybe_unused]] constexpr Float kPi = aether::kernel::kPi<Float>;\n\n";
    // C++ names of their own: two modules may define strategies of the same name.
    std::vector<StrategyKernel> named = strategies;
    std::unordered_set<std::string> used;
    for (StrategyKernel& k : named) {
        const std::string source = k.name;
        for (int n = 2; !used.insert(CamelCase(k.name)).second; ++n) {
            k.name = source + "_" + std::to_string(n);
        }
    }
    for (const StrategyKernel& k : named) {
        if (!k.vertex || std::any_of(k.branches.begin(), k.branches.end(), [](const auto& b) {
                return !b.cast || !b.warps.empty();
            })) {
            throw std::logic_error("vertex strategy '" + k.name
                                   + "': a branch without its ray cast, or with a table");
        }
        cpp::detail::EmitPdf(k, Precision::F32, out);
        std::optional<StrategyKernel> environment;
        if (k.branches.front().environment) {
            environment = EnvironmentKernel(k);
            cpp::detail::EmitPdf(*environment, Precision::F32, out);
        }
        const StrategyKernel* atInfinity = environment ? &*environment : nullptr;
        out += EmitVertexSample(k, atInfinity) + EmitPdfOfVertex(k, atInfinity);
    }
    out += "const aether::rt::VertexStrategy kTable[] = {\n";
    for (size_t i = 0; i < named.size(); ++i) {
        out += "    {\"" + strategies[i].name + "\", Sample" + CamelCase(named[i].name) + ", "
               + CamelCase(named[i].name) + "Pdf},\n";
    }
    out += "};\n\n} // namespace strategies\n\n";
    return out;
}

} // namespace aether::codegen
