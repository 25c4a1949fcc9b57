#include "sema/resolver.h"

#include "frontend/ast_visitor.h"
#include "sema/builtins.h"

#include <algorithm>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace aether::sema {

using namespace frontend;

namespace {

// What kind of body a name is used in: it decides which built-ins and statements are allowed.
enum class Body { Constant, Function, Strategy, Mutation, Integrator };

bool IsSampling(Body b) {
    return b == Body::Strategy || b == Body::Mutation;
}

const char* Describe(Body b) {
    switch (b) {
    case Body::Constant:
        return "a constant";
    case Body::Function:
        return "a function";
    case Body::Strategy:
        return "a strategy";
    case Body::Mutation:
        return "a mutation";
    case Body::Integrator:
        return "an integrator";
    }
    return "a body";
}

// Levenshtein distance, for "did you mean" suggestions on short names.
size_t EditDistance(std::string_view a, std::string_view b) {
    std::vector<size_t> row(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) {
        row[j] = j;
    }
    for (size_t i = 1; i <= a.size(); ++i) {
        size_t diagonal = row[0];
        row[0] = i;
        for (size_t j = 1; j <= b.size(); ++j) {
            const size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] != b[j - 1])});
            diagonal = up;
        }
    }
    return row[b.size()];
}

// A local name: a parameter, a let/var binding or a loop variable.
struct Local {
    SourceRange range;
    bool used = false;
    bool warnIfUnused = false; // bindings, not parameters (a signature is an interface)
};

// An item visible in a module: its own, or one brought in by an unaliased import.
struct Visible {
    const Item* item = nullptr;
    const LoadedModule* from = nullptr; // null for the module's own items
    size_t importIndex = 0;
};

