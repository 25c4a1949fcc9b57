// Integrator lowering: expressions, calls and the built-ins integrators use.
#include "lower/integrator_lowering_impl.h"

namespace aether::lower::integrator_lowering {

ir::ExprPtr Lowering::LowerAs(const Expr& e, const Type& wanted) {
    return Convert(Lower(e), wanted);
}

ir::ExprPtr Lowering::Convert(ir::ExprPtr value, const Type& wanted) {
    // The one implicit conversion of the language: an int where a float is expected.
    if (value->type.Is(TypeKind::Int) && (wanted.Is(TypeKind::Float) || wanted.Is(TypeKind::Rgb))) {
        auto converted = ir::MakeExpr(ir::ExprKind::Builtin, Type::Of(TypeKind::Float), {value});
        converted->builtin = language::BuiltinId::Float;
        return converted;
    }
    return value;
}

ir::ExprPtr Lowering::Lower(const Expr& e) {
    using K = ir::ExprKind;
    switch (e.kind) {
    case ExprKind::IntLiteral: {
        auto x = ir::MakeExpr(K::IntLiteral, Type::Of(TypeKind::Int));
        x->integer = static_cast<int64_t>(e.As<IntLiteralExpr>()->value);
        return x;
    }
    case ExprKind::FloatLiteral: {
        auto x = ir::MakeExpr(K::FloatLiteral, Type::Of(TypeKind::Float));
        x->spelling = e.As<FloatLiteralExpr>()->spelling;
        return x;
    }
    case ExprKind::BoolLiteral: {
        auto x = ir::MakeExpr(K::BoolLiteral, Type::Of(TypeKind::Bool));
        x->integer = e.As<BoolLiteralExpr>()->value ? 1 : 0;
        return x;
    }
    case ExprKind::Name:
        return Name(*e.As<NameExpr>());
    case ExprKind::Unary: {
        const auto& u = *e.As<UnaryExpr>();
        auto x = ir::MakeExpr(K::Unary, TypeOf(e), {Lower(*u.operand)});
        x->unaryOp = static_cast<ir::UnaryOp>(u.op);
        return x;
    }
    case ExprKind::Binary: {
        const auto& b = *e.As<BinaryExpr>();
        const Type result = TypeOf(e);
        // Mixed int and float operands compute in float.
        const Type lt = TypeOf(*b.lhs), rt = TypeOf(*b.rhs);
        const bool mixed = !(lt == rt);
        const Type wanted = mixed ? Type::Of(TypeKind::Float) : lt;
        auto x =
            ir::MakeExpr(K::Binary, result, {LowerAs(*b.lhs, wanted), LowerAs(*b.rhs, wanted)});
        x->binaryOp = static_cast<ir::BinaryOp>(b.op);
        return x;
    }
    case ExprKind::Call:
        return Call(*e.As<CallExpr>());
    case ExprKind::Member: {
        const auto& m = *e.As<MemberExpr>();
        const ir::ExprPtr base = Lower(*m.base);
        if (base->type.Is(TypeKind::Candidate) && m.member.name == "weight") {
            return ir::MakeExpr(K::CandidateWeight, Type::Of(TypeKind::Float), {base});
        }
        if (base->type.Is(TypeKind::Candidate) && m.member.name == "path") {
            return ir::MakeExpr(K::CandidatePath, Type::Of(TypeKind::Path), {base});
        }
        throw Unsupported{m.member.range, "member '" + m.member.name + "'" + kNotYet};
    }
    case ExprKind::If: {
        const auto& i = *e.As<IfExpr>();
        if (!i.thenBlock->statements.empty() || !i.elseBlock || !i.elseBlock->statements.empty()
            || !i.thenBlock->tail || !i.elseBlock->tail) {
            throw Unsupported{e.range, "an if-expression with statements in its branches"
                                           + std::string(kNotYet)};
        }
        const Type result = TypeOf(e);
        return ir::MakeExpr(K::Select, result,
                            {Lower(*i.condition), LowerAs(*i.thenBlock->tail, result),
                             LowerAs(*i.elseBlock->tail, result)});
    }
    case ExprKind::Tuple: {
        std::vector<ir::ExprPtr> elements;
        for (const ExprPtr& element : e.As<TupleExpr>()->elements) {
            elements.push_back(Lower(*element));
        }
        return ir::MakeExpr(K::MakeTuple, TypeOf(e), std::move(elements));
    }
    case ExprKind::Array: {
        if (!e.As<ArrayExpr>()->elements.empty()) {
            throw Unsupported{e.range, "an array with elements" + std::string(kNotYet)
                                           + " (start from [] and append)"};
        }
        return ir::MakeExpr(K::EmptyArray, Type::Of(TypeKind::PathArray));
    }
    case ExprKind::Index: {
        const auto& x = *e.As<IndexExpr>();
        const ir::ExprPtr base = Lower(*x.base);
        if (!base->type.Is(TypeKind::PathArray)) {
            throw Unsupported{e.range, "indexing this value" + std::string(kNotYet)};
        }
        return ir::MakeExpr(K::ArrayElement, Type::Of(TypeKind::Path), {base, Lower(*x.index)});
    }
    default:
        break;
    }
    throw Unsupported{e.range,
                      std::string("this ") + frontend::Name(e.kind) + " expression" + kNotYet};
}

ir::ExprPtr Lowering::Name(const NameExpr& e) {
    const sema::Resolution* r = semantics_.ResolutionOf(e);
    if (r && r->kind == sema::Resolution::Kind::Local) {
        const uint64_t key = sema::Semantics::Key(r->declaration);
        if (const auto it = locals_.find(key); it != locals_.end()) {
            auto x = ir::MakeExpr(ir::ExprKind::Local, it->second->type);
            x->variable = it->second;
            return x;
        }
        if (const auto it = parameters_.find(key); it != parameters_.end()) {
            auto x = ir::MakeExpr(ir::ExprKind::Parameter, out_.parameters[it->second].type);
            x->integer = static_cast<int64_t>(it->second);
            return x;
        }
    }
    if (r && r->kind == sema::Resolution::Kind::Builtin) {
        if (r->builtin->kind == language::BuiltinKind::Constant && !r->builtin->cpp.empty()) {
            auto x = ir::MakeExpr(ir::ExprKind::Builtin, Type::Of(TypeKind::Float));
            x->builtin = r->builtin->id;
            return x;
        }
    }
    if (r && r->kind == sema::Resolution::Kind::Item) {
        if (const auto* c = r->item->As<ConstItem>()) {
            return Lower(*c->value);
        }
    }
    throw Unsupported{e.range, "'" + e.name + "' cannot be used as a value here"};
}

std::vector<ir::ExprPtr> Lowering::Arguments(const CallExpr& e, size_t first) {
    std::vector<ir::ExprPtr> args;
    for (size_t i = first; i < e.arguments.size(); ++i) {
        if (e.arguments[i].name) {
            throw Unsupported{e.arguments[i].name->range,
                              "named arguments of this call" + std::string(kNotYet)};
        }
        args.push_back(Lower(*e.arguments[i].value));
    }
    return args;
}

ir::ExprPtr Lowering::Call(const CallExpr& e) {
    if (const auto* member = e.callee->As<MemberExpr>()) {
        return Method(*member, e);
    }
    const auto* callee = e.callee->As<NameExpr>();
    const sema::Resolution* r = callee ? semantics_.ResolutionOf(*callee) : nullptr;
    if (!r) {
        throw Unsupported{e.range, "calling this" + std::string(kNotYet)};
    }
    const FunctionItem* function = nullptr;
    const sema::LoadedModule* owner = &module_;
    std::vector<const Expr*> ordered;
    if (r->kind == sema::Resolution::Kind::Local) {
        // An integrator function: sema lets them be called positionally only.
        for (const auto& f : integrator_.functions) {
            if (sema::Semantics::Key(f->name.range) == sema::Semantics::Key(r->declaration)) {
                function = f.get();
            }
        }
        for (const Argument& a : e.arguments) {
            ordered.push_back(a.value.get());
        }
    } else if (r->kind == sema::Resolution::Kind::Item) {
        function = r->item->As<FunctionItem>();
        owner = r->module;
        if (const auto* args = semantics_.ArgumentsOf(e)) {
            ordered = *args;
        }
    } else if (r->kind == sema::Resolution::Kind::Builtin) {
        return Builtin(*r->builtin, e);
    }
    if (!function) {
        throw Unsupported{callee->range,
                          "calling '" + callee->name + "' in an integrator" + std::string(kNotYet)};
    }
    const size_t index = FunctionIndex(*function, *owner);
    calls_.push_back({current_, index, callee->range});
    std::vector<ir::ExprPtr> args;
    for (size_t i = 0; i < ordered.size(); ++i) {
        if (!ordered[i]) {
            throw Unsupported{e.range, "a call without every argument"};
        }
        const sema::Type* p = semantics_.TypeOfLocal(function->signature.parameters[i].name.range);
        args.push_back(LowerAs(*ordered[i], TypeOf(p, ordered[i]->range)));
    }
    auto x = ir::MakeExpr(ir::ExprKind::Call, TypeOf(e), std::move(args));
    x->integer = static_cast<int64_t>(index);
    return x;
}

ir::ExprPtr Lowering::Builtin(const language::Builtin& builtin, const CallExpr& e) {
    const std::string name(builtin.name);
    using K = ir::ExprKind;
    if (name == "Path" && e.arguments.empty()) {
        return ir::MakeExpr(K::NewPath, Type::Of(TypeKind::Path));
    }
    if (name == "integrand" && e.arguments.size() == 1) {
        return ir::MakeExpr(K::PathIntegrand, Type::Of(TypeKind::Rgb), Arguments(e));
    }
    if (name == "project" && e.arguments.size() == 1) {
        return ir::MakeExpr(K::PathProject, Type::Of(TypeKind::Vec2), Arguments(e));
    }
    if (builtin.cpp.empty() || builtin.kind == language::BuiltinKind::Constant) {
        throw Unsupported{e.callee->range, "'" + name + "'" + kNotYet};
    }
    const Type result = TypeOf(e);
    std::vector<ir::ExprPtr> args;
    for (const Argument& a : e.arguments) {
        if (a.name) {
            throw Unsupported{a.name->range, "named arguments of '" + name + "'" + kNotYet};
        }
        // Arguments of float results and of rgb(...) are floats (min and max of mixed
        // arguments compare floats); a conversion converts by itself.
        const bool floats = builtin.signature != language::BuiltinSignature::Conversion
                            && (result.Is(TypeKind::Float) || result.Is(TypeKind::Rgb));
        args.push_back(floats ? LowerAs(*a.value, Type::Of(TypeKind::Float)) : Lower(*a.value));
    }
    auto x = ir::MakeExpr(K::Builtin, result, std::move(args));
    x->builtin = builtin.id;
    return x;
}

ir::ExprPtr Lowering::Method(const MemberExpr& m, const CallExpr& e) {
    using K = ir::ExprKind;
    const std::string& name = m.member.name;
    const ir::ExprPtr base = Lower(*m.base);
    if (base->type.Is(TypeKind::Path)) {
        if (name == "size") {
            return ir::MakeExpr(K::PathSize, Type::Of(TypeKind::Int), {base});
        }
        if (name == "back") {
            return ir::MakeExpr(K::PathBack, Type::Of(TypeKind::Vertex), {base});
        }
        if (name == "pdf") {
            return ir::MakeExpr(K::PathPdf, Type::Of(TypeKind::Float), {base});
        }
        if (name == "concat" || name == "reverse") {
            std::vector<ir::ExprPtr> operands = {base};
            for (ir::ExprPtr& a : Arguments(e)) {
                operands.push_back(std::move(a));
            }
            auto x = ir::MakeExpr(name == "concat" ? K::PathConcat : K::PathReverse,
                                  Type::Of(TypeKind::Path), std::move(operands));
            const ir::Location at = LocationOf(e.range);
            x->spelling = at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.column);
            return x;
        }
        if (name == "slice") {
            std::vector<ir::ExprPtr> operands = {base};
            for (ir::ExprPtr& a : Arguments(e)) {
                operands.push_back(std::move(a));
            }
            return ir::MakeExpr(K::PathSlice, Type::Of(TypeKind::Path), std::move(operands));
        }
    }
    if (base->type.Is(TypeKind::PathArray) && name == "size") {
        return ir::MakeExpr(K::ArraySize, Type::Of(TypeKind::Int), {base});
    }
    throw Unsupported{m.member.range, "'" + name + "'" + kNotYet
                                          + (name == "append" || name == "sample"
                                                 ? " as a value (it is a statement of its own)"
                                                 : "")};
}

} // namespace aether::lower::integrator_lowering
