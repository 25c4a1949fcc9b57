// Calls (of items, built-ins, methods and callable values) and member access.
#include "language/runtime_interface.h"
#include "sema/body_checker_impl.h"

#include <algorithm>

namespace aether::sema::body_checking {

const Type* BodyChecker::VisitCall(const CallExpr& e) {
    const auto* name = e.callee->As<NameExpr>();
    const auto* member = e.callee->As<MemberExpr>();
    std::vector<std::string> generic;
    for (const Identifier& g : e.genericArgs) {
        generic.push_back(g.name);
    }
    if (name && name->name == "combine" && !FindLocal(name->name)) {
        for (const Identifier& h : e.genericArgs) {
            if (!IsHeuristic(h.name)) {
                diags_.Report(DiagnosticKind::UnknownHeuristic, h.range,
                              "unknown MIS heuristic '" + h.name
                                  + "' (expected balance, power, cutoff or maximum)");
                for (const Argument& a : e.arguments) {
                    Visit(*a.value);
                }
                return types_.Error();
            }
        }
    }
    // A name: a local callable, an item, or a built-in function or type.
    if (name) {
        if (Local* local = FindLocal(name->name)) {
            local->used = true;
            Index(name->range, local->range, SymbolKind::Local, name->name, local->type);
            Resolve(*name, {Resolution::Kind::Local, local->range, nullptr, nullptr, nullptr});
            const CallArguments args = CheckArguments(e);
            const Type* t = local->type;
            if (t->Is(TypeKind::Callable)) {
                return t->result;
            }
            if (!t->IsOpaque()) {
                diags_.Report(DiagnosticKind::NotCallable, e.callee->range,
                              "'" + name->name + "' of type " + Quote(t) + " cannot be called");
            }
            return types_.Unknown();
        }
        if (const Visible* v = FindItem(name->name, name->range)) {
            IndexItem(name->range, *v);
            Resolve(*name, {Resolution::Kind::Item, {}, v->item, v->from, nullptr});
            if (const auto* x = v->item->As<ExternItem>(); x && !x->isStrategy) {
                CheckOpaqueCall(e, "the external function '" + name->name + "'");
            }
            const CallArguments args = CheckArguments(e);
            return CheckItemCall(e, *v, args);
        }
        if (const Builtin* b = FindBuiltin(name->name)) {
            const bool allowed = CheckBuiltinContext(*b, name->range);
            Index(name->range, std::nullopt, SymbolKind::Builtin, name->name, nullptr);
            Resolve(*name, {Resolution::Kind::Builtin, {}, nullptr, nullptr, b});
            const CallArguments args = CheckArguments(e);
            if (!allowed) {
                return types_.Error();
            }
            if (b->kind == BuiltinKind::Constant || b->kind == BuiltinKind::Global) {
                diags_.Report(DiagnosticKind::NotCallable, e.callee->range,
                              "'" + name->name + "' cannot be called");
                return types_.Error();
            }
            return ReportCall(e, TypeBuiltinCall(name->name, generic, args.types, types_));
        }
        Visit(*e.callee); // undeclared: reported there
        CheckArguments(e);
        return types_.Error();
    }
    // `alias.item(...)`: an item of a module imported under an alias.
    if (member) {
        if (const auto* base = member->base->As<NameExpr>(); base && !FindLocal(base->name)) {
            if (auto alias = FindAlias(base->name); alias && !FindItem(base->name, base->range)) {
                importUsed_[*alias] = true;
                IndexAlias(base->range, base->name, *alias);
                const CallArguments args = CheckArguments(e);
                const LoadedModule* imported = module_.imports[*alias];
                if (!imported) {
                    return types_.Error();
                }
                const Item* item = FindOwnItem(*imported, member->member.name);
                if (!item) {
                    diags_.Report(DiagnosticKind::NotInModule, member->member.range,
                                  "module '" + imported->name + "' has no item '"
                                      + member->member.name + "'");
                    return types_.Error();
                }
                IndexItem(member->member.range, Visible{item, imported, alias});
                return CheckItemCall(e, Visible{item, imported, alias}, args);
            }
        }
        // A method of a built-in type.
        const Type* base = Visit(*member->base);
        if (base == types_.Runtime(RuntimeKind::Scene)) {
            const language::RuntimeMethod* m =
                language::FindRuntimeMethod(language::InterfaceType::Scene, member->member.name);
            if (m && m->lowering == language::MethodLowering::Constant) {
                CheckOpaqueCall(e, "'Scene." + member->member.name + "'");
            }
        }
        const CallArguments args = CheckArguments(e);
        if (base->IsOpaque()) {
            return base;
        }
        const CallTyping typing = TypeMethodCall(base, member->member.name, args.types, types_);
        if (!typing.result && typing.problem.empty()) {
            diags_.Report(DiagnosticKind::NoMember, member->member.range,
                          Quote(base) + " has no method '" + member->member.name + "'");
            return types_.Error();
        }
        return ReportCall(e, typing);
    }
    // Anything else that evaluates to a callable value.
    const Type* callee = Visit(*e.callee);
    CheckArguments(e);
    if (callee->Is(TypeKind::Callable)) {
        return callee->result;
    }
    if (!callee->IsOpaque()) {
        diags_.Report(DiagnosticKind::NotCallable, e.callee->range,
                      "a value of type " + Quote(callee) + " cannot be called");
        return types_.Error();
    }
    return types_.Unknown();
}

const Type* BodyChecker::VisitMember(const MemberExpr& e) {
    // `alias.name`: an item of a module imported under an alias.
    if (const auto* base = e.base->As<NameExpr>(); base && !FindLocal(base->name)) {
        if (auto alias = FindAlias(base->name); alias && !FindItem(base->name, base->range)) {
            importUsed_[*alias] = true;
            IndexAlias(base->range, base->name, *alias);
            const LoadedModule* imported = module_.imports[*alias];
            if (!imported) {
                return types_.Error();
            }
            const Item* item = FindOwnItem(*imported, e.member.name);
            if (!item) {
                diags_.Report(DiagnosticKind::NotInModule, e.member.range,
                              "module '" + imported->name + "' has no item '" + e.member.name
                                  + "'");
                return types_.Error();
            }
            IndexItem(e.member.range, Visible{item, imported, alias});
            program_.semantics.memberItems[&e] = {
                Resolution::Kind::Item, {}, item, imported, nullptr};
            return TypeOfItem(Visible{item, imported, alias});
        }
    }
    const Type* base = Visit(*e.base);
    if (base->IsOpaque()) {
        return base;
    }
    if (base->Is(TypeKind::Struct)) {
        for (const Field& f : base->structItem->fields) {
            if (f.name.name == e.member.name) {
                const Type* type = ResolveTypeIn(*f.type, *program_.owners.at(base->structItem));
                Index(e.member.range, f.name.range, SymbolKind::Field, f.name.name, type);
                return type;
            }
        }
    } else if (const Type* field = TypeField(base, e.member.name, types_)) {
        return field;
    }
    diags_.Report(DiagnosticKind::NoMember, e.member.range,
                  Quote(base) + " has no member '" + e.member.name + "'");
    return types_.Error();
}

BodyChecker::CallArguments BodyChecker::CheckArguments(const CallExpr& e) {
    CallArguments args;
    for (const Argument& a : e.arguments) {
        args.types.push_back(Visit(*a.value));
        args.syntax.push_back(&a);
    }
    return args;
}

const Type* BodyChecker::ReportCall(const CallExpr& e, const CallTyping& typing) {
    if (!typing.result) {
        diags_.Report(DiagnosticKind::ArgumentMismatch, e.range, typing.problem);
        return types_.Error();
    }
    return typing.result;
}

// A call of an item: a function, strategy, mutation or extern with its parameter names
// (for named arguments and defaults), or a struct, whose fields are its parameters.
const Type* BodyChecker::CheckItemCall(const CallExpr& e, const Visible& callee,
                                       const CallArguments& args) {
    std::vector<std::pair<const Identifier*, bool>> parameters; // name, has default
    std::vector<const Type*> parameterTypes;
    const Type* result = types_.Unknown();
    const std::string name = callee.item->name.name;
    if (const auto* s = callee.item->As<StructItem>()) {
        for (const Field& f : s->fields) {
            parameters.push_back({&f.name, false});
            parameterTypes.push_back(ResolveTypeIn(*f.type, *callee.from));
        }
        result = types_.Struct(s);
    } else if (const Signature* signature = SignatureOf(*callee.item)) {
        for (const Parameter& p : signature->parameters) {
            parameters.push_back({&p.name, p.defaultValue != nullptr});
            parameterTypes.push_back(ResolveTypeIn(*p.type, *callee.from));
        }
        result =
            signature->result ? ResolveTypeIn(*signature->result, *callee.from) : types_.Void();
    } else {
        diags_.Report(DiagnosticKind::NotCallable, e.callee->range,
                      "'" + name + "' cannot be called");
        return types_.Error();
    }
    std::vector<bool> given(parameters.size());
    size_t positional = 0;
    for (size_t i = 0; i < args.syntax.size(); ++i) {
        size_t index = positional;
        if (const auto& argName = args.syntax[i]->name) {
            const auto it = std::find_if(parameters.begin(), parameters.end(), [&](const auto& p) {
                return p.first->name == argName->name;
            });
            if (it == parameters.end()) {
                diags_.Report(DiagnosticKind::UnknownNamedArgument, argName->range,
                              "'" + name + "' has no parameter '" + argName->name + "'");
                continue;
            }
            index = size_t(it - parameters.begin());
        } else {
            ++positional;
        }
        if (index >= parameters.size()) {
            diags_.Report(DiagnosticKind::ArgumentMismatch, args.syntax[i]->value->range,
                          "'" + name + "' takes " + std::to_string(parameters.size()) + " argument"
                              + (parameters.size() == 1 ? "" : "s") + ", but "
                              + std::to_string(args.syntax.size()) + " were given");
            return result;
        }
        given[index] = true;
        if (!IsAssignable(args.types[i], parameterTypes[index])) {
            diags_.Report(DiagnosticKind::ArgumentMismatch, args.syntax[i]->value->range,
                          "argument '" + parameters[index].first->name + "' of '" + name
                              + "' expects " + Quote(parameterTypes[index]) + ", found "
                              + Quote(args.types[i]));
        }
    }
    std::vector<const Expr*> ordered(parameters.size(), nullptr);
    for (size_t i = 0, next = 0; i < args.syntax.size(); ++i) {
        const auto& argName = args.syntax[i]->name;
        const auto it =
            !argName ? parameters.end()
                     : std::find_if(parameters.begin(), parameters.end(),
                                    [&](const auto& p) { return p.first->name == argName->name; });
        const size_t index = argName ? size_t(it - parameters.begin()) : next++;
        if (index < ordered.size()) {
            ordered[index] = args.syntax[i]->value.get();
        }
    }
    if (const Signature* signature = SignatureOf(*callee.item)) {
        for (size_t i = 0; i < ordered.size(); ++i) {
            if (!ordered[i]) {
                ordered[i] = signature->parameters[i].defaultValue.get();
            }
        }
    }
    program_.semantics.itemCallArguments[&e] = std::move(ordered);
    program_.semantics.calledItems[&e] = {
        Resolution::Kind::Item, {}, callee.item, callee.from, nullptr};
    for (size_t i = 0; i < parameters.size(); ++i) {
        if (!given[i] && !parameters[i].second) {
            Diagnostic& d = diags_.Report(DiagnosticKind::ArgumentMismatch, e.range,
                                          "missing argument '" + parameters[i].first->name
                                              + "' of '" + name + "'");
            d.notes.push_back({parameters[i].first->range, "declared here"});
        }
    }
    return result;
}

// In a strategy, code the compiler cannot see into (an extern fn, a method of the scene)
// can only be used as locally constant: it cannot be differentiated or inverted.
void BodyChecker::CheckOpaqueCall(const CallExpr& e, const std::string& what) {
    if (body_ == Body::Strategy && constantCall_ != &e) {
        diags_.Report(DiagnosticKind::OpaqueCallInStrategy, e.range,
                      what
                          + " is opaque to the compiler, so a strategy can only use it as "
                            "locally constant: write 'constant' before the call");
    }
}

} // namespace aether::sema::body_checking
