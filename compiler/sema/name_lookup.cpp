// Names: the module scope (own and imported items), local scopes, built-ins, suggestions.
#include "sema/body_checker_impl.h"

#include <algorithm>

namespace aether::sema::body_checking {

namespace {

// Levenshtein distance, for "did you mean" suggestions.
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

} // namespace

const Item* BodyChecker::FindOwnItem(const LoadedModule& m, const std::string& name) {
    for (const ItemPtr& item : m.ast.items) {
        if (item->name.name == name) {
            return item.get();
        }
    }
    return nullptr;
}

void BodyChecker::CollectVisibleItems() {
    for (const ItemPtr& item : module_.ast.items) {
        visible_.emplace(item->name.name,
                         std::vector<Visible>{{item.get(), &module_, std::nullopt}});
    }
    for (size_t i = 0; i < module_.imports.size(); ++i) {
        const LoadedModule* imported = module_.imports[i];
        if (!imported || module_.ast.imports[i].alias) {
            continue;
        }
        for (const ItemPtr& item : imported->ast.items) {
            auto& candidates = visible_[item->name.name];
            // The module's own items shadow imported ones.
            if (candidates.empty() || candidates.front().importIndex) {
                candidates.push_back({item.get(), imported, i});
            }
        }
    }
}

std::optional<size_t> BodyChecker::FindAlias(const std::string& name) const {
    for (size_t i = 0; i < module_.ast.imports.size(); ++i) {
        const auto& alias = module_.ast.imports[i].alias;
        if (alias && alias->name == name) {
            return i;
        }
    }
    return std::nullopt;
}

const Visible* BodyChecker::FindItem(const std::string& name, SourceRange use) {
    const auto it = visible_.find(name);
    if (it == visible_.end() || it->second.empty()) {
        return nullptr;
    }
    const std::vector<Visible>& candidates = it->second;
    if (candidates.size() > 1) {
        Diagnostic& d = diags_.Report(
            DiagnosticKind::AmbiguousName, use,
            "'" + name
                + "' is defined by more than one imported module; import one of them with "
                  "'as' and qualify the name");
        for (const Visible& v : candidates) {
            d.notes.push_back({v.item->name.range, "defined in module '" + v.from->name + "'"});
        }
    }
    if (candidates.front().importIndex) {
        importUsed_[*candidates.front().importIndex] = true;
    }
    return &candidates.front();
}

Local* BodyChecker::FindLocal(const std::string& name) {
    for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
        if (auto it = scope->find(name); it != scope->end()) {
            return &it->second;
        }
    }
    return nullptr;
}

void BodyChecker::Index(SourceRange use, std::optional<SourceRange> declaration, SymbolKind kind,
                        const std::string& name, const Type* type, const Item* item,
                        bool isDeclaration) {
    if (!program_.index) {
        return;
    }
    // Built-in functions are typed at their calls: Unknown says nothing worth showing.
    const bool typed = type && !type->Is(TypeKind::Unknown) && !type->Is(TypeKind::Error);
    program_.index->Add(
        {use, declaration, kind, name, typed ? ToString(type) : "", item, isDeclaration});
}

void BodyChecker::IndexItem(SourceRange use, const Visible& v, bool isDeclaration) {
    const Type* type =
        v.item->As<StructItem>() ? types_.Struct(v.item->As<StructItem>()) : TypeOfItem(v);
    Index(use, v.item->name.range, SymbolKind::Item, v.item->name.name, type, v.item,
          isDeclaration);
}

void BodyChecker::IndexAlias(SourceRange use, const std::string& alias, size_t import) {
    Index(use, module_.ast.imports[import].range, SymbolKind::Module, alias, types_.Module());
}

void BodyChecker::Declare(const Identifier& name, const Type* type, bool warnIfUnused) {
    Index(name.range, name.range, SymbolKind::Local, name.name, type, nullptr, true);
    program_.semantics.localTypes[Semantics::Key(name.range)] = type;
    // A later binding of the same name in the same block shadows the earlier one.
    scopes_.back()[name.name] =
        Local{name.range, type, false, warnIfUnused && !name.name.starts_with('_')};
}

