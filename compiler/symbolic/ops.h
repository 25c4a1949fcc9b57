// Builders for every operation of the expression language. They check shapes (throwing
// std::invalid_argument on a mismatch, which is a caller bug) and put the result in canonical
// structural form: nested sums and products are flattened and their operands sorted, and a
// sum or product of one operand is that operand. They do not simplify: that is Simplify's job.
#pragma once

#include "symbolic/context.h"
#include "symbolic/expr.h"

#include <vector>

namespace aether::symbolic {

Expr Add(std::vector<Expr> terms); // needs at least one term
Expr Mul(std::vector<Expr> factors);
Expr Add(Expr a, Expr b);
Expr Mul(Expr a, Expr b);
Expr Sub(Expr a, Expr b);
Expr Neg(Expr a);
Expr Div(Expr a, Expr b);
Expr Pow(Expr base, Expr exponent);
Expr Pow(Expr base, const Rational& exponent);
Expr Sqrt(Expr a);
Expr Exp(Expr a);
Expr Log(Expr a);
Expr Expm1(Expr a);
Expr Log1p(Expr a);
Expr Sin(Expr a);
Expr Cos(Expr a);
Expr Tan(Expr a);
Expr Asin(Expr a);
Expr Acos(Expr a);
Expr Atan(Expr a);
Expr Atan2(Expr y, Expr x);
Expr Abs(Expr a);
Expr Sign(Expr a);
Expr Min(Expr a, Expr b);
Expr Max(Expr a, Expr b);
Expr Clamp(Expr a, Expr lo, Expr hi);
Expr Select(Expr condition, Expr thenValue, Expr elseValue);
Expr Lt(Expr a, Expr b);
Expr Le(Expr a, Expr b);
Expr Gt(Expr a, Expr b);
Expr Ge(Expr a, Expr b);
Expr Eq(Expr a, Expr b);
Expr Ne(Expr a, Expr b);
Expr And(Expr a, Expr b);
Expr Or(Expr a, Expr b);
Expr Not(Expr a);

Expr MakeVector(std::vector<Expr> components);
Expr MakeMatrix(std::vector<Expr> columns);
Expr Index(Expr vectorOrMatrix, int i); // component of a vector, column of a matrix
Expr Dot(Expr a, Expr b);
Expr Cross(Expr a, Expr b);
Expr Length(Expr v);
Expr Normalize(Expr v);
Expr MatVec(Expr m, Expr v);
Expr Transpose(Expr m);
// A frame is a matrix whose columns are the local axes expressed in world space.
Expr ToWorld(Expr frame, Expr local);
Expr ToLocal(Expr frame, Expr world);

// The zero of a shape (a literal, or a vector/matrix of literal zeros).
Expr Zero(Context& ctx, Shape shape);
bool IsZero(Expr e);
// Whether e contains no uniform (it is locally constant).
bool IsConstant(Expr e);
// Whether e contains uniform `index`.
bool DependsOn(Expr e, int index);

// Operators, for readable construction in tests and rule tables. Integers are exact literals.
inline Expr operator+(Expr a, Expr b) {
    return Add(a, b);
}
inline Expr operator-(Expr a, Expr b) {
    return Sub(a, b);
}
inline Expr operator*(Expr a, Expr b) {
    return Mul(a, b);
}
inline Expr operator/(Expr a, Expr b) {
    return Div(a, b);
}
inline Expr operator-(Expr a) {
    return Neg(a);
}
inline Expr operator+(Expr a, std::int64_t b) {
    return Add(a, a->context().Literal(b));
}
inline Expr operator+(std::int64_t a, Expr b) {
    return Add(b->context().Literal(a), b);
}
inline Expr operator-(Expr a, std::int64_t b) {
    return Sub(a, a->context().Literal(b));
}
inline Expr operator-(std::int64_t a, Expr b) {
    return Sub(b->context().Literal(a), b);
}
inline Expr operator*(Expr a, std::int64_t b) {
    return Mul(a, a->context().Literal(b));
}
inline Expr operator*(std::int64_t a, Expr b) {
    return Mul(b->context().Literal(a), b);
}
inline Expr operator/(Expr a, std::int64_t b) {
    return Div(a, a->context().Literal(b));
}
inline Expr operator/(std::int64_t a, Expr b) {
    return Div(b->context().Literal(a), b);
}

} // namespace aether::symbolic
