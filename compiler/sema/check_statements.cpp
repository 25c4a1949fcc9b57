// Statements and blocks.
#include "sema/body_checker_impl.h"

#include <algorithm>

namespace aether::sema::body_checking {

void BodyChecker::VisitLet(const LetStmt& s) {
    const Type* declared = s.type ? Visit(*s.type) : nullptr;
    const Type* value = Visit(*s.value); // the new names are not visible in their value
    if (declared) {
        ExpectType(value, declared, s.value->range, "the 'let'");
    }
    DeclareBinding(s.binding, declared ? declared : value);
}

void BodyChecker::VisitVar(const VarStmt& s) {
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

void BodyChecker::VisitAssign(const AssignStmt& s) {
    if (body_ == Body::Strategy) {
        diags_.Report(DiagnosticKind::MutationInStrategy, s.range,
                      "assignment is not allowed in a strategy: a strategy is a pure function "
                      "of its uniforms");
    }
    const Type* target = Visit(*s.target);
    const Type* value = Visit(*s.value);
    if (s.op != AssignOp::Assign && !target->IsOpaque() && !value->IsOpaque()) {
        static const BinaryOp kOps[] = {BinaryOp::Add, BinaryOp::Add, BinaryOp::Sub, BinaryOp::Mul,
                                        BinaryOp::Div};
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

void BodyChecker::VisitIf(const IfStmt& s) {
    CheckCondition(*s.condition, "an 'if'");
    CheckBlock(*s.thenBlock);
    if (s.elseBranch) {
        Visit(*s.elseBranch);
    }
}

void BodyChecker::VisitWhile(const WhileStmt& s) {
    ReportLoopInStrategy(s.range);
    CheckCondition(*s.condition, "a 'while'");
    CheckBlock(*s.body);
}

void BodyChecker::VisitFor(const ForStmt& s) {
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
                      "'for' iterates over a range 'a .. b' or an array, not over " + Quote(begin));
    }
    scopes_.emplace_back();
    Declare(s.variable, variable, /*warnIfUnused=*/false);
    CheckBlock(*s.body);
    PopScope();
}

void BodyChecker::VisitReturn(const ReturnStmt& s) {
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

// Checks a block in a scope of its own; its value is the type of its tail, or void.
const Type* BodyChecker::CheckBlock(const Block& block) {
    scopes_.emplace_back();
    for (const StmtPtr& s : block.statements) {
        Visit(*s);
    }
    const Type* value = block.tail ? Visit(*block.tail) : types_.Void();
    PopScope();
    return value;
}

} // namespace aether::sema::body_checking