class Resolver : public ExprVisitor<Resolver>,
                 public StmtVisitor<Resolver>,
                 public TypeVisitor<Resolver> {
public:
    Resolver(const LoadedModule& module, DiagnosticEngine& diags)
        : module_(module), diags_(diags), importUsed_(module.imports.size()) {}

    using ExprVisitor::Visit;
    using StmtVisitor::Visit;
    using TypeVisitor::Visit;

    void Run() {
        CollectVisibleItems();
        for (const ItemPtr& item : module_.ast.items) {
            ResolveItem(*item);
        }
        WarnAboutUnusedImports();
        ReportUnusedBindings();
    }

    // ---- types
    void VisitNamed(const NamedType& t) {
        const std::string& name = t.name.name;
        if (const Builtin* b = FindBuiltin(name); b && b->kind == BuiltinKind::Type) {
            return;
        }
        if (const Visible* v = FindItem(name, t.name.range); v && v->item->As<StructItem>()) {
            return;
        }
        diags_.Report(DiagnosticKind::UnknownType, t.name.range,
                      "unknown type '" + name + "'" + Suggestion(name, /*types=*/true));
    }
    void VisitArray(const ArrayType& t) { Visit(*t.element); }
    void VisitTuple(const TupleType& t) {
        for (const TypePtr& e : t.elements) {
            Visit(*e);
        }
    }
    void VisitCallable(const CallableType& t) {
        for (const TypePtr& p : t.parameters) {
            Visit(*p);
        }
        Visit(*t.result);
    }

    // ---- expressions
    void VisitIntLiteral(const IntLiteralExpr&) {}
    void VisitFloatLiteral(const FloatLiteralExpr&) {}
    void VisitStringLiteral(const StringLiteralExpr&) {}
    void VisitBoolLiteral(const BoolLiteralExpr&) {}
    void VisitName(const NameExpr& e) { ResolveName(e.name, e.range); }
    void VisitUnary(const UnaryExpr& e) { Visit(*e.operand); }
    void VisitBinary(const BinaryExpr& e) {
        Visit(*e.lhs);
        Visit(*e.rhs);
    }
    void VisitConstant(const ConstantExpr& e) {
        if (!IsSampling(body_)) {
            diags_.Report(DiagnosticKind::ConstantOutsideSampling, e.range,
                          std::string("'constant' marks locally constant calls of strategies and "
                                      "mutations; it has no meaning in ")
                              + Describe(body_));
        } else if (e.operand->kind != ExprKind::Call) {
            diags_.Report(DiagnosticKind::ConstantNotCall, e.operand->range,
                          "'constant' applies to a call of an external function");
        }
        Visit(*e.operand);
    }
    void VisitCall(const CallExpr& e) {
        Visit(*e.callee);
        const auto* callee = e.callee->As<NameExpr>();
        if (callee && callee->name == "combine" && !FindLocal(callee->name)) {
            for (const Identifier& h : e.genericArgs) {
                if (!IsHeuristic(h.name)) {
                    diags_.Report(DiagnosticKind::UnknownHeuristic, h.range,
                                  "unknown MIS heuristic '" + h.name
                                      + "' (expected balance, power, cutoff or maximum)");
                }
            }
        }
        for (const Argument& a : e.arguments) {
            Visit(*a.value);
        }
    }
    void VisitMember(const MemberExpr& e) {
        // `alias.name`: an item of a module imported under an alias.
        if (const auto* base = e.base->As<NameExpr>(); base && !FindLocal(base->name)) {
            if (auto alias = FindAlias(base->name)) {
                importUsed_[*alias] = true;
                const LoadedModule* imported = module_.imports[*alias];
                if (imported && !FindOwnItem(*imported, e.member.name)) {
                    diags_.Report(DiagnosticKind::NotInModule, e.member.range,
                                  "module '" + imported->name + "' has no item '" + e.member.name
                                      + "'");
                }
                return;
            }
        }
        Visit(*e.base); // other members are fields and methods, checked with types
    }
    void VisitIndex(const IndexExpr& e) {
        Visit(*e.base);
        Visit(*e.index);
    }
    void VisitTuple(const TupleExpr& e) { Elements(e.elements); }
    void VisitArray(const ArrayExpr& e) { Elements(e.elements); }
    void VisitIf(const IfExpr& e) {
        Visit(*e.condition);
        ResolveBlock(*e.thenBlock);
        ResolveBlock(*e.elseBlock);
    }

    // ---- statements
    void VisitLet(const LetStmt& s) {
        if (s.type) {
            Visit(*s.type);
        }
        Visit(*s.value); // the new names are not visible in their own initializer
        DeclareBinding(s.binding);
    }
    void VisitVar(const VarStmt& s) {
        if (body_ == Body::Strategy) {
            diags_.Report(DiagnosticKind::MutationInStrategy, s.range,
                          "'var' is not allowed in a strategy: a strategy is a pure function of "
                          "its uniforms; use 'let'");
        }
        if (s.type) {
            Visit(*s.type);
        }
        Visit(*s.value);
        Declare(s.name, /*warnIfUnused=*/true);
    }
    void VisitAssign(const AssignStmt& s) {
        if (body_ == Body::Strategy) {
            diags_.Report(DiagnosticKind::MutationInStrategy, s.range,
                          "assignment is not allowed in a strategy: a strategy is a pure function "
                          "of its uniforms");
        }
        Visit(*s.target);
        Visit(*s.value);
    }
    void VisitIf(const IfStmt& s) {
        Visit(*s.condition);
        ResolveBlock(*s.thenBlock);
        if (s.elseBranch) {
            Visit(*s.elseBranch);
        }
    }
    void VisitWhile(const WhileStmt& s) {
        ReportLoopInStrategy(s.range);
        Visit(*s.condition);
        ResolveBlock(*s.body);
    }
    void VisitFor(const ForStmt& s) {
        ReportLoopInStrategy(s.range);
        Visit(*s.begin);
        if (s.end) {
            Visit(*s.end);
        }
        scopes_.emplace_back();
        Declare(s.variable, /*warnIfUnused=*/false);
        ResolveBlock(*s.body);
        PopScope();
    }
    void VisitReturn(const ReturnStmt& s) {
        if (s.value) {
            Visit(*s.value);
        }
    }
    void VisitBreak(const BreakStmt&) {}
    void VisitContinue(const ContinueStmt&) {}
    void VisitExpr(const ExprStmt& s) { Visit(*s.expr); }
    void VisitBlock(const BlockStmt& s) { ResolveBlock(*s.block); }

private:
    void Elements(const std::vector<ExprPtr>& elements) {
        for (const ExprPtr& e : elements) {
            Visit(*e);
        }
    }

    // ---- module scope
    static const Item* FindOwnItem(const LoadedModule& m, const std::string& name) {
        for (const ItemPtr& item : m.ast.items) {
            if (item->name.name == name) {
                return item.get();
            }
        }
        return nullptr;
    }

    void CollectVisibleItems() {
        for (const ItemPtr& item : module_.ast.items) {
            visible_.emplace(item->name.name, std::vector<Visible>{{item.get(), nullptr, 0}});
        }
        for (size_t i = 0; i < module_.imports.size(); ++i) {
            const LoadedModule* imported = module_.imports[i];
            if (!imported || module_.ast.imports[i].alias) {
                continue;
            }
            for (const ItemPtr& item : imported->ast.items) {
                auto& candidates = visible_[item->name.name];
                // The module's own items shadow imported ones.
                if (candidates.empty() || candidates.front().from != nullptr) {
                    candidates.push_back({item.get(), imported, i});
                }
            }
        }
    }

    std::optional<size_t> FindAlias(const std::string& name) const {
        for (size_t i = 0; i < module_.ast.imports.size(); ++i) {
            const auto& alias = module_.ast.imports[i].alias;
            if (alias && alias->name == name) {
                return i;
            }
        }
        return std::nullopt;
    }

    const Visible* FindItem(const std::string& name, SourceRange use) {
        const auto it = visible_.find(name);
        if (it == visible_.end() || it->second.empty()) {
            return nullptr;
        }
        const std::vector<Visible>& candidates = it->second;
        if (candidates.size() > 1) {
            Diagnostic& d = diags_.Report(
                DiagnosticKind::AmbiguousName, use,
                "'" + name
                    + "' is defined by more than one imported module; import one of them "
                      "with 'as' and qualify the name");
            for (const Visible& v : candidates) {
                d.notes.push_back({v.item->name.range, "defined in module '" + v.from->name + "'"});
            }
        }
        if (candidates.front().from) {
            importUsed_[candidates.front().importIndex] = true;
        }
        return &candidates.front();
    }

    // ---- local scopes
    Local* FindLocal(const std::string& name) {
        for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
            if (auto it = scope->find(name); it != scope->end()) {
                return &it->second;
            }
        }
        return nullptr;
    }

    void Declare(const Identifier& name, bool warnIfUnused) {
        // A later binding of the same name in the same block shadows the earlier one.
        scopes_.back()[name.name] =
            Local{name.range, false, warnIfUnused && !name.name.starts_with('_')};
    }

    void DeclareBinding(const Binding& b) {
        if (b.name) {
            Declare(*b.name, /*warnIfUnused=*/true);
        }
        for (const Binding& element : b.elements) {
            DeclareBinding(element);
        }
    }

    void PopScope() {
        for (const auto& [name, local] : scopes_.back()) {
            if (local.warnIfUnused && !local.used) {
                unused_.push_back({local.range, name});
            }
        }
        scopes_.pop_back();
    }

    void ResolveBlock(const Block& block) {
        scopes_.emplace_back();
        for (const StmtPtr& s : block.statements) {
            Visit(*s);
        }
        if (block.tail) {
            Visit(*block.tail);
        }
        PopScope();
    }

    void ResolveName(const std::string& name, SourceRange range) {
        if (Local* local = FindLocal(name)) {
            local->used = true;
            return;
        }
        if (FindItem(name, range)) {
            return;
        }
        if (const Builtin* b = FindBuiltin(name)) {
            CheckBuiltinContext(*b, range);
            return;
        }
        if (FindAlias(name)) {
            return; // a module used as a value is diagnosed with types
        }
        diags_.Report(DiagnosticKind::UndeclaredName, range,
                      "use of undeclared name '" + name + "'" + Suggestion(name, false));
    }

    void CheckBuiltinContext(const Builtin& b, SourceRange range) {
        if (b.context == BuiltinContext::Sampling && !IsSampling(body_)) {
            diags_.Report(DiagnosticKind::SamplingOutsideSampling, range,
                          "'" + std::string(b.name)
                              + "' draws random numbers, which only strategies and mutations may "
                                "do; it cannot be used in "
                              + Describe(body_));
        } else if (b.context == BuiltinContext::Estimation && IsSampling(body_)) {
            diags_.Report(DiagnosticKind::EstimationInSampling, range,
                          "'" + std::string(b.name)
                              + "' belongs to integrators and cannot be used in "
                              + Describe(body_));
        }
    }

    void ReportLoopInStrategy(SourceRange range) {
        if (body_ == Body::Strategy) {
            diags_.Report(DiagnosticKind::LoopInStrategy, range,
                          "loops are not allowed in a strategy: the operations of a strategy "
                          "must not depend on data, so that its density is one expression");
        }
    }

    // "; did you mean 'x'?" for the closest visible name, if it is close enough.
    std::string Suggestion(const std::string& name, bool types) {
        // Close enough: at most a third of the name wrong (at least one edit), and never the
        // whole name (every one-letter name is one edit from every other).
        std::string best;
        size_t bestDistance = std::min(std::max<size_t>(1, name.size() / 3), name.size() - 1) + 1;
        auto consider = [&](std::string_view candidate) {
            const size_t d = EditDistance(name, candidate);
            if (d < bestDistance) {
                bestDistance = d;
                best = candidate;
            }
        };
        if (!types) {
            for (const auto& scope : scopes_) {
                for (const auto& [local, _] : scope) {
                    consider(local);
                }
            }
        }
        for (const auto& [item, candidates] : visible_) {
            if (!candidates.empty() && (!types || candidates.front().item->As<StructItem>())) {
                consider(item);
            }
        }
        for (const Builtin& b : AllBuiltins()) {
            if (!types || b.kind == BuiltinKind::Type) {
                consider(b.name);
            }
        }
        return best.empty() ? "" : "; did you mean '" + best + "'?";
    }

    // ---- items
    void ResolveParameters(const std::vector<Parameter>& parameters) {
        for (const Parameter& p : parameters) {
            Visit(*p.type);
            if (p.defaultValue) {
                Visit(*p.defaultValue);
            }
            Declare(p.name, /*warnIfUnused=*/false);
        }
    }

    void ResolveSignature(const Signature& s) {
        ResolveParameters(s.parameters);
        if (s.result) {
            Visit(*s.result);
        }
    }

    template <typename F>
    void InBody(Body body, F f) {
        const Body saved = body_;
        body_ = body;
        scopes_.emplace_back();
        f();
        PopScope();
        body_ = saved;
    }

    void ResolveItem(const Item& item) {
        for (const Attribute& a : item.attributes) {
            for (const Argument& arg : a.arguments) {
                InBody(Body::Constant, [&] { Visit(*arg.value); });
            }
        }
        if (const auto* c = item.As<ConstItem>()) {
            InBody(Body::Constant, [&] {
                if (c->type) {
                    Visit(*c->type);
                }
                Visit(*c->value);
            });
        } else if (const auto* s = item.As<StructItem>()) {
            for (const Field& f : s->fields) {
                Visit(*f.type);
            }
        } else if (const auto* f = item.As<FunctionItem>()) {
            InBody(Body::Function, [&] {
                ResolveSignature(f->signature);
                ResolveBlock(*f->body);
            });
        } else if (const auto* st = item.As<StrategyItem>()) {
            ResolveStrategy(*st);
        } else if (const auto* m = item.As<MutationItem>()) {
            InBody(Body::Mutation, [&] {
                ResolveSignature(m->signature);
                ResolveBlock(*m->body);
            });
        } else if (const auto* e = item.As<ExternItem>()) {
            InBody(Body::Function, [&] { ResolveSignature(e->signature); });
        } else if (const auto* in = item.As<IntegratorItem>()) {
            InBody(Body::Integrator, [&] {
                ResolveParameters(in->parameters);
                for (const auto& fn : in->functions) {
                    Declare(fn->name, /*warnIfUnused=*/false);
                }
                for (const auto& fn : in->functions) {
                    scopes_.emplace_back();
                    ResolveSignature(fn->signature);
                    ResolveBlock(*fn->body);
                    PopScope();
                }
            });
        }
    }

    void ResolveStrategy(const StrategyItem& s) {
        InBody(Body::Strategy, [&] {
            ResolveSignature(s.signature);
            ResolveBlock(*s.body);
            if (s.inverseBody) {
                // The inverse maps a value back to uniforms: deterministic code that sees the
                // strategy's parameters and its own.
                const Body saved = body_;
                body_ = Body::Function;
                scopes_.emplace_back();
                Visit(*s.inverseParameter->type);
                Declare(s.inverseParameter->name, /*warnIfUnused=*/false);
                ResolveBlock(*s.inverseBody);
                PopScope();
                body_ = saved;
            }
        });
        if (!EndsInReturn(*s.body)) {
            diags_.Report(DiagnosticKind::StrategyWithoutReturn, s.name.range,
                          "strategy '" + s.name.name
                              + "' must end with 'return' of the value "
                                "it samples");
        }
    }

    // True if every way through `block` ends in a return (or in the block's value).
    static bool EndsInReturn(const Block& block) {
        return block.tail || (!block.statements.empty() && EndsInReturn(*block.statements.back()));
    }

    static bool EndsInReturn(const Stmt& s) {
        if (s.kind == StmtKind::Return) {
            return true;
        }
        if (const auto* b = s.As<BlockStmt>()) {
            return EndsInReturn(*b->block);
        }
        if (const auto* i = s.As<IfStmt>()) {
            return i->elseBranch && EndsInReturn(*i->thenBlock) && EndsInReturn(*i->elseBranch);
        }
        return false;
    }

    void WarnAboutUnusedImports() {
        for (size_t i = 0; i < module_.imports.size(); ++i) {
            if (module_.imports[i] && !importUsed_[i]) {
                diags_.Report(DiagnosticKind::UnusedImport, module_.ast.imports[i].range,
                              "module '" + module_.imports[i]->name + "' is imported but unused");
            }
        }
    }

    // Unused bindings are reported in source order once the whole module is resolved.
    void ReportUnusedBindings() {
        std::sort(unused_.begin(), unused_.end(), [](const auto& a, const auto& b) {
            return a.first.begin.offset < b.first.begin.offset;
        });
        for (const auto& [range, name] : unused_) {
            diags_.Report(DiagnosticKind::UnusedVariable, range,
                          "'" + name + "' is never used; name it '_" + name
                              + "' if that is intended");
        }
    }

private:
    const LoadedModule& module_;
    DiagnosticEngine& diags_;
    std::unordered_map<std::string, std::vector<Visible>> visible_;
    std::vector<bool> importUsed_;
    std::vector<std::map<std::string, Local>> scopes_;
    std::vector<std::pair<SourceRange, std::string>> unused_;
    Body body_ = Body::Function;
};

} // namespace

void ResolveNames(const LoadedModule& module, DiagnosticEngine& diags) {
    Resolver(module, diags).Run();
}

} // namespace aether::sema
