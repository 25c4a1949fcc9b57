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

#include <stdexcept>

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

// The C++ of field `f` of the vertex `vertex` ("back", "v->", ...), in the kernel's types.
std::string FieldValue(const RecordField& f, language::InterfaceType owner,
                       const std::string& vertex) {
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

std::string PdfCall(const StrategyKernel& k, const std::string& point) {
    std::string call = CamelCase(k.name) + "PDF(" + point;
    for (Expr p : k.parameters) {
        call += ", " + CppName(p->name());
    }
    return call + ")";
}

// bool SampleNAME(s, v, pdf): the uniforms, the ray, its cast, the vertex on the record's
// plane and its density.
std::string EmitVertexSample(const StrategyKernel& k) {
    const lower::KernelBranch& b = k.branches.front();
    const lower::ConstantCall& cast = *b.cast;
    ExpressionEmitter emitter(Precision::F32);
    BindLeaves(emitter, k, &b, /*withPoint=*/false);
    Scalarizer scalars;
    const std::vector<Expr> origin = Components(scalars, cast.origin);
    const std::vector<Expr> direction = Components(scalars, cast.direction);
    const std::vector<Expr> x = Components(scalars, b.output);
    Expr density, accepted;
    for (Expr c : origin) {
        emitter.CountUses(c);
    }
    for (Expr c : direction) {
        emitter.CountUses(c);
    }
    for (Expr c : x) {
        emitter.CountUses(c);
    }
    if (k.oneToOne) {
        density = Prepare(scalars.Scalar(symbolic::Mul(b.probability, b.form.density.atSample)));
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
    const std::string pdf = density ? emitter.Emit(density) : std::string();
    const std::string afterCast = emitter.Statements().substr(beforeCast.size());
    std::string code = "bool Sample" + CamelCase(k.name)
                       + "(const aether::rt::VertexSampling& s, aether::rt::Vertex* v, "
                         "float* pdf) {\n";
    code += "    [[maybe_unused]] const aether::rt::Vertex& back = *s.back;\n";
    code += DeclareFields(k.vertex->back, language::InterfaceType::Vertex, "back.", "    ");
    code += DrawUniforms(k.uniformCount) + beforeCast;
    code += "    const Vec3 origin = " + o + ";\n    const Vec3 direction = " + d + ";\n";
    code += "    if (!aether::rt::IntersectScene(s, origin, direction, v)) {\n        return "
            "false;\n    }\n";
    code += DeclareFields(cast.fields, language::InterfaceType::Hit, "v->", "    ") + afterCast;
    if (accepted) {
        code += "    if (!(" + keep + ")) {\n        return false;\n    }\n";
    }
    code += "    v->p = " + p + ";\n";
    code += "    *pdf = " + (density ? pdf : PdfCall(k, "v->p")) + ";\n    return true;\n}\n\n";
    return code;
}

// float NAMEPdf(s, v): the derived density at the vertex, its record read from it.
std::string EmitPdfOfVertex(const StrategyKernel& k) {
    std::string code = "float " + CamelCase(k.name)
                       + "Pdf(const aether::rt::VertexSampling& s, const aether::rt::Vertex& v) "
                         "{\n";
    code += "    [[maybe_unused]] const aether::rt::Vertex& back = *s.back;\n";
    code += DeclareFields(k.vertex->back, language::InterfaceType::Vertex, "back.", "    ");
    code +=
        DeclareFields(k.branches.front().cast->fields, language::InterfaceType::Hit, "v.", "    ");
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
                      "using aether::kernel::SafeSqrt;\nusing aether::kernel::Sign;\n"
                      "using aether::kernel::UnitExcess;\n"
                      "[[maybe_unused]] constexpr Float kPi = aether::kernel::kPi<Float>;\n\n";
    for (const StrategyKernel& k : strategies) {
        if (k.branches.size() != 1 || !k.branches.front().choices.empty()
            || !k.branches.front().warps.empty() || !k.branches.front().cast || !k.vertex) {
            throw std::logic_error("vertex strategy '" + k.name
                                   + "': choices and tables are not emitted yet");
        }
        cpp::detail::EmitPdf(k, Precision::F32, out);
        out += "// " + k.location + ": " + k.declaration + "\n";
        out += EmitVertexSample(k) + EmitPdfOfVertex(k);
    }
    out += "const aether::rt::VertexStrategy kTable[] = {\n";
    for (const StrategyKernel& k : strategies) {
        out += "    {\"" + k.name + "\", Sample" + CamelCase(k.name) + ", " + CamelCase(k.name)
               + "Pdf},\n";
    }
    out += "};\n\n} // namespace strategies\n\n";
    return out;
}

} // namespace aether::codegen
