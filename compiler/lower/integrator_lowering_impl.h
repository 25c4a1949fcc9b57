// The integrator lowering walk, shared by its translation units (integrator_lowering.cpp:
// types, statements, functions and the entry point; integrator_expressions.cpp: expressions).
// Internal to lower/.
#pragma once

#include "language/builtins.h"
#include "lower/integrator_analysis.h"
#include "lower/integrator_lowering.h"

#include <algorithm>
#include <map>
#include <string>

namespace aether::lower::integrator_lowering {

using namespace frontend;
using ir::Type;
using ir::TypeKind;

// Thrown at the first construct the IR does not express; reported once, at its source.
struct Unsupported {
    SourceRange range;
    std::string message;
    DiagnosticKind kind = DiagnosticKind::NoSuchIntegrator;
};

inline constexpr const char* kNotYet = " is not compiled in integrators yet";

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
    ir::ExprPtr Builtin(const language::Builtin& builtin, const CallExpr& e);
    std::vector<ir::ExprPtr> Arguments(const CallExpr& e, size_t first = 0);

    // ---- statements
    void Block(const frontend::Block& block, ir::Body& out);
    void Statement(const Stmt& s, ir::Body& out);
    void Bind(const Binding& b, ir::ExprPtr value, ir::Body& out, SourceRange where);
    void ExpressionStatement(const Expr& e, ir::Body& out, SourceRange where);
    void For(const ForStmt& s, ir::Body& out);
    std::shared_ptr<ir::Stmt> Make(ir::StmtKind kind, SourceRange where,
                                   std::vector<ir::ExprPtr> operands = {},
                                   const ir::Variable* variable = nullptr);

    void LowerFunction(const FunctionItem& f, size_t index);

    const sema::Semantics& semantics_;
    const sema::LoadedModule& module_;
    const IntegratorItem& integrator_;
    ir::Integrator out_;
    // The function being lowered, by index: lowering a call can add functions, which moves
    // the others.
    size_t current_ = 0;
    // Every call between functions (caller, callee, where), for the recursion check.
    struct CallEdge {
        size_t caller, callee;
        SourceRange at;
    };
    std::vector<CallEdge> calls_;
    void RejectRecursion() const;
    ir::Function& Current() { return out_.functions[current_]; }
    std::map<uint64_t, const ir::Variable*> locals_;  // by declaration
    std::map<uint64_t, size_t> parameters_;           // integrator parameters
    std::map<const FunctionItem*, size_t> functions_; // lowered or being lowered
    std::vector<std::pair<const FunctionItem*, size_t>> pending_;

public:
    // The strategies written in the language that the integrator's paths append, in the order
    // SlotStrategy::generated numbers them, with their defining modules.
    struct AppendedStrategy {
        const StrategyItem* item;
        const sema::LoadedModule* module;
    };
    const std::vector<AppendedStrategy>& AppendedStrategies() const { return appended_; }

private:
    SlotStrategy Appended(const std::string& name, SourceRange at, const sema::Resolution& r,
                          const CallExpr& call);
    std::vector<AppendedStrategy> appended_;
};

} // namespace aether::lower::integrator_lowering
