#include "lower/integrator_lowering.h"

#include "lower/integrator_analysis.h"
#include "sema/builtins.h"

#include <algorithm>
#include <map>
#include <string>

namespace aether::lower {

namespace {

using namespace frontend;
using ir::Type;
using ir::TypeKind;

// Thrown at the first construct the IR does not express; reported once, at its source.
struct Unsupported {
    SourceRange range;
    std::string message;
    DiagnosticKind kind = DiagnosticKind::NoSuchIntegrator;
};

constexpr const char* kNotYet = " is not compiled in integrators yet";

class Lowering {
public:
    Lowering(const sema::Semantics& semantics, const sema::LoadedModule& module,
             const IntegratorItem& integrator)
        : semantics_(semantics), module_(module), integrator_(integrator) {}

    ir::Integrator Run();

private:
    // ---- types and names
    Type TypeOf(const sema::Type* t, SourceRange where) const;
    Type TypeOf(const Expr& e) const { return TypeOf(semantics_.TypeOf(e), e.range); }
    ir::Location LocationOf(SourceRange r) const;
    const ir::Variable* Declare(const Identifier& name, bool isMutable);
    // The index of a function (an integrator's own or a module-level one), lowering it the
    // first time it is asked for.
    size_t FunctionIndex(const FunctionItem& f, const sema::LoadedModule& owner);

    // ---- expressions
    ir::ExprPtr Lower(const Expr& e);
    ir::ExprPtr LowerAs(const Expr& e, const Type& wanted);
    static ir::ExprPtr Convert(ir::ExprPtr value, const Type& wanted);
    ir::ExprPtr Name(const NameExpr& e);
    ir::ExprPtr Call(const CallExpr& e);
    ir::ExprPtr Method(const MemberExpr& m, const CallExpr& e);
    ir::ExprPtr Builtin(const std::string& name, const CallExpr& e);
    std::vector<ir::ExprPtr> Arguments(const CallExpr& e, size_t first = 0);

    // ---- statements
    void Block(const frontend::Block& block, ir::Body& out);
    void Statement(const Stmt& s, ir::Body& out);
    void Bind(const Binding& b, ir::ExprPtr value, ir::Body& out, SourceRange where);
    void ExpressionStatement(const Expr& e, ir::Body& out, SourceRange where);
    void For(const ForStmt& s, ir::Body& out);
    ir::StmtPtr Make(ir::StmtKind kind, SourceRange where, std::vector<ir::ExprPtr> operands = {},
                     const ir::Variable* variable = nullptr);

    void LowerFunction(const FunctionItem& f, size_t index);