void BodyChecker::DeclareBinding(const Binding& b, const Type* type) {
    if (b.name) {
        Declare(*b.name, type, /*warnIfUnused=*/true);
        return;
    }
    const bool tuple = type->Is(TypeKind::Tuple) && type->elements.size() == b.elements.size();
    if (!tuple && !type->IsOpaque()) {
        diags_.Report(DiagnosticKind::TypeMismatch, b.range,
                      "cannot take a value of type " + Quote(type) + " apart into "
                          + std::to_string(b.elements.size()) + " names");
    }
    for (size_t i = 0; i < b.elements.size(); ++i) {
        DeclareBinding(b.elements[i], tuple ? type->elements[i] : types_.Error());
    }
}

void BodyChecker::PopScope() {
    for (const auto& [name, local] : scopes_.back()) {
        if (local.warnIfUnused && !local.used) {
            unused_.push_back({local.range, name});
        }
    }
    scopes_.pop_back();
}

const Type* BodyChecker::ResolveName(const NameExpr& e) {
    const std::string& name = e.name;
    const SourceRange range = e.range;
    if (Local* local = FindLocal(name)) {
        local->used = true;
        Index(range, local->range, SymbolKind::Local, name, local->type);
        Resolve(e, {Resolution::Kind::Local, local->range, nullptr, nullptr, nullptr});
        return local->type;
    }
    if (const Visible* v = FindItem(name, range)) {
        IndexItem(range, *v);
        Resolve(e, {Resolution::Kind::Item, {}, v->item, v->from, nullptr});
        return TypeOfItem(*v);
    }
    if (const Builtin* b = FindBuiltin(name)) {
        Resolve(e, {Resolution::Kind::Builtin, {}, nullptr, nullptr, b});
        if (!CheckBuiltinContext(*b, range)) {
            return types_.Error();
        }
        const Type* type = types_.Unknown(); // built-in functions are typed where called
        if (b->kind == BuiltinKind::Constant) {
            type = types_.Float();
        } else if (b->kind == BuiltinKind::Global) {
            type = types_.Runtime(RuntimeKind::Film);
        }
        Index(range, std::nullopt, SymbolKind::Builtin, name, type);
        return type;
    }
    if (auto alias = FindAlias(name)) {
        IndexAlias(range, name, *alias);
        Resolve(e, {Resolution::Kind::Module, {}, nullptr, nullptr, nullptr});
        return types_.Module();
    }
    diags_.Report(DiagnosticKind::UndeclaredName, range,
                  "use of undeclared name '" + name + "'" + Suggestion(name, false));
    return types_.Error();
}

// False (after a diagnostic) if `b` may not be used in the current body.
bool BodyChecker::CheckBuiltinContext(const Builtin& b, SourceRange range) {
    if (b.context == BuiltinContext::Sampling && !IsSampling(body_)) {
        diags_.Report(DiagnosticKind::SamplingOutsideSampling, range,
                      "'" + std::string(b.name)
                          + "' draws random numbers, which only strategies and mutations may "
                            "do; it cannot be used in "
                          + Describe(body_));
    } else if (b.context == BuiltinContext::Estimation && IsSampling(body_)) {
        diags_.Report(DiagnosticKind::EstimationInSampling, range,
                      "'" + std::string(b.name) + "' belongs to integrators and cannot be used in "
                          + Describe(body_));
    } else {
        return true;
    }
    return false;
}

void BodyChecker::ReportLoopInStrategy(SourceRange range) {
    if (body_ == Body::Strategy) {
        diags_.Report(DiagnosticKind::LoopInStrategy, range,
                      "loops are not allowed in a strategy: the operations of a strategy "
                      "must not depend on data, so that its density is one expression");
    }
}

// "; did you mean 'x'?" for the closest visible name, if it is close enough: at most a
// third of the name wrong (at least one edit), and never the whole name (every one-letter
// name is one edit from every other).
std::string BodyChecker::Suggestion(const std::string& name, bool types) {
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

} // namespace aether::sema::body_checking
