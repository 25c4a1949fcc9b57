// The body checker's state, shared by its translation units (one per concern: items in
// body_checker.cpp, check_types, check_expressions, check_statements, check_calls,
// name_lookup). Internal to sema: other code includes body_checker.h.
#pragma once

#include "frontend/ast_visitor.h"
#include "language/builtins.h"
#include "sema/body_checker.h"
#include "sema/builtin_calls.h"

#include <map>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace aether::sema::body_checking {

using frontend::Argument;
using frontend::ArrayExpr;
using frontend::ArrayType;
using frontend::AssignOp;
using frontend::AssignStmt;
using frontend::Attribute;
using frontend::BinaryExpr;
using frontend::BinaryOp;
using frontend::Binding;
using frontend::Block;
using frontend::BlockStmt;
using frontend::BoolLiteralExpr;
using frontend::BreakStmt;
using frontend::CallableType;
using frontend::CallExpr;
using frontend::ConstantExpr;
using frontend::ConstItem;
using frontend::ContinueStmt;
using frontend::Diagnostic;
using frontend::DiagnosticEngine;
using frontend::DiagnosticKind;
using frontend::Expr;
using frontend::ExprKind;
using frontend::ExprPtr;
using frontend::ExprStmt;
using frontend::ExprVisitor;
using frontend::ExternItem;
using frontend::Field;
using frontend::FloatLiteralExpr;
using frontend::ForStmt;
using frontend::FunctionItem;
using frontend::Identifier;
using frontend::IfExpr;
using frontend::IfStmt;
using frontend::IndexExpr;
using frontend::IntegratorItem;
using frontend::IntLiteralExpr;
using frontend::Item;
using frontend::ItemPtr;
using frontend::LetStmt;
using frontend::MemberExpr;
using frontend::Module;
using frontend::MutationItem;
using frontend::NamedType;
using frontend::NameExpr;
using frontend::Parameter;
using frontend::ReturnStmt;
using frontend::Signature;
using frontend::SourceRange;
using frontend::Spelling;
using frontend::Stmt;
using frontend::StmtKind;
using frontend::StmtPtr;
using frontend::StmtVisitor;
using frontend::StrategyItem;
using frontend::StringLiteralExpr;
using frontend::StructItem;
using frontend::TupleExpr;
using frontend::TupleType;
using frontend::TypePtr;
using frontend::TypeRef;
using frontend::TypeVisitor;
using frontend::UnaryExpr;
using frontend::UnaryOp;
using frontend::VarStmt;
using frontend::WhileStmt;
using language::AllBuiltins;
using language::Builtin;
using language::BuiltinContext;
using language::BuiltinKind;
using language::FindBuiltin;
using language::IsHeuristic;

// What kind of body code is in: it decides which built-ins and statements are allowed.
enum class Body { Constant, Function, Strategy, Mutation, Integrator };

inline bool IsSampling(Body b) {
    return b == Body::Strategy || b == Body::Mutation;
}

