#include "codegen/cpp/expression_emitter.h"

#include "symbolic/context.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <vector>

namespace aether::codegen::cpp {

using symbolic::Expr;
using symbolic::NodeKind;
using symbolic::Rational;

namespace {

// C++ precedence levels, loosest first.
enum Precedence : int {
    kConditional = 1,
    kOr,
    kAnd,
    kEquality,
    kRelational,
    kAdditive,
    kMultiplicative,
    kUnary,
    kAtomic,
};

const char* Component(int i) {
    static const char* const names[] = {".x", ".y", ".z", ".w"};
    return names[i];
}

bool IsNegative(Expr e) {
    return e->IsLiteral() && e->value().IsNegative();
}

} // namespace

std::string FloatLiteral(double value, Precision precision) {
    char buffer[40];
    if (precision == Precision::F32) {
        std::snprintf(buffer, sizeof buffer, "%.9g",
                      static_cast<double>(static_cast<float>(value)));
    } else {
        std::snprintf(buffer, sizeof buffer, "%.17g", value);
    }
    std::string s = buffer;
    // Shortest form that reads back as the same value, for readability: 0.5 not 0.5000...
    for (int digits = 1; digits < 17; ++digits) {
        std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
        const double back = std::strtod(buffer, nullptr);
        if (precision == Precision::F32 ? static_cast<float>(back) == static_cast<float>(value)
                                        : back == value) {
            s = buffer;
            break;
        }
    }
    if (s.find_first_of(".en") == std::string::npos) {
        s += ".0";
    }
    return precision == Precision::F32 ? s + "f" : s;
}

void ExpressionEmitter::BindUniform(int index, std::string text) {
    uniforms_[index] = std::move(text);
}

void ExpressionEmitter::BindParameter(const std::string& name, std::string text) {
    parameters_[name] = std::move(text);
}

void ExpressionEmitter::CountUses(Expr root) {
    if (uses_[root.get()]++ > 0) {
        return; // its operands were counted on the first visit
    }
    for (Expr x : root->operands()) {
        CountUses(x);
    }
}

std::string ExpressionEmitter::Emit(Expr e) {
    return EmitNode(e).text;
}

std::string ExpressionEmitter::At(Expr e, int precedence) {
    Text t = EmitNode(e);
    return t.precedence < precedence ? "(" + t.text + ")" : t.text;
}

std::string ExpressionEmitter::Atom(Expr e) {
    Text t = EmitNode(e);
    if (t.precedence >= kAtomic) {
        return t.text;
    }
    return Define(e, t.text);
}

std::string ExpressionEmitter::Define(Expr e, const std::string& text) {
    const std::string name = "t" + std::to_string(temporaries_++);
    statements_ += indent_ + "const " + (e->shape().IsBool() ? "bool " : "Float ") + name + " = "
                   + text + ";\n";
    emitted_[e.get()] = {name, kAtomic};
    return name;
}

std::string ExpressionEmitter::Call(const char* function, Expr e) {
    std::string s = std::string(function) + "(";
    for (std::size_t i = 0; i < e->arity(); ++i) {
        s += (i ? ", " : "") + At(e->operand(i), kConditional);
    }
    return s + ")";
}

ExpressionEmitter::Text ExpressionEmitter::EmitNode(Expr e) {
    if (auto it = emitted_.find(e.get()); it != emitted_.end()) {
        return it->second;
    }
    Text t = EmitUncached(e);
    // A leaf is as cheap to repeat as a temporary; anything else used twice is computed once.
    const bool leaf = e->arity() == 0 || e->Is(NodeKind::Index); // scalarized: Index is a leaf
    if (uses_[e.get()] > 1 && !leaf) {
        return {Define(e, t.text), kAtomic};
    }
    emitted_[e.get()] = t;
    return t;
}

std::string ExpressionEmitter::Leaf(Expr e) {
    switch (e->kind()) {
    case NodeKind::Uniform: {
        auto it = uniforms_.find(e->index());
        if (it == uniforms_.end()) {
            throw std::logic_error("emit: unbound uniform u" + std::to_string(e->index()));
        }
        return it->second;
    }
    case NodeKind::Parameter: {
        auto it = parameters_.find(e->name());
        if (it == parameters_.end()) {
            throw std::logic_error("emit: unbound parameter " + e->name());
        }
        read_.insert(e->name());
        return it->second;
    }
    case NodeKind::Index: {
        Expr base = e->operand(0);
        if (base->Is(NodeKind::Parameter)) {
            return Leaf(base) + Component(e->index());
        }
        if (base->Is(NodeKind::Index) && base->operand(0)->Is(NodeKind::Parameter)) {
            return Leaf(base->operand(0)) + "[" + std::to_string(base->index()) + "]"
                   + Component(e->index());
        }
        break;
    }
    default:
        break;
    }
    throw std::logic_error("emit: not a leaf: " + symbolic::ToString(e));
}

ExpressionEmitter::Text ExpressionEmitter::EmitUncached(Expr e) {
    const auto unary = [&](const char* f) { return Text{Call(f, e), kAtomic}; };
    const auto binary = [&](const char* op, int precedence) {
        return Text{At(e->operand(0), precedence) + op + At(e->operand(1), precedence + 1),
                    precedence};
    };
    switch (e->kind()) {
    case NodeKind::Literal:
        if (e->shape().IsBool()) {
            return {e->value().IsZero() ? "false" : "true", kAtomic};
        }
        return {FloatLiteral(e->value().ToDouble(), precision_), IsNegative(e) ? kUnary : kAtomic};
    case NodeKind::Constant:
        return {"kPi", kAtomic};
    case NodeKind::Uniform:
    case NodeKind::Parameter:
    case NodeKind::Index:
        return {Leaf(e), kAtomic};
    case NodeKind::Add: {
        Text sum;
        return EmitHalfVectorSum(e, &sum) ? sum : EmitAdd(e);
    }
    case NodeKind::Mul:
        return EmitMul(e);
    case NodeKind::Pow:
        return EmitPow(e->operand(0), e->operand(1));
    case NodeKind::Exp:
        return unary("std::exp");
    case NodeKind::Log:
        return unary("std::log");
    case NodeKind::Expm1:
        return unary("std::expm1");
    case NodeKind::Log1p:
        return unary("std::log1p");
    case NodeKind::Sin:
        return unary("std::sin");
    case NodeKind::Cos:
        return unary("std::cos");
    case NodeKind::Tan:
        return unary("std::tan");
    case NodeKind::Asin:
        return unary("SafeAsin");
    case NodeKind::Acos:
        return unary("SafeAcos");
    case NodeKind::Atan:
        return unary("std::atan");
    case NodeKind::Atan2:
        return unary("std::atan2");
    case NodeKind::Abs:
        return unary("std::abs");
    case NodeKind::Sign:
        return unary("Sign");
    case NodeKind::Min:
        return unary("std::min");
    case NodeKind::Max:
        return unary("std::max");
    case NodeKind::Select:
        return {At(e->operand(0), kOr) + " ? " + At(e->operand(1), kOr) + " : "
                    + At(e->operand(2), kConditional),
                kConditional};
    case NodeKind::Lt:
        return binary(" < ", kRelational);
    case NodeKind::Le:
        return binary(" <= ", kRelational);
    case NodeKind::Eq:
        return binary(" == ", kEquality);
    case NodeKind::Ne:
        return binary(" != ", kEquality);
    case NodeKind::And:
        return binary(" && ", kAnd);
    case NodeKind::Or:
        // a || (b && c): the parentheses C++ does not need but -Wparentheses asks for.
        return {At(e->operand(0), kAnd + 1) + " || " + At(e->operand(1), kAnd + 1), kOr};
    case NodeKind::Not:
        return {"!" + At(e->operand(0), kUnary), kUnary};
    case NodeKind::Wild:
    case NodeKind::MakeVector:
    case NodeKind::MakeMatrix:
    case NodeKind::Dot:
    case NodeKind::Cross:
    case NodeKind::MatVec:
    case NodeKind::Transpose:
        break;
    }
    throw std::logic_error("emit: not a scalar node: " + symbolic::ToString(e));
}

ExpressionEmitter::Text ExpressionEmitter::EmitAdd(Expr e) {
    // A term with a negative coefficient is subtracted: a - 2 * b, not a + -2 * b; so the sum
    // starts with a positive term where it has one.
    const auto isNegative = [](Expr term) {
        return IsNegative(term) || (term->Is(NodeKind::Mul) && IsNegative(term->operand(0)));
    };
    std::vector<Expr> terms;
    for (Expr term : e->operands()) {
        if (!isNegative(term)) {
            terms.push_back(term);
        }
    }
    for (Expr term : e->operands()) {
        if (isNegative(term)) {
            terms.push_back(term);
        }
    }
    std::string s;
    for (Expr term : terms) {
        const bool negative = isNegative(term);
        if (s.empty()) {
            s = At(term, kAdditive);
            continue;
        }
        if (!negative) {
            s += " + " + At(term, kAdditive + 1);
            continue;
        }
        Text t = EmitNode(term);
        // EmitMul/literals put the sign first; strip it so that the term reads "- x".
        if (t.text.size() > 1 && t.text[0] == '-' && t.precedence >= kMultiplicative) {
            s += " - " + t.text.substr(1);
        } else {
            s += " + " + (t.precedence <= kAdditive ? "(" + t.text + ")" : t.text);
        }
    }
    return {s, kAdditive};
}

namespace {

// v when s = v.x^2 + v.y^2 (+ v.z^2 ...) over all the components of one vector parameter v;
// null otherwise.
Expr SquaredLengthOf(Expr s) {
    if (!s->Is(NodeKind::Add) || s->arity() < 2) {
        return Expr();
    }
    Expr vector;
    unsigned components = 0;
    for (Expr t : s->operands()) {
        if (!t->Is(NodeKind::Pow) || !t->operand(1)->IsLiteral(Rational(2))) {
            return Expr();
        }
        Expr c = t->operand(0);
        if (!c->Is(NodeKind::Index) || !c->operand(0)->Is(NodeKind::Parameter)
            || (vector && c->operand(0) != vector) || c->index() < 0 || c->index() >= 4) {
            return Expr();
        }
        vector = c->operand(0);
        components |= 1u << c->index();
    }
    const bool all = vector->shape().IsVector() && components == (1u << vector->shape().rows) - 1;
    return all ? vector : Expr();
}

// v when base^exponent = |v|^-1 of a vector parameter v (normalize(v) = v * it), which is
// emitted as InverseLength; null otherwise.
Expr InverseLengthOf(Expr base, const Expr& exponent) {
    return exponent->IsLiteral(Rational(-1, 2)) ? SquaredLengthOf(base) : Expr();
}

// A term of a sum as its sign and its factors: -2 * a * b is (-1, {2, a, b}) with the -1 apart.
struct SignedTerm {
    bool negative = false;
    std::vector<Expr> factors;
};

SignedTerm Split(Expr term) {
    SignedTerm t;
    if (!term->Is(NodeKind::Mul)) {
        t.factors.push_back(term);
        return t;
    }
    for (Expr f : term->operands()) {
        if (f->IsLiteral(Rational(-1))) {
            t.negative = !t.negative;
        } else {
            t.factors.push_back(f);
        }
    }
    return t;
}

// e = Index(vector, *i).
bool IsComponentOf(Expr e, Expr vector, int* i) {
    if (!e->Is(NodeKind::Index) || e->operand(0) != vector) {
        return false;
    }
    *i = e->index();
    return true;
}

} // namespace

// x_i + o_i (or its negation) with x the unit point and o_i = wo_i * |wo|^-1 a normalized
// vector parameter's component.
bool ExpressionEmitter::EmitHalfVectorSum(Expr e, Text* text) {
    if (!unitPoint_ || e->arity() != 2 || !unitPoint_->shape().IsVector()
        || unitPoint_->shape().rows != 3) {
        return false;
    }
    for (int k = 0; k < 2; ++k) {
        const SignedTerm x = Split(e->operand(std::size_t(k)));
        const SignedTerm o = Split(e->operand(std::size_t(1 - k)));
        int i = -1, j = -1;
        if (x.negative != o.negative || x.factors.size() != 1 || o.factors.size() != 2
            || !IsComponentOf(x.factors[0], unitPoint_, &i)) {
            continue;
        }
        for (int f = 0; f < 2; ++f) {
            const Expr component = o.factors[std::size_t(f)];
            const Expr scale = o.factors[std::size_t(1 - f)];
            const Expr wo = scale->Is(NodeKind::Pow)
                                ? InverseLengthOf(scale->operand(0), scale->operand(1))
                                : Expr();
            if (!wo || !IsComponentOf(component, wo, &j) || j != i || wo->shape().rows != 3) {
                continue;
            }
            const std::string ex = Excess(unitPoint_, Expr());
            const std::string eo = Excess(wo, scale);
            const std::string sum = "HalfVectorSum(" + Atom(x.factors[0]) + ", "
                                    + Atom(symbolic::Mul(component, scale)) + ", " + ex + ", " + eo
                                    + ")";
            *text = x.negative ? Text{"-" + sum, kUnary} : Text{sum, kAtomic};
            return true;
        }
    }
    return false;
}

// A temporary for UnitExcess of `vector` (times `scale`, when given), defined once.
std::string ExpressionEmitter::Excess(Expr vector, const Expr& scale) {
    std::vector<std::string> parts;
    for (int c = 0; c < 3; ++c) {
        const Expr component = symbolic::Index(vector, c);
        parts.push_back(Atom(scale ? symbolic::Mul(component, scale) : component));
    }
    const std::string call = "UnitExcess(" + parts[0] + ", " + parts[1] + ", " + parts[2] + ")";
    if (const auto it = excess_.find(call); it != excess_.end()) {
        return it->second;
    }
    const std::string name = "t" + std::to_string(temporaries_++);
    statements_ += indent_ + "const Float " + name + " = " + call + ";\n";
    excess_.emplace(call, name);
    return name;
}

ExpressionEmitter::Text ExpressionEmitter::EmitMul(Expr e) {
    std::string numerator;
    std::string denominator;
    int denominatorFactors = 0;
    bool negate = false;
    const auto append = [](std::string& s, const std::string& factor) {
        s += (s.empty() ? "" : " * ") + factor;
    };
    for (Expr f : e->operands()) {
        if (f->IsLiteral(Rational(-1))) {
            negate = !negate;
            continue;
        }
        if (IsNegative(f)) {
            negate = !negate;
            append(numerator, FloatLiteral(-f->value().ToDouble(), precision_));
            continue;
        }
        if (f->Is(NodeKind::Pow) && IsNegative(f->operand(1))
            && !InverseLengthOf(f->operand(0), f->operand(1))) {
            const Rational power = symbolic::Negate(f->operand(1)->value());
            // A reciprocal used more than once: its base is computed once (the Pow node, not
            // the base, is what the use count saw).
            Text d = power == Rational(1) ? (uses_[f.get()] > 1 ? Text{Atom(f->operand(0)), kAtomic}
                                                                : EmitNode(f->operand(0)))
                                          : EmitPow(f->operand(0), f->context().Literal(power));
            append(denominator, d.precedence <= kMultiplicative ? "(" + d.text + ")" : d.text);
            ++denominatorFactors;
            continue;
        }
        append(numerator, At(f, kMultiplicative));
    }
    std::string s = numerator.empty() ? FloatLiteral(1, precision_) : numerator;
    if (!denominator.empty()) {
        s += " / " + (denominatorFactors > 1 ? "(" + denominator + ")" : denominator);
    }
    if (negate) {
        // -a * b / c reads as ((-a) * b) / c, which is -(a * b / c) exactly: negation is exact.
        return {"-" + s, numerator.find(' ') == std::string::npos && denominator.empty()
                             ? kUnary
                             : kMultiplicative};
    }
    return {s, kMultiplicative};
}

ExpressionEmitter::Text ExpressionEmitter::EmitPow(Expr base, const Expr& exponent) {
    if (InverseLengthOf(base, exponent)) {
        // normalize(wo) of a direction parameter, which its caller has usually normalized.
        return {"InverseLength(" + At(base, kConditional) + ")", kAtomic};
    }
    if (!exponent->IsLiteral()) {
        return {"std::pow(" + At(base, kConditional) + ", " + At(exponent, kConditional) + ")",
                kAtomic};
    }
    const Rational p = exponent->value();
    if (p == Rational(1, 2)) {
        return {"SafeSqrt(" + At(base, kConditional) + ")", kAtomic};
    }
    if (p == Rational(-1)) {
        return {FloatLiteral(1, precision_) + " / " + At(base, kUnary), kMultiplicative};
    }
    if (p == Rational(-1, 2)) {
        return {FloatLiteral(1, precision_) + " / SafeSqrt(" + At(base, kConditional) + ")",
                kMultiplicative};
    }
    if (p == Rational(2) || p == Rational(3)) {
        const std::string b = Atom(base);
        return {p == Rational(2) ? b + " * " + b : b + " * " + b + " * " + b, kMultiplicative};
    }
    if (p == Rational(3, 2)) {
        const std::string b = Atom(base);
        return {b + " * SafeSqrt(" + b + ")", kMultiplicative};
    }
    return {"std::pow(" + At(base, kConditional) + ", " + FloatLiteral(p.ToDouble(), precision_)
                + ")",
            kAtomic};
}

} // namespace aether::codegen::cpp
