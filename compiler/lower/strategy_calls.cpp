// Strategy lowering: calls (methods, inlined functions and strategies, built-ins) and
// discrete choices, which split a strategy into branches.
#include "language/builtins.h"
#include "lower/strategy_lowering_impl.h"

namespace aether::lower::strategy_lowering {

Expr Lowering::VisitCall(const CallExpr& e) {
    // A function or strategy, by name or as alias.item: inlined, with the arguments in its
    // parameters' order (named ones placed, defaults filled in by sema).
    if (const sema::Resolution* item = semantics_.CalleeOf(e)) {
        std::vector<Expr> args;
        if (const std::vector<const frontend::Expr*>* ordered = semantics_.ArgumentsOf(e)) {
            for (const frontend::Expr* a : *ordered) {
                if (!a) {
                    Fail(e.range, "a call without every argument");
                }
                args.push_back(Visit(*a));
            }
        }
        return Inline(e, *item->item, args);
    }
    if (const auto* member = e.callee->As<MemberExpr>()) {
        if (const Record* record = RecordOf(Visit(*member->base))) {
            return Tag(CallRecordMethod(e, *member, *record), e.range);
        }
        return Tag(CallMethod(e, *member), e.range);
    }
    const auto* callee = e.callee->As<NameExpr>();
    if (!callee) {
        Fail(e.callee->range, "only calls of functions and strategies by name are lowered");
    }
    using Id = language::BuiltinId;
    const sema::Resolution* r = semantics_.ResolutionOf(*callee);
    const Id id = r && r->kind == sema::Resolution::Kind::Builtin ? r->builtin->id : Id::Bool;
    if (id == Id::Uniform || id == Id::Uniform2 || id == Id::Uniform3) {
        const int n = id == Id::Uniform ? 1 : id == Id::Uniform2 ? 2 : 3;
        if (n == 1) {
            return Tag(Uniform(), e.range);
        }
        std::vector<Expr> components;
        for (int i = 0; i < n; ++i) {
            components.push_back(Uniform());
        }
        return Tag(symbolic::MakeVector(std::move(components)), e.range);
    }
    if (id == Id::Choose) {
        return Choose(e);
    }
    const std::vector<Expr> args = Arguments(e);
    return Tag(CallBuiltin(e, callee->name, args), e.range);
}

// The item this run's plan takes, with the choice recorded. Only that item is lowered: the
// others (and the uniforms they draw) belong to other branches.
Expr Lowering::Choose(const CallExpr& e) {
    const auto array = [&](std::size_t i) {
        const auto* a = e.arguments[i].value->As<ArrayExpr>();
        if (!a || e.arguments[i].name) {
            Fail(e.arguments[i].value->range,
                 "a strategy chooses among items written out: choose([a, b], [weight_a, "
                 "weight_b])");
        }
        return a;
    };
    if (e.arguments.empty() || e.arguments.size() > 2) {
        Fail(e.range, "'choose' takes the items and, optionally, their weights");
    }
    const ArrayExpr* items = array(0);
    if (items->elements.empty()) {
        Fail(e.range, "'choose' needs at least one item");
    }
    DiscreteChoice choice;
    choice.range = e.range;
    if (e.arguments.size() == 2) {
        for (const ExprPtr& w : array(1)->elements) {
            Expr weight = Visit(*w);
            if (!weight->shape().IsScalar() || weight->uniformMask() != 0) {
                Fail(w->range, "a weight is a number that does not depend on the uniforms");
            }
            choice.weights.push_back(weight);
        }
        if (choice.weights.size() != items->elements.size()) {
            Fail(e.range, "'choose' needs one weight per item");
        }
    } else {
        choice.weights.assign(items->elements.size(), ctx_.Literal(1));
    }
    choice.dimension = nextUniform_++;
    const std::size_t k = choices_.size();
    choice.outcome = k < plan_.size() ? plan_[k] : 0;
    choices_.push_back(choice);
    return Visit(*items->elements[size_t(choice.outcome)]);
}

// The run's output with its uniforms renumbered to the dimensions it uses, in order.
LoweredBranch Lowering::Branch(Expr output) {
    LoweredBranch branch{choices_, warps_, output, {}, {}, {}};
    symbolic::Replacements renumber;
    const std::uint64_t mask = output->uniformMask();
    for (int d = 0; d < 64; ++d) {
        if (!((mask >> d) & 1)) {
            continue;
        }
        for (const DiscreteChoice& c : choices_) {
            if (c.dimension == d) {
                Fail(c.range, "this choice's uniform is also drawn by a value on another side of "
                              "an if whose condition depends on the uniforms; make the choice "
                              "outside the if");
            }
        }
        renumber.emplace(ctx_.Uniform(d), ctx_.Uniform(int(branch.dimensions.size())));
        branch.dimensions.push_back(d);
    }
    for (const TableWarp& w : warps_) {
        for (int d = w.dimension; d < w.dimension + w.count; ++d) {
            if (!((mask >> d) & 1)) {
                Fail(w.range, "the value does not use every component of this sample, so its "
                              "density is not the table's");
            }
        }
    }
    branch.output = symbolic::Substitute(output, renumber);
    if (cast_) {
        auto cast = std::make_shared<ConstantCall>(*cast_);
        cast->origin = symbolic::Substitute(cast->origin, renumber);
        cast->direction = symbolic::Substitute(cast->direction, renumber);
        cast->forward = symbolic::Simplify(symbolic::Substitute(cast->forward, renumber));
        branch.cast = std::move(cast);
    }
    if (accepted_) {
        if ((accepted_->uniformMask() & ~mask) != 0) {
            Fail(acceptedRange_, "this condition depends on a uniform the value does not, which "
                                 "the value's inverse cannot recover");
        }
        branch.accepted = symbolic::Simplify(symbolic::Substitute(accepted_, renumber));
    }
    return branch;
}

// Methods of values the engine represents: a frame's change of basis (its matrix, or the
// transpose, which is its inverse for an orthonormal frame).
Expr Lowering::CallMethod(const CallExpr& e, const MemberExpr& callee) {
    const std::string& name = callee.member.name;
    if (name == "sample") {
        const Expr table = Visit(*callee.base);
        const auto it =
            table->Is(symbolic::NodeKind::Parameter) ? tables_.find(table->name()) : tables_.end();
        if (it == tables_.end() || !e.arguments.empty()) {
            Fail(callee.member.range,
                 "'sample' is a method of a table parameter, without arguments");
        }
        TableWarp warp{it->first, nextUniform_, it->second, e.range};
        warps_.push_back(warp);
        std::vector<Expr> components;
        for (int i = 0; i < warp.count; ++i) {
            components.push_back(Uniform());
        }
        return warp.count == 1 ? components.front() : symbolic::MakeVector(std::move(components));
    }
    if (name == "to_world" || name == "to_local") {
        Expr frame = Visit(*callee.base);
        const std::vector<Expr> args = Arguments(e);
        if (frame->shape() == Shape::Matrix(3) && args.size() == 1
            && args[0]->shape() == Shape::Vector(3)) {
            return name == "to_world" ? symbolic::ToWorld(frame, args[0])
                                      : symbolic::ToLocal(frame, args[0]);
        }
    }
    Fail(callee.member.range, "the method '" + name + "' is not lowered in strategies");
}

Expr Lowering::Inline(const CallExpr& e, const Item& item, const std::vector<Expr>& args) {
    const Signature* signature = nullptr;
    const Block* body = nullptr;
    if (const auto* s = item.As<StrategyItem>()) {
        signature = &s->signature;
        body = s->body.get();
    } else if (const auto* f = item.As<FunctionItem>()) {
        signature = &f->signature;
        body = f->body.get();
    }
    if (!body) {
        Fail(e.range, "'" + item.name.name
                          + "' has no body the compiler can see (an extern); "
                            "it cannot be part of a strategy's value");
    }
    if (++inlineDepth_ > kMaxInlineDepth) {
        Fail(e.range, "calls nested deeper than " + std::to_string(kMaxInlineDepth)
                          + " (recursion?) cannot be inlined");
    }
    Scope scope;
    for (size_t i = 0; i < signature->parameters.size(); ++i) {
        const Parameter& p = signature->parameters[i];
        if (i < args.size()) {
            scope[p.name.name] = args[i];
        } else if (p.defaultValue) {
            scope[p.name.name] = Visit(*p.defaultValue);
        } else {
            Fail(e.range, "missing argument '" + p.name.name + "'");
        }
    }
    // The callee sees its parameters only, not the caller's locals.
    std::vector<Scope> saved = std::move(scopes_);
    scopes_.clear();
    scopes_.push_back(std::move(scope));
    Expr value = LowerBody(*body, item.name.range);
    scopes_ = std::move(saved);
    --inlineDepth_;
    return value;
}

namespace {

// The symbolic column of language/builtins.def: the builder of symbolic/ops.h a call becomes,
// by the number of its arguments; none for the forms CallBuiltin handles itself (Special) and
// for what strategies do not lower (None).
struct SymbolicBuilder {
    int arity = 0;
    Expr (*unary)(Expr) = nullptr;
    Expr (*binary)(Expr, Expr) = nullptr;
    Expr (*ternary)(Expr, Expr, Expr) = nullptr;
};

#define Unary(f)                                                                                   \
    SymbolicBuilder {                                                                              \
        1, static_cast<Expr (*)(Expr)>(symbolic::f), nullptr, nullptr                              \
    }
#define Binary(f)                                                                                  \
    SymbolicBuilder {                                                                              \
        2, nullptr, static_cast<Expr (*)(Expr, Expr)>(symbolic::f), nullptr                        \
    }
#define Ternary(f)                                                                                 \
    SymbolicBuilder {                                                                              \
        3, nullptr, nullptr, static_cast<Expr (*)(Expr, Expr, Expr)>(symbolic::f)                  \
    }
#define Special                                                                                    \
    SymbolicBuilder {}
#define None                                                                                       \
    SymbolicBuilder {}
const SymbolicBuilder kSymbolic[] = {
#define AETHER_BUILTIN(id, name, kind, context, signature, symbolic, cpp) symbolic,
#include "language/builtins.def"
};
#undef Unary
#undef Binary
#undef Ternary
#undef Special
#undef None

} // namespace

Expr Lowering::CallBuiltin(const CallExpr& e, const std::string& name, const std::vector<Expr>& a) {
    namespace s = symbolic;
    auto need = [&](size_t n) {
        if (a.size() != n) {
            Fail(e.range, "'" + name + "' takes " + std::to_string(n) + " arguments");
        }
    };
    const language::Builtin* builtin = language::FindBuiltin(name);
    if (!builtin) {
        Fail(e.range, "'" + name + "' is not lowered to the symbolic engine");
    }
    const SymbolicBuilder& build = kSymbolic[static_cast<size_t>(builtin->id)];
    if (build.arity > 0) {
        need(static_cast<size_t>(build.arity));
        return build.arity == 1   ? build.unary(a[0])
               : build.arity == 2 ? build.binary(a[0], a[1])
                                  : build.ternary(a[0], a[1], a[2]);
    }
    using Id = language::BuiltinId;
    const Id id = builtin->id;
    if (id == Id::Float) {
        need(1);
        return a[0];
    }
    if (id == Id::Vec2 || id == Id::Vec3 || id == Id::Vec4) {
        const int width = id == Id::Vec2 ? 2 : id == Id::Vec3 ? 3 : 4;
        std::vector<Expr> components;
        for (Expr x : a) {
            if (x->shape().IsVector()) {
                for (int i = 0; i < x->shape().rows; ++i) {
                    components.push_back(Component(x, i));
                }
            } else {
                components.push_back(x);
            }
        }
        if (components.size() == 1) {
            components.assign(size_t(width), components[0]);
        }
        if (int(components.size()) != width) {
            Fail(e.range, "'" + name + "' needs " + std::to_string(width) + " components");
        }
        return s::MakeVector(std::move(components));
    }
    if (id == Id::Mat3) {
        need(3);
        return s::MakeMatrix({a[0], a[1], a[2]});
    }
    Fail(e.range, "'" + name + "' is not lowered to the symbolic engine");
}
} // namespace aether::lower::strategy_lowering
