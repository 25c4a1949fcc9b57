#include "symbolic/printer.h"

#include "symbolic/context.h"
#include "symbolic/print_layout.h"

#include <ostream>
#include <vector>

namespace aether::symbolic {
namespace {

using namespace print_layout;

Printed Print(Expr e);

std::string At(Expr e, int minPrec) {
    Printed p = Print(e);
    return p.prec < minPrec ? std::string("(") + p.text + ")" : p.text;
}

std::string Call(const char* name, Expr e) {
    std::string s = std::string(name) + "(";
    for (std::size_t i = 0; i < e->arity(); ++i) {
        s += std::string(i ? ", " : "") + At(e->operand(i), 0);
    }
    return s + ")";
}

bool IsNegativeLiteral(Expr e) {
    return e->IsLiteral() && e->value().IsNegative();
}

std::string Join(const std::vector<std::string>& parts) {
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        s += std::string(i ? " * " : "") + parts[i];
    }
    return s;
}

// A power of a denominator: b, sqrt(b), b^2, b^(3/2).
std::string DenominatorFactor(Expr base, const Rational& p) {
    if (p.IsOne()) {
        return At(base, kPower);
    }
    if (p == Rational(1, 2)) {
        return std::string("sqrt(") + At(base, 0) + ")";
    }
    if (p.IsInteger()) {
        return At(base, kAtom) + std::string("^") + p.ToString();
    }
    return At(base, kAtom) + std::string("^(") + p.ToString() + ")";
}

Printed PrintProduct(Expr e) {
    const ProductLayout layout = LayOutProduct(e);
    const bool negative = layout.coefficient.IsNegative();
    const Rational c = negative ? Negate(layout.coefficient) : layout.coefficient;
    std::vector<std::string> num;
    if (c.num() != 1 || layout.numerator.empty()) {
        num.push_back(std::to_string(c.num()));
    }
    for (Expr x : layout.numerator) {
        num.push_back(At(x, x->IsLiteral() ? kAtom : kProduct));
    }
    std::vector<std::string> den;
    if (c.den() != 1) {
        den.push_back(std::to_string(c.den()));
    }
    for (const auto& [base, power] : layout.denominator) {
        den.push_back(DenominatorFactor(base, power));
    }
    std::string s = Join(num);
    if (!den.empty()) {
        s += std::string(" / ")
             + (den.size() == 1 ? den.front() : std::string("(") + Join(den) + ")");
    }
    if (negative) {
        return {std::string("-") + s, kUnary};
    }
    return {s, kProduct};
}

Printed PrintSum(Expr e) {
    return JoinSum(e, Print, [](const std::string& t) { return "(" + t + ")"; });
}

Printed PrintBinary(Expr e, const char* op, int prec) {
    return {At(e->operand(0), prec + 1) + op + At(e->operand(1), prec + 1), prec};
}

Printed Print(Expr e) {
    switch (e->kind()) {
    case NodeKind::Literal:
        if (e->shape().IsBool()) {
            return {e->value().IsZero() ? "false" : "true", kAtom};
        }
        return {e->value().ToString(),
                e->value().IsNegative() ? kUnary : (e->value().IsInteger() ? kAtom : kProduct)};
    case NodeKind::Constant:
        return {"pi", kAtom};
    case NodeKind::Uniform:
        return {std::string("u") + std::to_string(e->index()), kAtom};
    case NodeKind::Parameter:
        return {e->name(), kAtom};
    case NodeKind::Wild:
        return {std::string(e->payload().wild == WildKind::Literal ? "c" : "x")
                    + std::to_string(e->index()),
                kAtom};
    case NodeKind::Add:
        return PrintSum(e);
    case NodeKind::Mul:
        return PrintProduct(e);
    case NodeKind::Pow: {
        Expr p = e->operand(1);
        if (p->IsLiteral(Rational(1, 2))) {
            return {std::string("sqrt(") + At(e->operand(0), 0) + ")", kAtom};
        }
        if (IsNegativeLiteral(p)) {
            return PrintProduct(e);
        }
        return {At(e->operand(0), kAtom) + std::string("^") + At(p, kAtom), kPower};
    }
    case NodeKind::Exp:
        return {Call("exp", e), kAtom};
    case NodeKind::Log:
        return {Call("log", e), kAtom};
    case NodeKind::Expm1:
        return {Call("expm1", e), kAtom};
    case NodeKind::Log1p:
        return {Call("log1p", e), kAtom};
    case NodeKind::Sin:
        return {Call("sin", e), kAtom};
    case NodeKind::Cos:
        return {Call("cos", e), kAtom};
    case NodeKind::Tan:
        return {Call("tan", e), kAtom};
    case NodeKind::Asin:
        return {Call("asin", e), kAtom};
    case NodeKind::Acos:
        return {Call("acos", e), kAtom};
    case NodeKind::Atan:
        return {Call("atan", e), kAtom};
    case NodeKind::Atan2:
        return {Call("atan2", e), kAtom};
    case NodeKind::Abs:
        return {Call("abs", e), kAtom};
    case NodeKind::Sign:
        return {Call("sign", e), kAtom};
    case NodeKind::Min:
        return {Call("min", e), kAtom};
    case NodeKind::Max:
        return {Call("max", e), kAtom};
    case NodeKind::Select:
        return {Call("select", e), kAtom};
    case NodeKind::Lt:
        return PrintBinary(e, " < ", kCompare);
    case NodeKind::Le:
        return PrintBinary(e, " <= ", kCompare);
    case NodeKind::Eq:
        return PrintBinary(e, " == ", kCompare);
    case NodeKind::Ne:
        return PrintBinary(e, " != ", kCompare);
    case NodeKind::And:
        return PrintBinary(e, " && ", kAnd);
    case NodeKind::Or:
        return PrintBinary(e, " || ", kOr);
    case NodeKind::Not:
        return {std::string("!") + At(e->operand(0), kAtom), kUnary};
    case NodeKind::MakeVector:
        return {Call((std::string("vec") + std::to_string(e->arity())).c_str(), e), kAtom};
    case NodeKind::MakeMatrix:
        return {Call((std::string("mat") + std::to_string(e->arity())).c_str(), e), kAtom};
    case NodeKind::Index:
        return {At(e->operand(0), kAtom) + std::string("[") + std::to_string(e->index()) + "]",
                kAtom};
    case NodeKind::Dot:
        return {Call("dot", e), kAtom};
    case NodeKind::Cross:
        return {Call("cross", e), kAtom};
    case NodeKind::MatVec:
        return {Call("mul", e), kAtom};
    case NodeKind::Transpose:
        return {Call("transpose", e), kAtom};
    }
    return {"?", kAtom};
}

} // namespace

std::string ToString(Expr e) {
    return e ? Print(e).text : "<null>";
}

std::ostream& operator<<(std::ostream& os, Expr e) {
    return os << ToString(e);
}

} // namespace aether::symbolic