inline const char* Describe(Body b) {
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

inline std::string Quote(const Type* t) {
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

    // Every expression's type goes to the semantics tables on its way out.
    const Type* Visit(const Expr& e) {
        const Type* t = ExprVisitor::Visit(e);
        program_.semantics.expressionTypes[&e] = t;
        return t;
    }
    using StmtVisitor::Visit;
    using TypeVisitor::Visit;

    void Run();

    // ---- types written in the source
    const Type* VisitNamed(const NamedType& t);
    const Type* VisitArray(const ArrayType& t) { return types_.Array(Visit(*t.element), t.size); }
    const Type* VisitTuple(const TupleType& t);
    const Type* VisitCallable(const CallableType& t);

    // ---- expressions
    const Type* VisitIntLiteral(const IntLiteralExpr&) { return types_.Int(); }
    const Type* VisitFloatLiteral(const FloatLiteralExpr&) { return types_.Float(); }
    const Type* VisitStringLiteral(const StringLiteralExpr&) { return types_.String(); }
    const Type* VisitBoolLiteral(const BoolLiteralExpr&) { return types_.Bool(); }
    const Type* VisitName(const NameExpr& e) { return ResolveName(e); }

    const Type* VisitUnary(const UnaryExpr& e);

    const Type* VisitBinary(const BinaryExpr& e);

    const Type* VisitConstant(const ConstantExpr& e);

    const Type* VisitCall(const CallExpr& e);
    const Type* VisitMember(const MemberExpr& e);

    const Type* VisitIndex(const IndexExpr& e);

    const Type* VisitTuple(const TupleExpr& e);

    const Type* VisitArray(const ArrayExpr& e);

    const Type* VisitIf(const IfExpr& e);

    // ---- statements
    void VisitLet(const LetStmt& s);

    void VisitVar(const VarStmt& s);

    void VisitAssign(const AssignStmt& s);

    void VisitIf(const IfStmt& s);

    void VisitWhile(const WhileStmt& s);

    void VisitFor(const ForStmt& s);

    void VisitReturn(const ReturnStmt& s);

    void VisitBreak(const BreakStmt&) {}
    void VisitContinue(const ContinueStmt&) {}
    void VisitExpr(const ExprStmt& s) { Visit(*s.expr); }
    void VisitBlock(const BlockStmt& s) { CheckBlock(*s.block); }

private:
    // ---- operators
    const Type* BinaryResult(BinaryOp op, const Type* a, const Type* b);

    const Type* Arithmetic(BinaryOp op, const Type* a, const Type* b);

    void CheckCondition(const Expr& e, const char* what);

    void ExpectType(const Type* actual, const Type* expected, SourceRange range, const char* what);

    // ---- calls
    struct CallArguments {
        std::vector<const Type*> types;
        std::vector<const Argument*> syntax;
    };

    CallArguments CheckArguments(const CallExpr& e);

    const Type* ReportCall(const CallExpr& e, const CallTyping& typing);

    // A call of an item: a function, strategy, mutation or extern with its parameter names
    // (for named arguments and defaults), or a struct, whose fields are its parameters.
    const Type* CheckItemCall(const CallExpr& e, const Visible& callee, const CallArguments& args);

    static const Signature* SignatureOf(const Item& item);

    // ---- the types of items (of this module or imported ones)
    const Type* BuiltinType(const std::string& name);

    // A type written in module `m` (this one or an imported one), resolved without
    // diagnostics: those are reported where `m` itself is checked.
    const Type* ResolveTypeIn(const TypeRef& t, const LoadedModule& m);

    static const StructItem* FindStructIn(const LoadedModule& m, const std::string& name);

    // The type of an item used as a value: a callable for functions, strategies and
    // mutations; the value's type for constants.
    const Type* TypeOfItem(const Visible& v);

    // ---- module scope
    static const Item* FindOwnItem(const LoadedModule& m, const std::string& name);

    void CollectVisibleItems();

    std::optional<size_t> FindAlias(const std::string& name) const;

    const Visible* FindItem(const std::string& name, SourceRange use);

    // ---- local scopes
    Local* FindLocal(const std::string& name);

    void Declare(const Identifier& name, const Type* type, bool warnIfUnused);

    void DeclareBinding(const Binding& b, const Type* type);

    void PopScope();

    // Checks a block in a scope of its own; its value is the type of its tail, or void.
    const Type* CheckBlock(const Block& block);

    // Resolves a name used as a value, recording what it names in the semantics tables.
    const Type* ResolveName(const NameExpr& e);
    void Resolve(const NameExpr& e, Resolution r) { program_.semantics.names[&e] = r; }

    // False (after a diagnostic) if `b` may not be used in the current body.
    bool CheckBuiltinContext(const Builtin& b, SourceRange range);

    // In a strategy, code the compiler cannot see into (an extern fn, a method of the scene)
    // can only be used as locally constant: it cannot be differentiated or inverted.
    void CheckOpaqueCall(const CallExpr& e, const std::string& what);

    void ReportLoopInStrategy(SourceRange range);

    // Records a name for tools (sema/symbol_index.h); nothing when none asked for it.
    void Index(SourceRange use, std::optional<SourceRange> declaration, SymbolKind kind,
               const std::string& name, const Type* type, const Item* item = nullptr,
               bool isDeclaration = false);
    void IndexItem(SourceRange use, const Visible& v, bool isDeclaration = false);
    void IndexAlias(SourceRange use, const std::string& alias, size_t import);

    // "; did you mean 'x'?" for the closest visible name, if it is close enough: at most a
    // third of the name wrong (at least one edit), and never the whole name (every one-letter
    // name is one edit from every other).
    std::string Suggestion(const std::string& name, bool types);

    // ---- items
    std::vector<const Type*> DeclareParameters(const std::vector<Parameter>& parameters);

    // Checks a body against its signature: parameters in scope, returns of the result type.
    void CheckSignatureAndBody(Body body, const Signature& s, const Block* block);

    void CheckItem(const Item& item);

    void CheckItemBody(const Item& item);

    void CheckIntegrator(const IntegratorItem& in);

    void CheckStrategy(const StrategyItem& s);

    // True if every way through `block` ends in a return (or in the block's value).
    static bool EndsInReturn(const Block& block);

    static bool EndsInReturn(const Stmt& s);

    void WarnAboutUnusedImports();

    // Unused bindings are reported in source order once the whole module is checked.
    void ReportUnusedBindings();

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
    const Expr* constantCall_ = nullptr; // the call directly under `constant`, if any
};

} // namespace aether::sema::body_checking
