// Items: each kind of body checked against its signature, and the module-level warnings.
#include "sema/body_checker_impl.h"

#include <algorithm>

namespace aether::sema::body_checking {

void BodyChecker::Run() {
    CollectVisibleItems();
    for (const ItemPtr& item : module_.ast.items) {
        CheckItem(*item);
    }
    WarnAboutUnusedImports();
    ReportUnusedBindings();
}

std::vector<const Type*> BodyChecker::DeclareParameters(const std::vector<Parameter>& parameters) {
    std::vector<const Type*> types;
    for (const Parameter& p : parameters) {
        const Type* type = Visit(*p.type);
        if (p.defaultValue) {
            ExpectType(Visit(*p.defaultValue), type, p.defaultValue->range, "the default value");
        }
        Declare(p.name, type, /*warnIfUnused=*/false);
        types.push_back(type);
    }
    return types;
}

// Checks a body against its signature: parameters in scope, returns of the result type.
void BodyChecker::CheckSignatureAndBody(Body body, const Signature& s, const Block* block) {
    const Body savedBody = body_;
    const ReturnContext savedReturns = returns_;
    body_ = body;
    scopes_.emplace_back();
    DeclareParameters(s.parameters);
    returns_ = {s.result ? Visit(*s.result) : types_.Void(), false};
    program_.semantics.resultTypes[&s] = returns_.type;
    if (block) {
        const Type* tail = CheckBlock(*block);
        if (block->tail) {
            ExpectType(tail, returns_.type, block->tail->range, "the body's value");
        }
    }
    PopScope();
    returns_ = savedReturns;
    body_ = savedBody;
}

void BodyChecker::CheckItem(const Item& item) {
    CheckItemBody(item);
    // After the body: a constant's type is known once its value is checked.
    IndexItem(item.name.range, Visible{&item, &module_, std::nullopt}, /*isDeclaration=*/true);
}

void BodyChecker::CheckItemBody(const Item& item) {
    const Body saved = body_;
    body_ = Body::Constant;
    for (const Attribute& a : item.attributes) {
        for (const Argument& arg : a.arguments) {
            Visit(*arg.value);
        }
    }
    body_ = saved;
    if (const auto* c = item.As<ConstItem>()) {
        body_ = Body::Constant;
        scopes_.emplace_back();
        const Type* declared = c->type ? Visit(*c->type) : nullptr;
        const Type* value = Visit(*c->value);
        if (declared) {
            ExpectType(value, declared, c->value->range, "the constant");
        }
        program_.constTypes.emplace(c, declared ? declared : value);
        PopScope();
        body_ = saved;
    } else if (const auto* s = item.As<StructItem>()) {
        for (const Field& f : s->fields) {
            Index(f.name.range, f.name.range, SymbolKind::Field, f.name.name, Visit(*f.type),
                  nullptr, /*isDeclaration=*/true);
        }
    } else if (const auto* f = item.As<FunctionItem>()) {
        CheckSignatureAndBody(Body::Function, f->signature, f->body.get());
    } else if (const auto* st = item.As<StrategyItem>()) {
        CheckStrategy(*st);
    } else if (const auto* m = item.As<MutationItem>()) {
        CheckSignatureAndBody(Body::Mutation, m->signature, m->body.get());
    } else if (const auto* e = item.As<ExternItem>()) {
        CheckSignatureAndBody(e->isStrategy ? Body::Strategy : Body::Function, e->signature,
                              nullptr);
    } else if (const auto* in = item.As<IntegratorItem>()) {
        CheckIntegrator(*in);
    }
}

void BodyChecker::CheckIntegrator(const IntegratorItem& in) {
    body_ = Body::Integrator;
    scopes_.emplace_back();
    DeclareParameters(in.parameters);
    // The integrator's functions call one another by name.
    for (const auto& fn : in.functions) {
        std::vector<const Type*> parameters;
        for (const Parameter& p : fn->signature.parameters) {
            parameters.push_back(ResolveTypeIn(*p.type, module_));
        }
        const Type* result =
            fn->signature.result ? ResolveTypeIn(*fn->signature.result, module_) : types_.Void();
        Declare(fn->name, types_.Callable(CallableKind::Function, std::move(parameters), result),
                /*warnIfUnused=*/false);
    }
    for (const auto& fn : in.functions) {
        CheckSignatureAndBody(Body::Integrator, fn->signature, fn->body.get());
    }
    PopScope();
    body_ = Body::Function;
}

void BodyChecker::CheckStrategy(const StrategyItem& s) {
    const Body savedBody = body_;
    body_ = Body::Strategy;
    scopes_.emplace_back();
    DeclareParameters(s.signature.parameters);
    const Type* result = Visit(*s.signature.result);
    returns_ = {result, false};
    const Type* tail = CheckBlock(*s.body);
    if (s.body->tail) {
        ExpectType(tail, result, s.body->tail->range, "the strategy's value");
    }
    if (s.inverseBody) {
        // The inverse maps a value back to uniforms: deterministic code that sees the
        // strategy's parameters and its own, and returns the uniforms (any width).
        body_ = Body::Function;
        returns_ = {nullptr, true};
        scopes_.emplace_back();
        const Type* type = Visit(*s.inverseParameter->type);
        ExpectType(result, type, s.inverseParameter->range, "the inverse's parameter");
        Declare(s.inverseParameter->name, type, /*warnIfUnused=*/false);
        CheckBlock(*s.inverseBody);
        PopScope();
    }
    PopScope();
    returns_ = {};
    body_ = savedBody;
    if (!EndsInReturn(*s.body)) {
        diags_.Report(DiagnosticKind::StrategyWithoutReturn, s.name.range,
                      "strategy '" + s.name.name
                          + "' must end with 'return' of the value it samples");
    }
}

// True if every way through `block` ends in a return (or in the block's value).
bool BodyChecker::EndsInReturn(const Block& block) {
    return block.tail || (!block.statements.empty() && EndsInReturn(*block.statements.back()));
}

bool BodyChecker::EndsInReturn(const Stmt& s) {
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

void BodyChecker::WarnAboutUnusedImports() {
    for (size_t i = 0; i < module_.imports.size(); ++i) {
        if (module_.imports[i] && !importUsed_[i]) {
            diags_.Report(DiagnosticKind::UnusedImport, module_.ast.imports[i].range,
                          "module '" + module_.imports[i]->name + "' is imported but unused");
        }
    }
}

// Unused bindings are reported in source order once the whole module is checked.
void BodyChecker::ReportUnusedBindings() {
    std::sort(unused_.begin(), unused_.end(), [](const auto& a, const auto& b) {
        return a.first.begin.offset < b.first.begin.offset;
    });
    for (const auto& [range, name] : unused_) {
        diags_.Report(DiagnosticKind::UnusedVariable, range,
                      "'" + name + "' is never used; name it '_" + name + "' if that is intended");
    }
}

} // namespace aether::sema::body_checking

namespace aether::sema {

void CheckBodies(const LoadedModule& module, ProgramTypes& program,
                 frontend::DiagnosticEngine& diags) {
    body_checking::BodyChecker(module, program, diags).Run();
}

} // namespace aether::sema
