#include "lower/integrator_lowering_impl.h"
#include "lower/strategy_derivation.h"

#include <functional>

namespace aether::lower {

namespace integrator_lowering {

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
    case sema::TypeKind::Vector:
        if (t->width == 2) {
            return Type::Of(TypeKind::Vec2);
        }
        break;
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
    v->id = static_cast<int>(Current().variables.size());
    v->isMutable = isMutable;
    const ir::Variable* raw = v.get();
    Current().variables.push_back(std::move(v));
    locals_[sema::Semantics::Key(name.range)] = raw;
    return raw;
}

std::shared_ptr<ir::Stmt> Lowering::Make(ir::StmtKind kind, SourceRange where,
                                         std::vector<ir::ExprPtr> operands,
                                         const ir::Variable* variable) {
    auto s = std::make_shared<ir::Stmt>();
    s->kind = kind;
    s->location = LocationOf(where);
    s->operands = std::move(operands);
    s->variable = variable;
    return s;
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
        auto element =
            ir::MakeExpr(ir::ExprKind::TupleElement, value->type.elements.at(i), {value});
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
            tuple->id = static_cast<int>(Current().variables.size());
            const ir::Variable* v = tuple.get();
            Current().variables.push_back(std::move(tuple));
            out.push_back(Make(SK::Declare, s.range, {value}, v));
            auto local = ir::MakeExpr(ir::ExprKind::Local, v->type);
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
        auto stmt = Make(SK::Assign, s.range, {LowerAs(*a.value, target->type)}, target->variable);
        stmt->assignOp = static_cast<ir::AssignOp>(a.op);
        out.push_back(stmt);
        return;
    }
    case StmtKind::If: {
        const auto& i = *s.As<IfStmt>();
        auto stmt = Make(SK::If, s.range, {Lower(*i.condition)});
        Block(*i.thenBlock, stmt->body);
        if (i.elseBranch) {
            Statement(*i.elseBranch, stmt->otherwise);
        }
        out.push_back(stmt);
        return;
    }
    case StmtKind::While: {
        const auto& w = *s.As<WhileStmt>();
        auto stmt = Make(SK::While, s.range, {Lower(*w.condition)});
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
                           r.value ? std::vector{LowerAs(*r.value, Current().result)}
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
        auto stmt = Make(SK::Block, s.range);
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
    const auto* object = member ? member->base->As<NameExpr>() : nullptr;
    const sema::Resolution* film = object ? semantics_.ResolutionOf(*object) : nullptr;
    if (film && film->kind == sema::Resolution::Kind::Builtin && object->name == "film") {
        if (member->member.name != "record" || call->arguments.size() != 2) {
            throw Unsupported{member->member.range, "'film." + member->member.name + "'" + kNotYet};
        }
        std::vector<ir::ExprPtr> args = Arguments(*call);
        args[1] = Convert(args[1], Type::Of(TypeKind::Rgb));
        out.push_back(Make(ir::StmtKind::Record, where, std::move(args)));
        return;
    }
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
        // The strategy, by name or as alias.strategy of a module imported under an alias.
        const frontend::Expr* named =
            call->arguments.empty() ? nullptr : call->arguments[0].value.get();
        const auto* name = named ? named->As<NameExpr>() : nullptr;
        const auto* qualified = named ? named->As<MemberExpr>() : nullptr;
        const sema::Resolution* r = name        ? semantics_.ResolutionOf(*name)
                                    : qualified ? semantics_.ItemOf(*qualified)
                                                : nullptr;
        const auto* ext =
            r && r->kind == sema::Resolution::Kind::Item ? r->item->As<ExternItem>() : nullptr;
        if (r && r->kind == sema::Resolution::Kind::Item && r->item->As<StrategyItem>()) {
            auto stmt = Make(ir::StmtKind::Append, where, {}, base->variable);
            stmt->strategy =
                Appended(name ? name->name : qualified->member.name, named->range, *r, *call);
            out.push_back(stmt);
            return;
        }
        if (!name || !ext || !ext->isStrategy) {
            throw Unsupported{call->range, "append takes a strategy: a vertex strategy or one the "
                                           "runtime implements (stdlib/path/strategies.aeth)"};
        }
        const std::optional<RuntimeStrategy> strategy = FindRuntimeStrategy(name->name);
        if (!strategy) {
            throw Unsupported{name->range,
                              "extern strategy '" + name->name
                                  + "' has no implementation in the runtime",
                              DiagnosticKind::NoRuntimeStrategy};
        }
        auto stmt = Make(ir::StmtKind::Append, where, Arguments(*call, 1), base->variable);
        stmt->strategy = *strategy;
        out.push_back(stmt);
        return;
    }
    out.push_back(Make(ir::StmtKind::Evaluate, where, {Lower(e)}));
}

