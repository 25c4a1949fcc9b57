#include "symbolic/printer.h"

#include "symbolic/context.h"

#include <ostream>
#include <vector>

namespace aether::symbolic {
namespace {

// Binding strength, loosest first.
enum Prec { kOr = 1, kAnd, kCompare, kSum, kProduct, kUnary, kPower, kAtom };

struct Printed {
    std::string text;
    int prec;
};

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

// A product's factors, split into a rational coefficient, numerator and denominator factors
// (those raised to a negative literal power, with the power negated).
struct Fraction {
    Rational coefficient = 1;
    std::vector<std::string> num;
    std::vector<std::string> den;
};

Fraction Split(Expr e) {
    Fraction f;
    auto factor = [&](Expr x) {
        if (x->IsLiteral()) {
            // An unsimplified product may have several literals; they print as one.
            const auto product = Mul(f.coefficient, x->value());
            if (product) {
                f.coefficient = *product;
            } else {
                f.num.push_back(At(x, kAtom));
            }
        } else if (x->Is(NodeKind::Pow) && IsNegativeLiteral(x->operand(1))) {
            const Rational p = Negate(x->operand(1)->value());
            Expr base = x->operand(0);
            if (p.IsOne()) {
                f.den.push_back(At(base, kPower));
            } else if (p == Rational(1, 2)) {
                f.den.push_back(std::string("sqrt(") + At(base, 0) + ")");
            } else if (p.IsInteger()) {
                f.den.push_back(At(base, kAtom) + std::string("^") + p.ToString());
            } else {
                f.den.push_back(At(base, kAtom) + std::string("^(") + p.ToString() + ")");
            }
        } else {
            f.num.push_back(At(x, kProduct));
        }
    };
    if (e->Is(NodeKind::Mul)) {
        for (Expr x : e->operands()) {
            factor(x);
        }
    } else {
        factor(e);
    }
    return f;
}

std::string Join(const std::vector<std::string>& parts) {
    std::string s;
    for (std::size_t i = 0; i < parts.size(); ++i) {
        s += std::string(i ? " * " : "") + parts[i];
    }
    return s;
}

Printed PrintProduct(Expr e) {
    Fraction f = Split(e);
    const bool negative = f.coefficient.IsNegative();
    const Rational c = negative ? Negate(f.coefficient) : f.coefficient;
    std::vector<std::string> num;
    if (c.num() != 1 || f.num.empty()) {
        num.push_back(std::to_string(c.num()));
    }
    num.insert(num.end(), f.num.begin(), f.num.end());
    std::vector<std::string> den;
    if (c.den() != 1) {
        den.push_back(std::to_string(c.den()));
    }
    den.insert(den.end(), f.den.begin(), f.den.end());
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

// Terms print in canonical order, except that negated terms go after the others, so that
// v1 - v0 does not print as -v0 + v1.
Printed PrintSum(Expr e) {
    std::vector<Printed> positive;
    std::vector<Printed> negative;
    for (Expr t : e->operands()) {
        Printed term = Print(t);
        (term.prec == kUnary && term.text.starts_with("-") ? negative : positive).push_back(term);
    }
    std::string s;
    for (const Printed& term : positive) {
        const std::string text = term.prec <= kSum ? "(" + term.text + ")" : term.text;
        s += s.empty() ? text : " + " + text;
    }
    for (const Printed& term : negative) {
        s += s.empty() ? term.text : " - " + term.text.substr(1);
    }
    return {s, kSum};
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
