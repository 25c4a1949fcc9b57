#include "sema/declarations.h"

#include "frontend/ast_visitor.h"

#include <string_view>
#include <unordered_map>

namespace aether::sema {

using namespace frontend;

namespace {

// Names declared in one scope, with where each was first declared.
class Scope {
public:
    Scope(DiagnosticEngine& diags, DiagnosticKind kind, std::string_view what)
        : diags_(diags), kind_(kind), what_(what) {}

    void Declare(const Identifier& name) {
        const auto [it, inserted] = seen_.emplace(name.name, name.range);
        if (!inserted) {
            Diagnostic& d =
                diags_.Report(kind_, name.range,
                              "redefinition of " + std::string(what_) + " '" + name.name + "'");
            d.notes.push_back({it->second, "previous definition is here"});
        }
    }

private:
    DiagnosticEngine& diags_;
    DiagnosticKind kind_;
    std::string_view what_;
    std::unordered_map<std::string, SourceRange> seen_;
};

void CheckArguments(const std::vector<Argument>& arguments, DiagnosticEngine& diags) {
    Scope scope(diags, DiagnosticKind::DuplicateArgument, "named argument");
    for (const Argument& a : arguments) {
        if (a.name) {
            scope.Declare(*a.name);
        }
    }
}

// Walks bodies for the named arguments of every call and attribute.
class ArgumentChecker : public ExprVisitor<ArgumentChecker>, public StmtVisitor<ArgumentChecker> {
public:
    explicit ArgumentChecker(DiagnosticEngine& diags) : diags_(diags) {}
    using ExprVisitor::Visit;
    using StmtVisitor::Visit;

    void VisitBlockContents(const Block& b) {
        for (const StmtPtr& s : b.statements) {
            Visit(*s);
        }
        Optional(b.tail);
    }

    void VisitIntLiteral(const IntLiteralExpr&) {}
    void VisitFloatLiteral(const FloatLiteralExpr&) {}
    void VisitStringLiteral(const StringLiteralExpr&) {}
    void VisitBoolLiteral(const BoolLiteralExpr&) {}
    void VisitName(const NameExpr&) {}
    void VisitUnary(const UnaryExpr& e) { Visit(*e.operand); }
    void VisitBinary(const BinaryExpr& e) {
        Visit(*e.lhs);
        Visit(*e.rhs);
    }
    void VisitConstant(const ConstantExpr& e) { Visit(*e.operand); }
    void VisitCall(const CallExpr& e) {
        Visit(*e.callee);
        CheckArguments(e.arguments, diags_);
        for (const Argument& a : e.arguments) {
            Visit(*a.value);
        }
    }
    void VisitMember(const MemberExpr& e) { Visit(*e.base); }
    void VisitIndex(const IndexExpr& e) {
        Visit(*e.base);
        Visit(*e.index);
    }
    void VisitTuple(const TupleExpr& e) { Elements(e.elements); }
    void VisitArray(const ArrayExpr& e) { Elements(e.elements); }
    void VisitIf(const IfExpr& e) {
        Visit(*e.condition);
        VisitBlockContents(*e.thenBlock);
        VisitBlockContents(*e.elseBlock);
    }

    void VisitLet(const LetStmt& s) { Visit(*s.value); }
    void VisitVar(const VarStmt& s) { Visit(*s.value); }
    void VisitAssign(const AssignStmt& s) {
        Visit(*s.target);
        Visit(*s.value);
    }
    void VisitIf(const IfStmt& s) {
        Visit(*s.condition);
        VisitBlockContents(*s.thenBlock);
        if (s.elseBranch) {
            Visit(*s.elseBranch);
        }
    }
    void VisitWhile(const WhileStmt& s) {
        Visit(*s.condition);
        VisitBlockContents(*s.body);
    }
    void VisitFor(const ForStmt& s) {
        Visit(*s.begin);
        Optional(s.end);
        VisitBlockContents(*s.body);
    }
    void VisitReturn(const ReturnStmt& s) { Optional(s.value); }
    void VisitBreak(const BreakStmt&) {}
    void VisitContinue(const ContinueStmt&) {}
    void VisitExpr(const ExprStmt& s) { Visit(*s.expr); }
    void VisitBlock(const BlockStmt& s) { VisitBlockContents(*s.block); }

private:
    void Optional(const ExprPtr& e) {
        if (e) {
            Visit(*e);
        }
    }
    void Elements(const std::vector<ExprPtr>& elements) {
        for (const ExprPtr& e : elements) {
            Visit(*e);
        }
    }
    DiagnosticEngine& diags_;
};

void CheckBody(const Block* body, DiagnosticEngine& diags) {
    if (body) {
        ArgumentChecker(diags).VisitBlockContents(*body);
    }
}

void CheckExpression(const Expr* e, DiagnosticEngine& diags) {
    if (e) {
        ArgumentChecker(diags).Visit(*e);
    }
}

void CheckParameters(const std::vector<Parameter>& parameters, DiagnosticEngine& diags) {
    Scope scope(diags, DiagnosticKind::DuplicateParameter, "parameter");
    for (const Parameter& p : parameters) {
        scope.Declare(p.name);
        CheckExpression(p.defaultValue.get(), diags);
    }
}

} // namespace

void CheckDeclarations(const Module& module, DiagnosticEngine& diags) {
    Scope items(diags, DiagnosticKind::Redefinition, "item");
    for (const Import& import : module.imports) {
        if (import.alias) {
            items.Declare(*import.alias);
        }
    }
    for (const ItemPtr& item : module.items) {
        items.Declare(item->name);
        for (const Attribute& a : item->attributes) {
            CheckArguments(a.arguments, diags);
            for (const Argument& arg : a.arguments) {
                CheckExpression(arg.value.get(), diags);
            }
        }
        if (const auto* c = item->As<ConstItem>()) {
            CheckExpression(c->value.get(), diags);
        } else if (const auto* s = item->As<StructItem>()) {
            Scope fields(diags, DiagnosticKind::DuplicateField, "field");
            for (const Field& f : s->fields) {
                fields.Declare(f.name);
            }
        } else if (const auto* f = item->As<FunctionItem>()) {
            CheckParameters(f->signature.parameters, diags);
            CheckBody(f->body.get(), diags);
        } else if (const auto* st = item->As<StrategyItem>()) {
            CheckParameters(st->signature.parameters, diags);
            CheckBody(st->body.get(), diags);
            CheckBody(st->inverseBody.get(), diags);
        } else if (const auto* m = item->As<MutationItem>()) {
            CheckParameters(m->signature.parameters, diags);
            CheckBody(m->body.get(), diags);
        } else if (const auto* e = item->As<ExternItem>()) {
            CheckParameters(e->signature.parameters, diags);
        } else if (const auto* in = item->As<IntegratorItem>()) {
            CheckParameters(in->parameters, diags);
            Scope functions(diags, DiagnosticKind::Redefinition, "integrator function");
            for (const auto& fn : in->functions) {
                functions.Declare(fn->name);
                CheckParameters(fn->signature.parameters, diags);
                CheckBody(fn->body.get(), diags);
            }
        }
    }
}

} // namespace aether::sema
