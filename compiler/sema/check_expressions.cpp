// Expressions other than calls and members: operators, literals, indexing, if-values.
#include "sema/body_checker_impl.h"

#include <algorithm>

namespace aether::sema::body_checking {

const Type* BodyChecker::VisitUnary(const UnaryExpr& e) {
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

const Type* BodyChecker::VisitBinary(const BinaryExpr& e) {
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

const Type* BodyChecker::VisitConstant(const ConstantExpr& e) {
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

const Type* BodyChecker::VisitIndex(const IndexExpr& e) {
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

const Type* BodyChecker::VisitTuple(const TupleExpr& e) {
    std::vector<const Type*> elements;
    for (const ExprPtr& x : e.elements) {
        elements.push_back(Visit(*x));
    }
    return types_.Tuple(std::move(elements));
}

const Type* BodyChecker::VisitArray(const ArrayExpr& e) {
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

const Type* BodyChecker::VisitIf(const IfExpr& e) {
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
                  "the branches of an 'if' have different types: " + Quote(a) + " and " + Quote(b));
    return types_.Error();
}

const Type* BodyChecker::BinaryResult(BinaryOp op, const Type* a, const Type* b) {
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

const Type* BodyChecker::Arithmetic(BinaryOp op, const Type* a, const Type* b) {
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

void BodyChecker::CheckCondition(const Expr& e, const char* what) {
    const Type* t = Visit(e);
    if (!t->IsOpaque() && !t->Is(TypeKind::Bool)) {
        diags_.Report(DiagnosticKind::ConditionNotBool, e.range,
                      std::string("the condition of ") + what + " must be a 'bool', found "
                          + Quote(t));
    }
}

void BodyChecker::ExpectType(const Type* actual, const Type* expected, SourceRange range,
                             const char* what) {
    if (!IsAssignable(actual, expected)) {
        diags_.Report(DiagnosticKind::TypeMismatch, range,
                      std::string(what) + " expects " + Quote(expected) + ", found "
                          + Quote(actual));
    }
}

} // namespace aether::sema::body_checking
