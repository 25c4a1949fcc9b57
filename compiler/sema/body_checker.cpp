#include "sema/body_checker.h"

#include "frontend/ast_visitor.h"
#include "sema/builtin_calls.h"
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

// What kind of body code is in: it decides which built-ins and statements are allowed.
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

std::string Quote(const Type* t) {
    return "'" + ToString(t) + "'";
}

// A local name: a parameter, a let/var binding, a loop variable or an integrator function.
struct Local {
    SourceRange range;
    const Type* type = nullptr;
    bool used = false;
    bool warnIfUnused = false; // bindings, not parameters (a signature is an interface)
};

// An item visible in a module: its own, or one brought in by an unaliased import.
struct Visible {
    const Item* item = nullptr;
    const LoadedModule* from = nullptr; // the module that defines it
    std::optional<size_t> importIndex;  // which import brought it, if any
};

// Where `return` is: the type it must return, or null where any value goes (an inverse).
struct ReturnContext {
    const Type* type = nullptr;
    bool any = false;
};

class BodyChecker : public ExprVisitor<BodyChecker, const Type*>,
                    public StmtVisitor<BodyChecker>,
                    public TypeVisitor<BodyChecker, const Type*> {
public:
    BodyChecker(const LoadedModule& module, ProgramTypes& program, DiagnosticEngine& diags)
        : module_(module), program_(program), types_(program.types), diags_(diags),
          importUsed_(module.imports.size()) {}

    using ExprVisitor::Visit;
    using StmtVisitor::Visit;
    using TypeVisitor::Visit;

    void Run() {
        CollectVisibleItems();
        for (const ItemPtr& item : module_.ast.items) {
            CheckItem(*item);
        }
        WarnAboutUnusedImports();
        ReportUnusedBindings();
    }

    // ---- types written in the source
    const Type* VisitNamed(const NamedType& t) {
        if (const Type* builtin = BuiltinType(t.name.name)) {
            return builtin;
        }
        if (const Visible* v = FindItem(t.name.name, t.name.range)) {
            if (const auto* s = v->item->As<StructItem>()) {
                return types_.Struct(s);
            }
        }
        diags_.Report(DiagnosticKind::UnknownType, t.name.range,
                      "unknown type '" + t.name.name + "'" + Suggestion(t.name.name, true));
        return types_.Error();
    }
    const Type* VisitArray(const ArrayType& t) { return types_.Array(Visit(*t.element), t.size); }
    const Type* VisitTuple(const TupleType& t) {
        std::vector<const Type*> elements;
        for (const TypePtr& e : t.elements) {
            elements.push_back(Visit(*e));
        }
        return types_.Tuple(std::move(elements));
    }
    const Type* VisitCallable(const CallableType& t) {
        std::vector<const Type*> parameters;
        for (const TypePtr& p : t.parameters) {
            parameters.push_back(Visit(*p));
        }
        return types_.Callable(t.isStrategy ? CallableKind::Strategy : CallableKind::Function,
                               std::move(parameters), Visit(*t.result));
    }

    // ---- expressions
    const Type* VisitIntLiteral(const IntLiteralExpr&) { return types_.Int(); }
    const Type* VisitFloatLiteral(const FloatLiteralExpr&) { return types_.Float(); }
    const Type* VisitStringLiteral(const StringLiteralExpr&) { return types_.String(); }
    const Type* VisitBoolLiteral(const BoolLiteralExpr&) { return types_.Bool(); }
    const Type* VisitName(const NameExpr& e) { return ResolveName(e.name, e.range); }

    const Type* VisitUnary(const UnaryExpr& e) {
        const Type* t = Visit(*e.operand);
        if (t->IsOpaque()) {
            return t;
        }
        const bool ok = e.op == UnaryOp::Not
                            ? t->Is(TypeKind::Bool)
                            : t->IsNumeric() || t->Is(TypeKind::Vector) || t->Is(TypeKind::Rgb);
        if (!ok) {
            diags_.Report(DiagnosticKind::InvalidOperands, e.range,
                          std::string("invalid operand to '") + Spelling(e.op) + "': " + Quote(t));
            return types_.Error();
        }
        return t;
    }

    const Type* VisitBinary(const BinaryExpr& e) {
        const Type* a = Visit(*e.lhs);
        const Type* b = Visit(*e.rhs);
        if (a->Is(TypeKind::Error) || b->Is(TypeKind::Error)) {
            return types_.Error();
        }
        const Type* result = BinaryResult(e.op, a, b);
        if (!result) {
            diags_.Report(DiagnosticKind::InvalidOperands, e.range,
                          std::string("invalid operands to '") + Spelling(e.op) + "': " + Quote(a)
                              + " and " + Quote(b));
            return types_.Error();
        }
        return result;
    }

    const Type* VisitConstant(const ConstantExpr& e) {
        if (!IsSampling(body_)) {
            diags_.Report(DiagnosticKind::ConstantOutsideSampling, e.range,
                          std::string("'constant' marks locally constant calls of strategies and "
                                      "mutations; it has no meaning in ")
                              + Describe(body_));
        } else if (e.operand->kind != ExprKind::Call) {
            diags_.Report(DiagnosticKind::ConstantNotCall, e.operand->range,
                          "'constant' applies to a call of an external function");
        }
        constantCall_ = e.operand.get();
        return Visit(*e.operand);
    }

    const Type* VisitCall(const CallExpr& e);
    const Type* VisitMember(const MemberExpr& e);

    const Type* VisitIndex(const IndexExpr& e) {
        const Type* base = Visit(*e.base);
        const Type* index = Visit(*e.index);
        if (!index->IsOpaque() && !index->Is(TypeKind::Int)) {
            diags_.Report(DiagnosticKind::NotIndexable, e.index->range,
                          "an index must be an 'int', found " + Quote(index));
        }
        if (base->IsOpaque()) {
            return base;
        }
        if (base->Is(TypeKind::Array)) {
            return base->element;
        }
        if (base->Is(TypeKind::Vector)) {
            return types_.Float();
        }
        if (base->Is(TypeKind::Tuple)) {
            if (const auto* literal = e.index->As<IntLiteralExpr>();
                literal && literal->value >= 0 && size_t(literal->value) < base->elements.size()) {
                return base->elements[size_t(literal->value)];
            }
            diags_.Report(DiagnosticKind::NotIndexable, e.index->range,
                          "a tuple is indexed by a constant from 0 to "
                              + std::to_string(base->elements.size() - 1));
            return types_.Error();
        }
        diags_.Report(DiagnosticKind::NotIndexable, e.base->range,
                      "a value of type " + Quote(base) + " cannot be indexed");
        return types_.Error();
    }

    const Type* VisitTuple(const TupleExpr& e) {
        std::vector<const Type*> elements;
        for (const ExprPtr& x : e.elements) {
            elements.push_back(Visit(*x));
        }
        return types_.Tuple(std::move(elements));
    }

    const Type* VisitArray(const ArrayExpr& e) {
        const Type* element = types_.Unknown(); // [] takes its element type from its use
        for (const ExprPtr& x : e.elements) {
            const Type* t = Visit(*x);
            if (element->IsOpaque()) {
                element = t;
            } else if (IsAssignable(t, element)) {
                continue;
            } else if (IsAssignable(element, t)) {
                element = t; // [1, 0.5] is an array of floats
            } else {
                diags_.Report(DiagnosticKind::TypeMismatch, x->range,
                              "array elements must have one type: expected " + Quote(element)
                                  + ", found " + Quote(t));
                return types_.Error();
            }
        }
        return types_.Array(element, e.elements.size());
    }

    const Type* VisitIf(const IfExpr& e) {
        CheckCondition(*e.condition, "an 'if'");
        const Type* a = CheckBlock(*e.thenBlock);
        const Type* b = CheckBlock(*e.elseBlock);
        if (IsAssignable(b, a)) {
            return a->IsOpaque() || a->Is(TypeKind::Int) ? b : a;
        }
        if (IsAssignable(a, b)) {
            return b;
        }
        diags_.Report(DiagnosticKind::TypeMismatch, e.range,
                      "the branches of an 'if' have different types: " + Quote(a) + " and "
                          + Quote(b));
        return types_.Error();
    }

    // ---- statements
    void VisitLet(const LetStmt& s) {
        const Type* declared = s.type ? Visit(*s.type) : nullptr;
        const Type* value = Visit(*s.value); // the new names are not visible in their value
        if (declared) {
            ExpectType(value, declared, s.value->range, "the 'let'");
        }
        DeclareBinding(s.binding, declared ? declared : value);
    }

    void VisitVar(const VarStmt& s) {
        if (body_ == Body::Strategy) {
            diags_.Report(DiagnosticKind::MutationInStrategy, s.range,
                          "'var' is not allowed in a strategy: a strategy is a pure function of "
                          "its uniforms; use 'let'");
        }
        const Type* declared = s.type ? Visit(*s.type) : nullptr;
        const Type* value = Visit(*s.value);
        if (declared) {
            ExpectType(value, declared, s.value->range, "the 'var'");
        }
        Declare(s.name, declared ? declared : value, /*warnIfUnused=*/true);
    }

    void VisitAssign(const AssignStmt& s) {
        if (body_ == Body::Strategy) {
            diags_.Report(DiagnosticKind::MutationInStrategy, s.range,
                          "assignment is not allowed in a strategy: a strategy is a pure function "
                          "of its uniforms");
        }
        const Type* target = Visit(*s.target);
        const Type* value = Visit(*s.value);
        if (s.op != AssignOp::Assign && !target->IsOpaque() && !value->IsOpaque()) {
            static const BinaryOp kOps[] = {BinaryOp::Add, BinaryOp::Add, BinaryOp::Sub,
                                            BinaryOp::Mul, BinaryOp::Div};
            value = BinaryResult(kOps[size_t(s.op)], target, value);
            if (!value) {
                diags_.Report(DiagnosticKind::InvalidOperands, s.range,
                              std::string("invalid operands to '") + Spelling(s.op)
                                  + "': " + Quote(target) + " and " + Quote(Visit(*s.value)));
                return;
            }
        }
        ExpectType(value, target, s.value->range, "the assignment");
    }

    void VisitIf(const IfStmt& s) {
        CheckCondition(*s.condition, "an 'if'");
        CheckBlock(*s.thenBlock);
        if (s.elseBranch) {
            Visit(*s.elseBranch);
        }
    }

    void VisitWhile(const WhileStmt& s) {
        ReportLoopInStrategy(s.range);
        CheckCondition(*s.condition, "a 'while'");
        CheckBlock(*s.body);
    }

    void VisitFor(const ForStmt& s) {
        ReportLoopInStrategy(s.range);
        const Type* variable = types_.Error();
        const Type* begin = Visit(*s.begin);
        if (s.end) {
            const Type* end = Visit(*s.end);
            for (const auto& [t, e] : {std::pair{begin, s.begin.get()}, {end, s.end.get()}}) {
                if (!t->IsOpaque() && !t->Is(TypeKind::Int)) {
                    diags_.Report(DiagnosticKind::TypeMismatch, e->range,
                                  "the bounds of a range must be 'int', found " + Quote(t));
                }
            }
            variable = types_.Int();
        } else if (begin->Is(TypeKind::Array)) {
            variable = begin->element;
        } else if (begin->IsOpaque()) {
            variable = begin;
        } else {
            diags_.Report(DiagnosticKind::NotIndexable, s.begin->range,
                          "'for' iterates over a range 'a .. b' or an array, not over "
                              + Quote(begin));
        }
        scopes_.emplace_back();
        Declare(s.variable, variable, /*warnIfUnused=*/false);
        CheckBlock(*s.body);
        PopScope();
    }

    void VisitReturn(const ReturnStmt& s) {
        const Type* value = s.value ? Visit(*s.value) : types_.Void();
        if (returns_.any) {
            return;
        }
        if (returns_.type->Is(TypeKind::Void) && s.value) {
            diags_.Report(DiagnosticKind::TypeMismatch, s.value->range,
                          "this returns a value, but declares no result type");
        } else if (!returns_.type->Is(TypeKind::Void) && !s.value) {
            diags_.Report(DiagnosticKind::TypeMismatch, s.range,
                          "'return' needs a value of type " + Quote(returns_.type));
        } else if (s.value) {
            ExpectType(value, returns_.type, s.value->range, "the 'return'");
        }
    }

    void VisitBreak(const BreakStmt&) {}
    void VisitContinue(const ContinueStmt&) {}
    void VisitExpr(const ExprStmt& s) { Visit(*s.expr); }
    void VisitBlock(const BlockStmt& s) { CheckBlock(*s.block); }

private:
    // ---- operators
    const Type* BinaryResult(BinaryOp op, const Type* a, const Type* b) {
        if (a->IsOpaque() || b->IsOpaque()) {
            switch (op) {
            case BinaryOp::Eq:
            case BinaryOp::Ne:
            case BinaryOp::Lt:
            case BinaryOp::Le:
            case BinaryOp::Gt:
            case BinaryOp::Ge:
            case BinaryOp::And:
            case BinaryOp::Or:
                return types_.Bool();
            default:
                return a->IsOpaque() ? a : b;
            }
        }
        switch (op) {
        case BinaryOp::And:
        case BinaryOp::Or:
            return a->Is(TypeKind::Bool) && b->Is(TypeKind::Bool) ? types_.Bool() : nullptr;
        case BinaryOp::Eq:
        case BinaryOp::Ne:
            return (a == b || (a->IsNumeric() && b->IsNumeric())) ? types_.Bool() : nullptr;
        case BinaryOp::Lt:
        case BinaryOp::Le:
        case BinaryOp::Gt:
        case BinaryOp::Ge:
            return a->IsNumeric() && b->IsNumeric() ? types_.Bool() : nullptr;
        case BinaryOp::Rem:
            return a->Is(TypeKind::Int) && b->Is(TypeKind::Int) ? types_.Int() : nullptr;
        case BinaryOp::Add:
        case BinaryOp::Sub:
        case BinaryOp::Mul:
        case BinaryOp::Div:
            return Arithmetic(op, a, b);
        }
        return nullptr;
    }

    const Type* Arithmetic(BinaryOp op, const Type* a, const Type* b) {
        if (a->IsNumeric() && b->IsNumeric()) {
            return a->Is(TypeKind::Int) && b->Is(TypeKind::Int) ? types_.Int() : types_.Float();
        }
        const auto isAggregate = [](const Type* t) {
            return t->Is(TypeKind::Vector) || t->Is(TypeKind::Rgb);
        };
        if (isAggregate(a) && a == b) {
            return a; // componentwise
        }
        const bool scales = op == BinaryOp::Mul || op == BinaryOp::Div;
        if (scales && isAggregate(a) && b->IsNumeric()) {
            return a;
        }
        if (op == BinaryOp::Mul && a->IsNumeric() && isAggregate(b)) {
            return b;
        }
        if (op == BinaryOp::Mul && a->Is(TypeKind::Mat3)) {
            if (b == types_.Vector(3) || b->Is(TypeKind::Mat3)) {
                return b;
            }
        }
        return nullptr;
    }

    void CheckCondition(const Expr& e, const char* what) {
        const Type* t = Visit(e);
        if (!t->IsOpaque() && !t->Is(TypeKind::Bool)) {
            diags_.Report(DiagnosticKind::ConditionNotBool, e.range,
                          std::string("the condition of ") + what + " must be a 'bool', found "
                              + Quote(t));
        }
    }

    void ExpectType(const Type* actual, const Type* expected, SourceRange range, const char* what) {
        if (!IsAssignable(actual, expected)) {
            diags_.Report(DiagnosticKind::TypeMismatch, range,
                          std::string(what) + " expects " + Quote(expected) + ", found "
                              + Quote(actual));
        }
    }

    // ---- calls
    struct CallArguments {
        std::vector<const Type*> types;
        std::vector<const Argument*> syntax;
    };

    CallArguments CheckArguments(const CallExpr& e) {
        CallArguments args;
        for (const Argument& a : e.arguments) {
            args.types.push_back(Visit(*a.value));
            args.syntax.push_back(&a);
        }
        return args;
    }

    const Type* ReportCall(const CallExpr& e, const CallTyping& typing) {
        if (!typing.result) {
            diags_.Report(DiagnosticKind::ArgumentMismatch, e.range, typing.problem);
            return types_.Error();
        }
        return typing.result;
    }

    // A call of an item: a function, strategy, mutation or extern with its parameter names
    // (for named arguments and defaults), or a struct, whose fields are its parameters.
    const Type* CheckItemCall(const CallExpr& e, const Visible& callee, const CallArguments& args) {
        std::vector<std::pair<const Identifier*, bool>> parameters; // name, has default
        std::vector<const Type*> parameterTypes;
        const Type* result = types_.Unknown();
        const std::string name = callee.item->name.name;
        if (const auto* s = callee.item->As<StructItem>()) {
            for (const Field& f : s->fields) {
                parameters.push_back({&f.name, false});
                parameterTypes.push_back(ItemTypeOf(*f.type, *callee.from));
            }
            result = types_.Struct(s);
        } else if (const Signature* signature = SignatureOf(*callee.item)) {
            for (const Parameter& p : signature->parameters) {
                parameters.push_back({&p.name, p.defaultValue != nullptr});
                parameterTypes.push_back(ItemTypeOf(*p.type, *callee.from));
            }
            result =
                signature->result ? ItemTypeOf(*signature->result, *callee.from) : types_.Void();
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
                const auto it =
                    std::find_if(parameters.begin(), parameters.end(),
                                 [&](const auto& p) { return p.first->name == argName->name; });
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
                              "'" + name + "' takes " + std::to_string(parameters.size())
                                  + " argument" + (parameters.size() == 1 ? "" : "s") + ", but "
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

    static const Signature* SignatureOf(const Item& item) {
        if (const auto* f = item.As<FunctionItem>()) {
            return &f->signature;
        }
        if (const auto* s = item.As<StrategyItem>()) {
            return &s->signature;
        }
        if (const auto* m = item.As<MutationItem>()) {
            return &m->signature;
        }
        if (const auto* x = item.As<ExternItem>()) {
            return &x->signature;
        }
        return nullptr;
    }

    // ---- the types of items (of this module or imported ones)
    const Type* BuiltinType(const std::string& name) {
        static const std::map<std::string, int> kVectors = {{"vec2", 2}, {"vec3", 3}, {"vec4", 4}};
        static const std::map<std::string, RuntimeKind> kRuntime = {
            {"Frame", RuntimeKind::Frame},
            {"Vertex", RuntimeKind::Vertex},
            {"Path", RuntimeKind::Path},
            {"Scene", RuntimeKind::Scene},
            {"Triangle", RuntimeKind::Triangle}};
        if (name == "bool") {
            return types_.Bool();
        }
        if (name == "int") {
            return types_.Int();
        }
        if (name == "float") {
            return types_.Float();
        }
        if (name == "mat3") {
            return types_.Mat3();
        }
        if (name == "rgb") {
            return types_.Rgb();
        }
        if (auto it = kVectors.find(name); it != kVectors.end()) {
            return types_.Vector(it->second);
        }
        if (auto it = kRuntime.find(name); it != kRuntime.end()) {
            return types_.Runtime(it->second);
        }
        return nullptr;
    }

    // A type written in module `m` (this one or an imported one), resolved without
    // diagnostics: those are reported when `m` itself is checked.
    const Type* ItemTypeOf(const TypeRef& t, const LoadedModule& m) {
        if (&m == &module_) {
            const bool quiet = quiet_;
            quiet_ = true;
            const Type* result = QuietVisit(t);
            quiet_ = quiet;
            return result;
        }
        return ResolveTypeIn(t, m);
    }

    const Type* QuietVisit(const TypeRef& t) {
        if (const auto* n = t.As<NamedType>()) {
            if (const Type* builtin = BuiltinType(n->name.name)) {
                return builtin;
            }
            const auto it = visible_.find(n->name.name);
            if (it != visible_.end() && !it->second.empty()) {
                if (const auto* s = it->second.front().item->As<StructItem>()) {
                    return types_.Struct(s);
                }
            }
            return types_.Error();
        }
        return ResolveTypeIn(t, module_);
    }

    const Type* ResolveTypeIn(const TypeRef& t, const LoadedModule& m) {
        if (const auto* n = t.As<NamedType>()) {
            if (const Type* builtin = BuiltinType(n->name.name)) {
                return builtin;
            }
            if (const StructItem* s = FindStructIn(m, n->name.name)) {
                return types_.Struct(s);
            }
            return types_.Error();
        }
        if (const auto* a = t.As<ArrayType>()) {
            return types_.Array(ResolveTypeIn(*a->element, m), a->size);
        }
        if (const auto* tuple = t.As<TupleType>()) {
            std::vector<const Type*> elements;
            for (const TypePtr& e : tuple->elements) {
                elements.push_back(ResolveTypeIn(*e, m));
            }
            return types_.Tuple(std::move(elements));
        }
        const auto& c = static_cast<const CallableType&>(t);
        std::vector<const Type*> parameters;
        for (const TypePtr& p : c.parameters) {
            parameters.push_back(ResolveTypeIn(*p, m));
        }
        return types_.Callable(c.isStrategy ? CallableKind::Strategy : CallableKind::Function,
                               std::move(parameters), ResolveTypeIn(*c.result, m));
    }

    static const StructItem* FindStructIn(const LoadedModule& m, const std::string& name) {
        for (const ItemPtr& item : m.ast.items) {
            if (item->name.name == name) {
                return item->As<StructItem>();
            }
        }
        for (size_t i = 0; i < m.imports.size(); ++i) {
            if (m.imports[i] && !m.ast.imports[i].alias) {
                for (const ItemPtr& item : m.imports[i]->ast.items) {
                    if (item->name.name == name) {
                        return item->As<StructItem>();
                    }
                }
            }
        }
        return nullptr;
    }

    // The type of an item used as a value: a callable for functions, strategies and
    // mutations; the value's type for constants.
    const Type* TypeOfItem(const Visible& v) {
        if (auto it = program_.itemTypes.find(v.item); it != program_.itemTypes.end()) {
            return it->second;
        }
        const Type* type = types_.Unknown();
        if (const Signature* s = SignatureOf(*v.item)) {
            std::vector<const Type*> parameters;
            for (const Parameter& p : s->parameters) {
                parameters.push_back(ItemTypeOf(*p.type, *v.from));
            }
            CallableKind kind = CallableKind::Function;
            if (v.item->As<StrategyItem>()
                || (v.item->As<ExternItem>() && v.item->As<ExternItem>()->isStrategy)) {
                kind = CallableKind::Strategy;
            } else if (v.item->As<MutationItem>()) {
                kind = CallableKind::Mutation;
            }
            type = types_.Callable(kind, std::move(parameters),
                                   s->result ? ItemTypeOf(*s->result, *v.from) : types_.Void());
        } else if (const auto* c = v.item->As<ConstItem>(); c && c->type) {
            type = ItemTypeOf(*c->type, *v.from);
        } else if (auto it = program_.constTypes.find(v.item); it != program_.constTypes.end()) {
            type = it->second;
        } else {
            return types_.Unknown(); // a constant not checked yet: its type is not known yet
        }
        program_.itemTypes.emplace(v.item, type);
        return type;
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
        if (candidates.size() > 1 && !quiet_) {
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

    // ---- local scopes
    Local* FindLocal(const std::string& name) {
        for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
            if (auto it = scope->find(name); it != scope->end()) {
                return &it->second;
            }
        }
        return nullptr;
    }

    void Declare(const Identifier& name, const Type* type, bool warnIfUnused) {
        // A later binding of the same name in the same block shadows the earlier one.
        scopes_.back()[name.name] =
            Local{name.range, type, false, warnIfUnused && !name.name.starts_with('_')};
    }

    void DeclareBinding(const Binding& b, const Type* type) {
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

    void PopScope() {
        for (const auto& [name, local] : scopes_.back()) {
            if (local.warnIfUnused && !local.used) {
                unused_.push_back({local.range, name});
            }
        }
        scopes_.pop_back();
    }

    // Checks a block in a scope of its own; its value is the type of its tail, or void.
    const Type* CheckBlock(const Block& block) {
        scopes_.emplace_back();
        for (const StmtPtr& s : block.statements) {
            Visit(*s);
        }
        const Type* value = block.tail ? Visit(*block.tail) : types_.Void();
        PopScope();
        return value;
    }

    const Type* ResolveName(const std::string& name, SourceRange range) {
        if (Local* local = FindLocal(name)) {
            local->used = true;
            return local->type;
        }
        if (const Visible* v = FindItem(name, range)) {
            return TypeOfItem(*v);
        }
        if (const Builtin* b = FindBuiltin(name)) {
            if (!CheckBuiltinContext(*b, range)) {
                return types_.Error();
            }
            if (b->kind == BuiltinKind::Constant) {
                return types_.Float();
            }
            if (b->kind == BuiltinKind::Global) {
                return types_.Runtime(RuntimeKind::Film);
            }
            return types_.Unknown(); // built-in functions are typed where they are called
        }
        if (FindAlias(name)) {
            return types_.Module();
        }
        diags_.Report(DiagnosticKind::UndeclaredName, range,
                      "use of undeclared name '" + name + "'" + Suggestion(name, false));
        return types_.Error();
    }

    // False (after a diagnostic) if `b` may not be used in the current body.
    bool CheckBuiltinContext(const Builtin& b, SourceRange range) {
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
        } else {
            return true;
        }
        return false;
    }

    // In a strategy, code the compiler cannot see into (an extern fn, a method of the scene)
    // can only be used as locally constant: it cannot be differentiated or inverted.
    void CheckOpaqueCall(const CallExpr& e, const std::string& what) {
        if (body_ == Body::Strategy && constantCall_ != &e) {
            diags_.Report(DiagnosticKind::OpaqueCallInStrategy, e.range,
                          what
                              + " is opaque to the compiler, so a strategy can only use it as "
                                "locally constant: write 'constant' before the call");
        }
    }

    void ReportLoopInStrategy(SourceRange range) {
        if (body_ == Body::Strategy) {
            diags_.Report(DiagnosticKind::LoopInStrategy, range,
                          "loops are not allowed in a strategy: the operations of a strategy "
                          "must not depend on data, so that its density is one expression");
        }
    }

    // "; did you mean 'x'?" for the closest visible name, if it is close enough: at most a
    // third of the name wrong (at least one edit), and never the whole name (every one-letter
    // name is one edit from every other).
    std::string Suggestion(const std::string& name, bool types) {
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
    std::vector<const Type*> DeclareParameters(const std::vector<Parameter>& parameters) {
        std::vector<const Type*> types;
        for (const Parameter& p : parameters) {
            const Type* type = Visit(*p.type);
            if (p.defaultValue) {
                ExpectType(Visit(*p.defaultValue), type, p.defaultValue->range,
                           "the default value");
            }
            Declare(p.name, type, /*warnIfUnused=*/false);
            types.push_back(type);
        }
        return types;
    }

    // Checks a body against its signature: parameters in scope, returns of the result type.
    void CheckSignatureAndBody(Body body, const Signature& s, const Block* block) {
        const Body savedBody = body_;
        const ReturnContext savedReturns = returns_;
        body_ = body;
        scopes_.emplace_back();
        DeclareParameters(s.parameters);
        returns_ = {s.result ? Visit(*s.result) : types_.Void(), false};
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

    void CheckItem(const Item& item) {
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
                Visit(*f.type);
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

    void CheckIntegrator(const IntegratorItem& in) {
        body_ = Body::Integrator;
        scopes_.emplace_back();
        DeclareParameters(in.parameters);
        // The integrator's functions call one another by name.
        for (const auto& fn : in.functions) {
            std::vector<const Type*> parameters;
            for (const Parameter& p : fn->signature.parameters) {
                parameters.push_back(ItemTypeOf(*p.type, module_));
            }
            const Type* result =
                fn->signature.result ? ItemTypeOf(*fn->signature.result, module_) : types_.Void();
            Declare(fn->name,
                    types_.Callable(CallableKind::Function, std::move(parameters), result),
                    /*warnIfUnused=*/false);
        }
        for (const auto& fn : in.functions) {
            CheckSignatureAndBody(Body::Integrator, fn->signature, fn->body.get());
        }
        PopScope();
        body_ = Body::Function;
    }

    void CheckStrategy(const StrategyItem& s) {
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

    // Unused bindings are reported in source order once the whole module is checked.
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

    const LoadedModule& module_;
    ProgramTypes& program_;
    TypeTable& types_;
    DiagnosticEngine& diags_;
    std::unordered_map<std::string, std::vector<Visible>> visible_;
    std::vector<bool> importUsed_;
    std::vector<std::map<std::string, Local>> scopes_;
    std::vector<std::pair<SourceRange, std::string>> unused_;
    Body body_ = Body::Function;
    ReturnContext returns_;
    bool quiet_ = false;                 // resolving a signature's types again: no diagnostics
    const Expr* constantCall_ = nullptr; // the call directly under `constant`, if any
};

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
            if (const auto* x = v->item->As<ExternItem>(); x && !x->isStrategy) {
                CheckOpaqueCall(e, "the external function '" + name->name + "'");
            }
            const CallArguments args = CheckArguments(e);
            return CheckItemCall(e, *v, args);
        }
        if (const Builtin* b = FindBuiltin(name->name)) {
            const bool allowed = CheckBuiltinContext(*b, name->range);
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
                return CheckItemCall(e, Visible{item, imported, alias}, args);
            }
        }
        // A method of a built-in type.
        const Type* base = Visit(*member->base);
        if (base == types_.Runtime(RuntimeKind::Scene)) {
            CheckOpaqueCall(e, "'Scene." + member->member.name + "'");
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
                return ItemTypeOf(*f.type, *program_.owners.at(base->structItem));
            }
        }
    } else if (const Type* field = TypeField(base, e.member.name, types_)) {
        return field;
    }
    diags_.Report(DiagnosticKind::NoMember, e.member.range,
                  Quote(base) + " has no member '" + e.member.name + "'");
    return types_.Error();
}

} // namespace

void CheckBodies(const LoadedModule& module, ProgramTypes& program, DiagnosticEngine& diags) {
    BodyChecker(module, program, diags).Run();
}

} // namespace aether::sema