    const sema::Semantics& semantics_;
    const sema::LoadedModule& module_;
    const IntegratorItem& integrator_;
    ir::Integrator out_;
    ir::Function* function_ = nullptr;                // the one being lowered
    std::map<uint64_t, const ir::Variable*> locals_;  // by declaration
    std::map<uint64_t, size_t> parameters_;           // integrator parameters
    std::map<const FunctionItem*, size_t> functions_; // lowered or being lowered
    std::vector<std::pair<const FunctionItem*, size_t>> pending_;
};

Type Lowering::TypeOf(const sema::Type* t, SourceRange where) const {
    if (!t) {
        throw Unsupported{where, "this expression" + std::string(kNotYet)};
    }
    switch (t->kind) {
    case sema::TypeKind::Void:
        return Type::Of(TypeKind::Void);
    case sema::TypeKind::Bool:
        return Type::Of(TypeKind::Bool);
    case sema::TypeKind::Int:
        return Type::Of(TypeKind::Int);
    case sema::TypeKind::Float:
        return Type::Of(TypeKind::Float);
    case sema::TypeKind::Rgb:
        return Type::Of(TypeKind::Rgb);
    case sema::TypeKind::Runtime:
        if (t->runtime == sema::RuntimeKind::Path) {
            return Type::Of(TypeKind::Path);
        }
        if (t->runtime == sema::RuntimeKind::Candidate) {
            return Type::Of(TypeKind::Candidate);
        }
        if (t->runtime == sema::RuntimeKind::Vertex) {
            return Type::Of(TypeKind::Vertex);
        }
        break;
    case sema::TypeKind::Array:
        if (t->element->Is(sema::TypeKind::Runtime)
            && t->element->runtime == sema::RuntimeKind::Path) {
            return Type::Of(TypeKind::PathArray);
        }
        break;
    case sema::TypeKind::Tuple: {
        Type tuple = Type::Of(TypeKind::Tuple);
        for (const sema::Type* e : t->elements) {
            tuple.elements.push_back(TypeOf(e, where));
        }
        return tuple;
    }
    default:
        break;
    }
    throw Unsupported{where, "a value of type '" + sema::ToString(t) + "'" + kNotYet};
}

ir::Location Lowering::LocationOf(SourceRange r) const {
    const LineColumn p = module_.file->Position(r.begin.offset);
    return {module_.file->Name(), p.line, p.column};
}

const ir::Variable* Lowering::Declare(const Identifier& name, bool isMutable) {
    auto v = std::make_unique<ir::Variable>();
    v->name = name.name;
    v->type = TypeOf(semantics_.TypeOfLocal(name.range), name.range);
    v->id = static_cast<int>(function_->variables.size());
    v->isMutable = isMutable;
    const ir::Variable* raw = v.get();
    function_->variables.push_back(std::move(v));
    locals_[sema::Semantics::Key(name.range)] = raw;
    return raw;
}

ir::StmtPtr Lowering::Make(ir::StmtKind kind, SourceRange where, std::vector<ir::ExprPtr> operands,
                           const ir::Variable* variable) {
    auto s = std::make_shared<ir::Stmt>();
    s->kind = kind;
    s->location = LocationOf(where);
    s->operands = std::move(operands);
    s->variable = variable;
    return s;
}

ir::ExprPtr Lowering::LowerAs(const Expr& e, const Type& wanted) {
    return Convert(Lower(e), wanted);
}

ir::ExprPtr Lowering::Convert(ir::ExprPtr value, const Type& wanted) {
    // The one implicit conversion of the language: an int where a float is expected.
    if (value->type.Is(TypeKind::Int) && (wanted.Is(TypeKind::Float) || wanted.Is(TypeKind::Rgb))) {
        ir::ExprPtr converted =
            ir::MakeExpr(ir::ExprKind::Builtin, Type::Of(TypeKind::Float), {value});
        std::const_pointer_cast<ir::Expr>(converted)->builtin = BuiltinId::ToFloat;
        return converted;
    }
    return value;
}

ir::ExprPtr Lowering::Lower(const Expr& e) {
    using K = ir::ExprKind;
    switch (e.kind) {
    case ExprKind::IntLiteral: {
        auto x = std::make_shared<ir::Expr>(*ir::MakeExpr(K::IntLiteral, Type::Of(TypeKind::Int)));
        x->integer = static_cast<int64_t>(e.As<IntLiteralExpr>()->value);
        return x;
    }
    case ExprKind::FloatLiteral: {
        auto x =
            std::make_shared<ir::Expr>(*ir::MakeExpr(K::FloatLiteral, Type::Of(TypeKind::Float)));
        x->spelling = e.As<FloatLiteralExpr>()->spelling;
        return x;
    }
    case ExprKind::BoolLiteral: {
        auto x =
            std::make_shared<ir::Expr>(*ir::MakeExpr(K::BoolLiteral, Type::Of(TypeKind::Bool)));
        x->integer = e.As<BoolLiteralExpr>()->value ? 1 : 0;
        return x;
    }
    case ExprKind::Name:
        return Name(*e.As<NameExpr>());
    case ExprKind::Unary: {
        const auto& u = *e.As<UnaryExpr>();
        auto x =
            std::make_shared<ir::Expr>(*ir::MakeExpr(K::Unary, TypeOf(e), {Lower(*u.operand)}));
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
        auto x = std::make_shared<ir::Expr>(
            *ir::MakeExpr(K::Binary, result, {LowerAs(*b.lhs, wanted), LowerAs(*b.rhs, wanted)}));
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
            auto x =
                std::make_shared<ir::Expr>(*ir::MakeExpr(ir::ExprKind::Local, it->second->type));
            x->variable = it->second;
            return x;
        }
        if (const auto it = parameters_.find(key); it != parameters_.end()) {
            auto x = std::make_shared<ir::Expr>(
                *ir::MakeExpr(ir::ExprKind::Parameter, out_.parameters[it->second].type));
            x->integer = static_cast<int64_t>(it->second);
            return x;
        }
    }
    if (r && r->kind == sema::Resolution::Kind::Builtin) {
        if (const std::optional<BuiltinId> b = FindIntegratorBuiltin(e.name, 0)) {
            auto x = std::make_shared<ir::Expr>(
                *ir::MakeExpr(ir::ExprKind::Builtin, Type::Of(TypeKind::Float)));
            x->builtin = *b;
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
        return Builtin(callee->name, e);
    }
    if (!function) {
        throw Unsupported{callee->range,
                          "calling '" + callee->name + "' in an integrator" + std::string(kNotYet)};
    }
    const size_t index = FunctionIndex(*function, *owner);
    std::vector<ir::ExprPtr> args;
    for (size_t i = 0; i < ordered.size(); ++i) {
        if (!ordered[i]) {
            throw Unsupported{e.range, "a call without every argument"};
        }
        const sema::Type* p = semantics_.TypeOfLocal(function->signature.parameters[i].name.range);
        args.push_back(LowerAs(*ordered[i], TypeOf(p, ordered[i]->range)));
    }
    auto x =
        std::make_shared<ir::Expr>(*ir::MakeExpr(ir::ExprKind::Call, TypeOf(e), std::move(args)));
    x->integer = static_cast<int64_t>(index);
    return x;
}

ir::ExprPtr Lowering::Builtin(const std::string& name, const CallExpr& e) {
    using K = ir::ExprKind;
    if (name == "Path" && e.arguments.empty()) {
        return ir::MakeExpr(K::NewPath, Type::Of(TypeKind::Path));
    }
    if (name == "integrand" && e.arguments.size() == 1) {
        return ir::MakeExpr(K::PathIntegrand, Type::Of(TypeKind::Rgb), Arguments(e));
    }
    const auto b = FindIntegratorBuiltin(name, static_cast<int>(e.arguments.size()));
    if (!b) {
        throw Unsupported{e.callee->range, "'" + name + "'" + kNotYet};
    }
    const Type result = TypeOf(e);
    std::vector<ir::ExprPtr> args;
    for (const Argument& a : e.arguments) {
        if (a.name) {
            throw Unsupported{a.name->range, "named arguments of '" + name + "'" + kNotYet};
        }
        // Arguments of float results and of rgb(...) are floats; min and max of mixed
        // arguments compare floats.
        const bool floats = BuiltinInfo(*b).result != BuiltinResult::Int
                            && (result.Is(TypeKind::Float) || result.Is(TypeKind::Rgb));
        args.push_back(floats ? LowerAs(*a.value, Type::Of(TypeKind::Float)) : Lower(*a.value));
    }
    auto x = std::make_shared<ir::Expr>(*ir::MakeExpr(K::Builtin, result, std::move(args)));
    x->builtin = *b;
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

void Lowering::Block(const frontend::Block& block, ir::Body& out) {
    for (const StmtPtr& s : block.statements) {
        Statement(*s, out);
    }
    if (block.tail) {
        throw Unsupported{block.tail->range, "a block's value is only allowed in if-expressions"};
    }
}

void Lowering::Bind(const Binding& b, ir::ExprPtr value, ir::Body& out, SourceRange where) {
    if (b.name) {
        const ir::Variable* v = Declare(*b.name, false);
        out.push_back(Make(ir::StmtKind::Declare, where, {Convert(value, v->type)}, v));
        return;
    }
    // A tuple taken apart: its elements, each from the tuple evaluated once.
    for (size_t i = 0; i < b.elements.size(); ++i) {
        auto element = std::make_shared<ir::Expr>(
            *ir::MakeExpr(ir::ExprKind::TupleElement, value->type.elements.at(i), {value}));
        element->integer = static_cast<int64_t>(i);
        Bind(b.elements[i], element, out, where);
    }
}

void Lowering::Statement(const Stmt& s, ir::Body& out) {
    using SK = ir::StmtKind;
    switch (s.kind) {
    case StmtKind::Let: {
        const auto& let = *s.As<LetStmt>();
        ir::ExprPtr value = Lower(*let.value);
        if (!let.binding.name && value->kind != ir::ExprKind::Local) {
            // Evaluated once into a local of its own, then taken apart.
            auto tuple = std::make_unique<ir::Variable>();
            tuple->name = "tuple";
            tuple->type = value->type;
            tuple->id = static_cast<int>(function_->variables.size());
            const ir::Variable* v = tuple.get();
            function_->variables.push_back(std::move(tuple));
            out.push_back(Make(SK::Declare, s.range, {value}, v));
            auto local = std::make_shared<ir::Expr>(*ir::MakeExpr(ir::ExprKind::Local, v->type));
            local->variable = v;
            value = local;
        }
        Bind(let.binding, value, out, s.range);
        return;
    }
    case StmtKind::Var: {
        const auto& var = *s.As<VarStmt>();
        const ir::Variable* v = Declare(var.name, true);
        out.push_back(Make(SK::Declare, s.range, {LowerAs(*var.value, v->type)}, v));
        return;
    }
    case StmtKind::Assign: {
        const auto& a = *s.As<AssignStmt>();
        const ir::ExprPtr target = Lower(*a.target);
        if (target->kind != ir::ExprKind::Local) {
            throw Unsupported{a.target->range, "assigning to this" + std::string(kNotYet)};
        }
        auto stmt = std::make_shared<ir::Stmt>(
            *Make(SK::Assign, s.range, {LowerAs(*a.value, target->type)}, target->variable));
        stmt->assignOp = static_cast<ir::AssignOp>(a.op);
        out.push_back(stmt);
        return;
    }
    case StmtKind::If: {
        const auto& i = *s.As<IfStmt>();
        auto stmt = std::make_shared<ir::Stmt>(*Make(SK::If, s.range, {Lower(*i.condition)}));
        Block(*i.thenBlock, stmt->body);
        if (i.elseBranch) {
            Statement(*i.elseBranch, stmt->otherwise);
        }
        out.push_back(stmt);
        return;
    }
    case StmtKind::While: {
        const auto& w = *s.As<WhileStmt>();
        auto stmt = std::make_shared<ir::Stmt>(*Make(SK::While, s.range, {Lower(*w.condition)}));
        Block(*w.body, stmt->body);
        out.push_back(stmt);
        return;
    }
    case StmtKind::For:
        For(*s.As<ForStmt>(), out);
        return;
    case StmtKind::Return: {
        const auto& r = *s.As<ReturnStmt>();
        out.push_back(Make(SK::Return, s.range,
                           r.value ? std::vector{LowerAs(*r.value, function_->result)}
                                   : std::vector<ir::ExprPtr>{}));
        return;
    }
    case StmtKind::Break:
        out.push_back(Make(SK::Break, s.range));
        return;
    case StmtKind::Continue:
        out.push_back(Make(SK::Continue, s.range));
        return;
    case StmtKind::Expr:
        ExpressionStatement(*s.As<ExprStmt>()->expr, out, s.range);
        return;
    case StmtKind::Block: {
        auto stmt = std::make_shared<ir::Stmt>(*Make(SK::Block, s.range));
        Block(*s.As<BlockStmt>()->block, stmt->body);
        out.push_back(stmt);
        return;
    }
    }
}

// append and sample are statements of the IR: they change the path they are called on.
void Lowering::ExpressionStatement(const Expr& e, ir::Body& out, SourceRange where) {
    const auto* call = e.As<CallExpr>();
    const auto* member = call ? call->callee->As<MemberExpr>() : nullptr;
    if (member && (member->member.name == "append" || member->member.name == "sample")) {
        const ir::ExprPtr base = Lower(*member->base);
        if (base->kind != ir::ExprKind::Local) {
            throw Unsupported{member->base->range, "'" + member->member.name
                                                       + "' on a path that is not a local"
                                                       + kNotYet};
        }
        if (base->type.Is(TypeKind::PathArray)) {
            out.push_back(Make(ir::StmtKind::ArrayAppend, where, Arguments(*call), base->variable));
            return;
        }
        if (member->member.name == "sample") {
            out.push_back(Make(ir::StmtKind::Sample, where, {}, base->variable));
            return;
        }
        const auto* name =
            call->arguments.empty() ? nullptr : call->arguments[0].value->As<NameExpr>();
        const sema::Resolution* r = name ? semantics_.ResolutionOf(*name) : nullptr;
        const auto* ext =
            r && r->kind == sema::Resolution::Kind::Item ? r->item->As<ExternItem>() : nullptr;
        if (!ext || !ext->isStrategy) {
            throw Unsupported{call->range, "append takes a strategy the runtime implements (see "
                                           "stdlib/path/strategies.aeth)"};
        }
        const std::optional<RuntimeStrategy> strategy = FindRuntimeStrategy(name->name);
        if (!strategy) {
            throw Unsupported{name->range,
                              "extern strategy '" + name->name
                                  + "' has no implementation in the runtime",
                              DiagnosticKind::NoRuntimeStrategy};
        }
        auto stmt = std::make_shared<ir::Stmt>(
            *Make(ir::StmtKind::Append, where, Arguments(*call, 1), base->variable));
        stmt->strategy = *strategy;
        out.push_back(stmt);
        return;
    }
    out.push_back(Make(ir::StmtKind::Evaluate, where, {Lower(e)}));
}

void Lowering::For(const ForStmt& s, ir::Body& out) {
    if (s.end) {
        const ir::ExprPtr begin = Lower(*s.begin), end = Lower(*s.end);
        auto stmt = std::make_shared<ir::Stmt>(
            *Make(ir::StmtKind::ForRange, s.range, {begin, end}, Declare(s.variable, false)));
        Block(*s.body, stmt->body);
        out.push_back(stmt);
        return;
    }
    const auto* call = s.begin->As<CallExpr>();
    const auto* callee = call ? call->callee->As<NameExpr>() : nullptr;
    const sema::Resolution* r = callee ? semantics_.ResolutionOf(*callee) : nullptr;
    if (r && r->kind == sema::Resolution::Kind::Builtin && callee->name == "combine") {
        static const std::map<std::string, ir::Heuristic> kHeuristics = {
            {"balance", ir::Heuristic::Balance},
            {"power", ir::Heuristic::Power},
            {"cutoff", ir::Heuristic::Cutoff},
            {"maximum", ir::Heuristic::Maximum}};
        const std::string h = call->genericArgs.empty() ? "balance" : call->genericArgs[0].name;
        std::vector<ir::ExprPtr> candidates = Arguments(*call);
        const bool array = candidates.size() == 1 && candidates[0]->type.Is(TypeKind::PathArray);
        if (candidates.empty() || candidates.size() > kMaxCombineCandidates
            || (!array && std::any_of(candidates.begin(), candidates.end(), [](const auto& c) {
                   return !c->type.Is(TypeKind::Path);
               }))) {
            throw Unsupported{call->range, "combine takes 1 to "
                                               + std::to_string(kMaxCombineCandidates)
                                               + " candidate paths (or one [Path])"};
        }
        auto stmt = std::make_shared<ir::Stmt>(*Make(
            ir::StmtKind::Combine, s.range, std::move(candidates), Declare(s.variable, false)));
        stmt->heuristic = kHeuristics.at(h);
        Block(*s.body, stmt->body);
        for (const ir::ExprPtr& c : stmt->operands) {
            stmt->copied.push_back(c->kind == ir::ExprKind::Local
                                   && ir::Changes(stmt->body, c->variable, ir::Change::Mutating));
        }
        out.push_back(stmt);
        return;
    }
    const ir::ExprPtr sequence = Lower(*s.begin);
    if (!sequence->type.Is(TypeKind::PathArray)) {
        throw Unsupported{s.begin->range, "iterating over this" + std::string(kNotYet)};
    }
    auto stmt = std::make_shared<ir::Stmt>(
        *Make(ir::StmtKind::ForEach, s.range, {sequence}, Declare(s.variable, false)));
    Block(*s.body, stmt->body);
    out.push_back(stmt);
}

size_t Lowering::FunctionIndex(const FunctionItem& f, const sema::LoadedModule& owner) {
    if (const auto it = functions_.find(&f); it != functions_.end()) {
        return it->second;
    }
    if (&owner != &module_) {
        throw Unsupported{f.name.range, "calling a function of another module from an integrator"
                                            + std::string(kNotYet)};
    }
    const size_t index = out_.functions.size();
    out_.functions.emplace_back();
    out_.functions.back().name = f.name.name;
    functions_[&f] = index;
    pending_.push_back({&f, index});
    return index;
}

void Lowering::LowerFunction(const FunctionItem& f, size_t index) {
    ir::Function& fn = out_.functions[index];
    function_ = &fn;
    const auto result = semantics_.resultTypes.find(&f.signature);
    fn.result = TypeOf(result == semantics_.resultTypes.end() ? nullptr : result->second, f.range);
    for (const Parameter& p : f.signature.parameters) {
        fn.parameters.push_back(Declare(p.name, false));
    }
    ir::Body body;
    Block(*f.body, body);
    out_.functions[index].body = std::move(body);
    function_ = nullptr;
}

ir::Integrator Lowering::Run() {
    out_.name = integrator_.name.name;
    out_.sourceFile = module_.file->Name();
    for (const Parameter& p : integrator_.parameters) {
        ir::IntegratorParameter param;
        param.name = p.name.name;
        param.type = TypeOf(semantics_.TypeOfLocal(p.name.range), p.range);
        if (!param.type.Is(TypeKind::Int) && !param.type.Is(TypeKind::Float)
            && !param.type.Is(TypeKind::Bool)) {
            throw Unsupported{p.range, "integrator parameters are int, float or bool"};
        }
        const Expr* e = p.defaultValue.get();
        if (!e) {
            throw Unsupported{p.range, "integrator parameters need a default value"};
        }
        double sign = 1;
        if (const auto* u = e->As<UnaryExpr>(); u && u->op == UnaryOp::Negate) {
            sign = -1;
            e = u->operand.get();
        }
        if (const auto* i = e->As<IntLiteralExpr>()) {
            param.defaultValue = sign * static_cast<double>(i->value);
        } else if (const auto* f = e->As<FloatLiteralExpr>()) {
            param.defaultValue = sign * std::stod(f->spelling);
        } else if (const auto* b = e->As<BoolLiteralExpr>(); b && sign > 0) {
            param.defaultValue = b->value ? 1 : 0;
        } else {
            throw Unsupported{e->range, "an integrator parameter's default must be a literal"};
        }
        parameters_[sema::Semantics::Key(p.name.range)] = out_.parameters.size();
        out_.parameters.push_back(std::move(param));
    }
    const FunctionItem* pixel = nullptr;
    for (const auto& f : integrator_.functions) {
        const size_t index = FunctionIndex(*f, module_);
        if (f->name.name == "pixel") {
            pixel = f.get();
            out_.entry = index;
        }
    }
    if (!pixel) {
        throw Unsupported{integrator_.name.range,
                          "the integrator needs an entry point `fn pixel(x: int, y: int)`"};
    }
    // Functions are lowered in the order they are first named; calls add more.
    for (size_t next = 0; next < pending_.size(); ++next) {
        const auto [f, index] = pending_[next];
        LowerFunction(*f, index);
    }
    return std::move(out_);
}

} // namespace

bool DefinesIntegrator(const sema::LoadedModule& module) {
    for (const ItemPtr& item : module.ast.items) {
        if (item->As<IntegratorItem>()) {
            return true;
        }
    }
    return false;
}

std::optional<ir::Integrator> LowerIntegrator(const sema::Program&,
                                              const sema::LoadedModule& module,
                                              const sema::Semantics& semantics,
                                              std::string_view name, DiagnosticEngine& diags) {
    std::vector<const IntegratorItem*> found;
    for (const ItemPtr& item : module.ast.items) {
        if (const auto* i = item->As<IntegratorItem>();
            i && (name.empty() || i->name.name == name)) {
            found.push_back(i);
        }
    }
    if (found.size() != 1) {
        const std::string what =
            name.empty() ? "an integrator" : "integrator '" + std::string(name) + "'";
        diags.Report(DiagnosticKind::NoSuchIntegrator, SourceRange::Point({module.file->Id(), 0}),
                     found.empty() ? module.name + " defines no " + what.substr(what.find(' ') + 1)
                                   : module.name
                                         + " defines several integrators; keep one per "
                                           "module to render it");
        return std::nullopt;
    }
    try {
        return Lowering(semantics, module, *found.front()).Run();
    } catch (const Unsupported& u) {
        diags.Report(u.kind, u.range, u.message);
        return std::nullopt;
    }
}

} // namespace aether::lower