// A strategy of the program that returns a Vertex: compiled with the integrator, numbered in
// the order of first appends.
SlotStrategy Lowering::Appended(const std::string& name, SourceRange at, const sema::Resolution& r,
                                const CallExpr& call) {
    const auto& strategy = *r.item->As<StrategyItem>();
    const auto* result =
        strategy.signature.result ? strategy.signature.result->As<NamedType>() : nullptr;
    if (!result || result->name.name != "Vertex") {
        throw Unsupported{at, "'" + name
                                  + "' is not a vertex strategy: a path appends strategies that "
                                    "return a Vertex"};
    }
    for (const Parameter& p : strategy.signature.parameters) {
        const auto* type = p.type->As<NamedType>();
        if (!type || (type->name.name != "Path" && type->name.name != "Scene")) {
            throw Unsupported{p.range, "a vertex strategy appended to a path takes its Path and "
                                       "Scene only, for now: '"
                                           + p.name.name + "' cannot be passed"};
        }
    }
    if (call.arguments.size() > 1) {
        throw Unsupported{call.arguments[1].value->range,
                          "'" + name + "' takes no arguments besides its path and scene"};
    }
    for (size_t k = 0; k < appended_.size(); ++k) {
        if (appended_[k].item == &strategy) {
            return SlotStrategy::Generated(static_cast<int>(k));
        }
    }
    appended_.push_back({&strategy, r.module});
    return SlotStrategy::Generated(static_cast<int>(appended_.size() - 1));
}

void Lowering::For(const ForStmt& s, ir::Body& out) {
    if (s.end) {
        const ir::ExprPtr begin = Lower(*s.begin), end = Lower(*s.end);
        auto stmt = Make(ir::StmtKind::ForRange, s.range, {begin, end}, Declare(s.variable, false));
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
        auto stmt =
            Make(ir::StmtKind::Combine, s.range, std::move(candidates), Declare(s.variable, false));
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
    auto stmt = Make(ir::StmtKind::ForEach, s.range, {sequence}, Declare(s.variable, false));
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
    current_ = index;
    const auto result = semantics_.resultTypes.find(&f.signature);
    const Type type =
        TypeOf(result == semantics_.resultTypes.end() ? nullptr : result->second, f.range);
    Current().result = type;
    for (const Parameter& p : f.signature.parameters) {
        const ir::Variable* v = Declare(p.name, false);
        Current().parameters.push_back(v);
    }
    ir::Body body;
    Block(*f.body, body);
    Current().body = std::move(body);
}

// A function that calls itself, directly or not, would exhaust a render thread's stack on the
// first path that recursed deeply enough: an error at the call that closes the cycle.
void Lowering::RejectRecursion() const {
    const size_t n = out_.functions.size();
    std::vector<int> state(n, 0); // 0: not visited, 1: on the stack, 2: done
    std::function<void(size_t)> visit = [&](size_t f) {
        state[f] = 1;
        for (const CallEdge& c : calls_) {
            if (c.caller != f) {
                continue;
            }
            if (state[c.callee] == 1) {
                throw Unsupported{c.at, "'" + out_.functions[c.callee].name
                                            + "' calls itself (through this call): recursion"
                                            + kNotYet + "; a loop can do what it does"};
            }
            if (state[c.callee] == 0) {
                visit(c.callee);
            }
        }
        state[f] = 2;
    };
    for (size_t f = 0; f < n; ++f) {
        if (state[f] == 0) {
            visit(f);
        }
    }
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
    RejectRecursion();
    return std::move(out_);
}

} // namespace integrator_lowering

using integrator_lowering::Lowering;
using integrator_lowering::Unsupported;
using namespace frontend;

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
    std::optional<ir::Integrator> integrator;
    std::vector<Lowering::AppendedStrategy> appended;
    try {
        Lowering lowering(semantics, module, *found.front());
        integrator = lowering.Run();
        appended = lowering.AppendedStrategies();
    } catch (const Unsupported& u) {
        diags.Report(u.kind, u.range, u.message);
        return std::nullopt;
    }
    // The appended strategies through the strategy passes, for float code.
    integrator->symbols = std::make_shared<symbolic::Context>();
    SourceMap sources;
    for (const Lowering::AppendedStrategy& a : appended) {
        std::optional<StrategyKernel> kernel =
            DeriveKernel(*a.item, *a.module, semantics, *integrator->symbols, sources, diags,
                         symbolic::GuardTolerance::Float());
        if (!kernel) {
            return std::nullopt;
        }
        if (std::any_of(kernel->branches.begin(), kernel->branches.end(),
                        [](const KernelBranch& b) { return !b.warps.empty(); })) {
            diags.Report(DiagnosticKind::NoSuchIntegrator, a.item->name.range,
                         "a vertex strategy that samples a table is not compiled in integrators "
                         "yet");
            return std::nullopt;
        }
        integrator->vertexStrategies.push_back(std::move(*kernel));
    }
    return integrator;
}

} // namespace aether::lower
