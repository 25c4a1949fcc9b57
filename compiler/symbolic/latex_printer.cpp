#include "symbolic/latex_printer.h"

#include "symbolic/context.h"
#include "symbolic/print_layout.h"

#include <vector>

namespace aether::symbolic {
namespace {

// LaTeX needs parentheses where the text form does, except inside \frac, \sqrt and exponents,
// which group by braces.
using namespace print_layout;

Printed Print(Expr e);

std::string At(Expr e, int minPrec) {
    Printed p = Print(e);
    return p.prec < minPrec ? "\\left(" + p.text + "\\right)" : p.text;
}

std::string Arguments(Expr e) {
    std::string s;
    for (std::size_t i = 0; i < e->arity(); ++i) {
        s += (i ? ", " : "") + At(e->operand(i), 0);
    }
    return s;
}

std::string Function(const char* name, Expr e) {
    return std::string(name) + "\\left(" + Arguments(e) + "\\right)";
}

// Names may contain '_', which LaTeX reads as a subscript.
std::string Escaped(const std::string& name) {
    std::string s;
    for (const char c : name) {
        s += c == '_' ? std::string("\\_") : std::string(1, c);
    }
    return s;
}

std::string RationalText(const Rational& r) {
    if (r.IsInteger()) {
        return std::to_string(r.num());
    }
    return "\\frac{" + std::to_string(r.num()) + "}{" + std::to_string(r.den()) + "}";
}

// A power with the exponent in braces; a half power is a square root.
std::string Power(Expr base, const Rational& p) {
    if (p == Rational(1, 2)) {
        return "\\sqrt{" + At(base, 0) + "}";
    }
    if (p.IsOne()) {
        return At(base, kPower);
    }
    return At(base, kAtom) + "^{" + RationalText(p) + "}";
}

// A product as coefficient times numerator factors over denominator factors (those raised to
// a negative literal power).
Printed PrintProduct(Expr e) {
    const ProductLayout layout = LayOutProduct(e);
    const bool negative = layout.coefficient.IsNegative();
    const Rational c = negative ? Negate(layout.coefficient) : layout.coefficient;
    std::vector<std::string> den;
    if (c.den() != 1) {
        den.push_back(std::to_string(c.den()));
    }
    for (const auto& [base, power] : layout.denominator) {
        den.push_back(Power(base, power));
    }
    // A lone numerator of a fraction needs no parentheses: the braces of \frac group it.
    const int numeratorPrec =
        !den.empty() && layout.numerator.size() == 1 && c.num() == 1 ? 0 : kProduct;
    std::vector<std::string> numerator;
    if (c.num() != 1 || layout.numerator.empty()) {
        numerator.push_back(std::to_string(c.num()));
    }
    for (Expr x : layout.numerator) {
        numerator.push_back(At(x, numeratorPrec));
    }
    auto join = [](const std::vector<std::string>& parts) {
        std::string s;
        for (std::size_t i = 0; i < parts.size(); ++i) {
            s += (i ? " \\cdot " : "") + parts[i];
        }
        return s;
    };
    std::string s =
        den.empty() ? join(numerator) : "\\frac{" + join(numerator) + "}{" + join(den) + "}";
    if (negative) {
        return {"-" + s, kUnary};
    }
    return {s, den.empty() ? kProduct : kAtom};
}

Printed PrintSum(Expr e) {
    return JoinSum(e, Print, [](const std::string& t) { return "\\left(" + t + "\\right)"; });
}

Printed Binary(Expr e, const char* op, int prec) {
    return {At(e->operand(0), prec + 1) + op + At(e->operand(1), prec + 1), prec};
}

Printed Print(Expr e) {
    switch (e->kind()) {
    case NodeKind::Literal:
        if (e->shape().IsBool()) {
            return {e->value().IsZero() ? "\\mathrm{false}" : "\\mathrm{true}", kAtom};
        }
        if (e->value().IsNegative()) {
            return {"-" + RationalText(Negate(e->value())), kUnary};
        }
        return {RationalText(e->value()), kAtom};
    case NodeKind::Constant:
        return {"\\pi", kAtom};
    case NodeKind::Uniform:
        return {"u_{" + std::to_string(e->index()) + "}", kAtom};
    case NodeKind::Parameter:
        return {"\\mathit{" + Escaped(e->name()) + "}", kAtom};
    case NodeKind::Wild:
        return {"w_{" + std::to_string(e->index()) + "}", kAtom};
    case NodeKind::Add:
        return PrintSum(e);
    case NodeKind::Mul:
        return PrintProduct(e);
    case NodeKind::Pow: {
        Expr p = e->operand(1);
        if (p->IsLiteral() && p->value().IsNegative()) {
            return PrintProduct(e);
        }
        if (p->IsLiteral()) {
            return {Power(e->operand(0), p->value()), kPower};
        }
        return {At(e->operand(0), kAtom) + "^{" + At(p, 0) + "}", kPower};
    }
    case NodeKind::Exp:
        return {"e^{" + At(e->operand(0), 0) + "}", kPower};
    case NodeKind::Log:
        return {Function("\\log", e), kAtom};
    case NodeKind::Expm1:
        return {"\\left(e^{" + At(e->operand(0), 0) + "} - 1\\right)", kAtom};
    case NodeKind::Log1p:
        return {"\\log\\left(1 + " + At(e->operand(0), 0) + "\\right)", kAtom};
    case NodeKind::Sin:
        return {Function("\\sin", e), kAtom};
    case NodeKind::Cos:
        return {Function("\\cos", e), kAtom};
    case NodeKind::Tan:
        return {Function("\\tan", e), kAtom};
    case NodeKind::Asin:
        return {Function("\\arcsin", e), kAtom};
    case NodeKind::Acos:
        return {Function("\\arccos", e), kAtom};
    case NodeKind::Atan:
        return {Function("\\arctan", e), kAtom};
    case NodeKind::Atan2:
        return {Function("\\operatorname{atan2}", e), kAtom};
    case NodeKind::Abs:
        return {"\\left|" + At(e->operand(0), 0) + "\\right|", kAtom};
    case NodeKind::Sign:
        return {Function("\\operatorname{sign}", e), kAtom};
    case NodeKind::Min:
        return {Function("\\min", e), kAtom};
    case NodeKind::Max:
        return {Function("\\max", e), kAtom};
    case NodeKind::Select:
        return {"\\begin{cases}" + At(e->operand(1), 0) + " & \\text{if } " + At(e->operand(0), 0)
                    + " \\\\ " + At(e->operand(2), 0) + " & \\text{otherwise}\\end{cases}",
                kAtom};
    case NodeKind::Lt:
        return Binary(e, " < ", kCompare);
    case NodeKind::Le:
        return Binary(e, " \\le ", kCompare);
    case NodeKind::Eq:
        return Binary(e, " = ", kCompare);
    case NodeKind::Ne:
        return Binary(e, " \\ne ", kCompare);
    case NodeKind::And:
        return Binary(e, " \\wedge ", kAnd);
    case NodeKind::Or:
        return Binary(e, " \\vee ", kOr);
    case NodeKind::Not:
        return {"\\neg " + At(e->operand(0), kAtom), kUnary};
    case NodeKind::MakeVector:
    case NodeKind::MakeMatrix: {
        std::string s = "\\begin{pmatrix}";
        for (std::size_t i = 0; i < e->arity(); ++i) {
            s += (i ? " \\\\ " : "") + At(e->operand(i), 0);
        }
        return {s + "\\end{pmatrix}", kAtom};
    }
    case NodeKind::Index:
        return {At(e->operand(0), kAtom) + "_{" + std::to_string(e->index()) + "}", kAtom};
    case NodeKind::Dot:
        return {At(e->operand(0), kAtom) + " \\cdot " + At(e->operand(1), kAtom), kProduct};
    case NodeKind::Cross:
        return {At(e->operand(0), kAtom) + " \\times " + At(e->operand(1), kAtom), kProduct};
    case NodeKind::MatVec:
        return {At(e->operand(0), kAtom) + " " + At(e->operand(1), kAtom), kProduct};
    case NodeKind::Transpose:
        return {At(e->operand(0), kAtom) + "^{\\mathsf{T}}", kPower};
    }
    return {"?", kAtom};
}

} // namespace

std::string ToLatex(Expr e) {
    return e ? Print(e).text : "\\varnothing";
}

} // namespace aether::symbolic
