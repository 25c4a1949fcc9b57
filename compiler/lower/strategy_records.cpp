// Vertex strategies in the lowering walk: the path a strategy extends, the scene it casts rays
// in, the vertices it reads and the records of its ray casts. None of them is differentiable;
// what the map reads of them (runtime_interface.def's fields) is locally constant, so each
// field is a parameter of the engine. A cast's record is constant near the sample: its tangent
// plane through the hit point, on which point_from_ray recomputes the hit in the language, so
// that the density of the vertex per unit area has the geometry term of that plane
// (symbolic/density.cpp's plane hit).
#include "language/runtime_interface.h"
#include "lower/strategy_lowering_impl.h"

namespace aether::lower::strategy_lowering {

namespace {

// A marker's name: its kind in braces, then the record's name. No identifier starts with a
// brace, so no source name meets one, and records of different kinds never share a marker.
std::string MarkerName(int kind, const std::string& name) {
    return "{" + std::to_string(kind) + "}" + name;
}

Shape ShapeOfField(language::InterfaceType t) {
    // An rgb is three numbers, as a vec3 (its r, g, b read as components).
    return t == language::InterfaceType::Frame ? Shape::Matrix(3)
           : t == language::InterfaceType::Vec3 || t == language::InterfaceType::Rgb
               ? Shape::Vector(3)
               : Shape::Scalar();
}

} // namespace

Expr Lowering::RuntimeParameter(const Parameter& p) {
    const auto* named = p.type->As<NamedType>();
    const std::string type = named ? named->name.name : "";
    if (type != "Path" && type != "Scene") {
        return Expr();
    }
    if (!vertex_) {
        vertex_.emplace();
    }
    (type == "Path" ? vertex_->path : vertex_->scene) = p.name.name;
    return Marker({type == "Path" ? Record::Kind::Path : Record::Kind::Scene, p.name.name, {}});
}

const Lowering::Record* Lowering::RecordOf(Expr e) const {
    const auto it = records_.find(e.get());
    return it == records_.end() ? nullptr : &it->second;
}

Expr Lowering::Marker(Record record) {
    Expr marker =
        ctx_.Parameter(MarkerName(static_cast<int>(record.kind), record.name), Shape::Scalar());
    records_[marker.get()] = std::move(record);
    return marker;
}

Expr Lowering::FieldParameter(const Record& record, const std::string& field, Shape shape,
                              bool orthonormal) {
    Expr parameter = ctx_.Parameter(record.name + "." + field, shape, orthonormal);
    std::vector<RecordField>& fields = record.kind == Record::Kind::Hit    ? record.cast->fields
                                       : record.kind == Record::Kind::Path ? vertex_->pathFields
                                                                           : vertex_->back;
    const bool known = std::any_of(fields.begin(), fields.end(),
                                   [&](const RecordField& f) { return f.field == field; });
    if (!known) {
        fields.push_back({field, parameter});
    }
    return parameter;
}

Expr Lowering::Field(const Record& record, const Identifier& member) {
    const bool vertex = record.kind == Record::Kind::Vertex;
    if (!vertex && record.kind != Record::Kind::Hit) {
        Fail(member.range, "'" + member.name + "' is not a value a strategy reads");
    }
    const language::RuntimeField* field = language::FindRuntimeField(
        vertex ? language::InterfaceType::Vertex : language::InterfaceType::Hit, member.name);
    if (!field) {
        Fail(member.range, "the member '" + member.name + "' is not lowered in strategies");
    }
    // A frame is orthonormal, which the engine may use (its inverse is its transpose).
    return FieldParameter(record, member.name, ShapeOfField(field->type),
                          field->type == language::InterfaceType::Frame);
}

Expr Lowering::CallRecordMethod(const CallExpr& e, const MemberExpr& callee, const Record& record) {
    const std::string& name = callee.member.name;
    if (record.kind == Record::Kind::Path && name == "back" && e.arguments.empty()) {
        return Marker({Record::Kind::Vertex, record.name + ".back()", {}});
    }
    // What a path knows of itself is locally constant: its number of vertices (Russian
    // roulette starts after some) and the interface's methods, as throughput().
    if (record.kind == Record::Kind::Path && e.arguments.empty()) {
        if (name == "size") {
            return FieldParameter(record, "size()", Shape::Scalar(), false);
        }
        if (const language::RuntimeMethod* m =
                language::FindRuntimeMethod(language::InterfaceType::Path, name)) {
            return FieldParameter(record, name + "()", ShapeOfField(m->result), false);
        }
    }
    if (record.kind == Record::Kind::Hit && name == "point_from_ray") {
        const std::vector<Expr> args = Arguments(e);
        if (args.size() != 2) {
            Fail(e.range, "'point_from_ray' takes the ray's origin and direction");
        }
        if (cast_) {
            Fail(e.range, "a vertex strategy finds its vertex with one point_from_ray");
        }
        if (args[0] != record.cast->origin || args[1] != record.cast->direction) {
            Fail(e.range, "point_from_ray takes the origin and direction of the ray cast that "
                          "found the record");
        }
        // The ray o + t d meets the record's tangent plane (through `point`, normal ng) at
        // t = dot(point - o, ng) / dot(d, ng).
        const Expr point = FieldParameter(record, "point", Shape::Vector(3), false);
        const Expr ng = FieldParameter(record, "ng", Shape::Vector(3), false);
        const Expr o = args[0], d = args[1];
        const Expr t =
            symbolic::Div(symbolic::Dot(symbolic::Sub(point, o), ng), symbolic::Dot(d, ng));
        cast_ = record.cast;
        castOutput_ = symbolic::Add(o, symbolic::Mul(t, d));
        // A ray goes forward: the point behind the origin on the same line (the preimage -d,
        // at t < 0) is not one the cast reaches.
        record.cast->forward = symbolic::Lt(ctx_.Literal(0), t);
        return castOutput_;
    }
    Fail(callee.member.range, "the method '" + name + "' is not lowered in strategies");
}

Expr Lowering::VisitConstant(const ConstantExpr& e) {
    const auto* call = e.operand->As<CallExpr>();
    const auto* callee = call ? call->callee->As<MemberExpr>() : nullptr;
    const Record* scene = callee ? RecordOf(Visit(*callee->base)) : nullptr;
    if (!scene || scene->kind != Record::Kind::Scene) {
        Fail(e.range, "a strategy's locally constant calls are ray casts of its scene "
                      "(constant scene.intersect(origin, direction))");
    }
    const language::RuntimeMethod* method =
        language::FindRuntimeMethod(language::InterfaceType::Scene, callee->member.name);
    if (!method || method->result != language::InterfaceType::Hit) {
        Fail(callee->member.range,
             "'" + callee->member.name + "' is not lowered in strategies: ray casts are");
    }
    if (castMade_) {
        Fail(e.range, "a vertex strategy casts one ray (its vertex is where that ray ends)");
    }
    const std::vector<Expr> args = Arguments(*call);
    auto cast = std::make_shared<ConstantCall>();
    cast->name = binding_.empty() ? "hit" : binding_;
    cast->origin = args.at(0);
    cast->direction = args.at(1);
    castMade_ = true;
    return Tag(Marker({Record::Kind::Hit, cast->name, cast}), e.range);
}

Expr Lowering::VertexOutput(const StrategyItem& s, Expr output) {
    const auto* named = s.signature.result ? s.signature.result->As<NamedType>() : nullptr;
    if (!named || named->name.name != "Vertex") {
        if (RecordOf(output)) {
            Fail(s.name.range, "a strategy's value is a number or vector, not a record");
        }
        return output;
    }
    if (!castOutput_ || output != castOutput_) {
        Fail(s.body->range, "a vertex strategy returns the vertex its ray cast finds: "
                            "hit.point_from_ray(origin, direction)");
    }
    return output;
}

} // namespace aether::lower::strategy_lowering
