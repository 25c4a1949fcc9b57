#include "symbolic/ops.h"

#include "symbolic/canonical_order.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace aether::symbolic {
namespace {

void Require(bool ok, const char* what) {
    if (!ok) {
        throw std::invalid_argument(std::string("shape mismatch: ") + what);
    }
}

Context& ContextOf(const std::vector<Expr>& operands) {
    Require(!operands.empty(), "an operation needs at least one operand");
    return operands.front()->context();
}

Expr Unary(NodeKind kind, Expr a) {
    Require(a->shape().IsScalar(), KindName(kind));
    return a->context().Make(kind, Shape::Scalar(), {a});
}

Expr Binary(NodeKind kind, Expr a, Expr b, Shape result) {
    Require(a->shape().IsScalar() && b->shape().IsScalar(), KindName(kind));
    return a->context().Make(kind, result, {a, b});
}

// Flattens nested nodes of `kind` and sorts; scalars stay ahead of the one non-scalar factor.
std::vector<Expr> Flatten(NodeKind kind, const std::vector<Expr>& operands) {
    std::vector<Expr> flat;
    for (Expr e : operands) {
        if (e->Is(kind)) {
            flat.insert(flat.end(), e->operands().begin(), e->operands().end());
        } else {
            flat.push_back(e);
        }
    }
    std::stable_sort(flat.begin(), flat.end(), [](Expr a, Expr b) {
        if (a->shape().IsScalar() != b->shape().IsScalar()) {
            return a->shape().IsScalar();
        }
        return CanonicalLess(a, b);
    });
    return flat;
}

} // namespace

Expr Add(std::vector<Expr> terms) {
    Context& ctx = ContextOf(terms);
    const Shape shape = terms.front()->shape();
    for (Expr t : terms) {
        Require(t->shape() == shape && !shape.IsBool(), "the terms of a sum");
    }
    std::vector<Expr> flat = Flatten(NodeKind::Add, terms);
    return flat.size() == 1 ? flat.front() : ctx.Make(NodeKind::Add, shape, std::move(flat));
}

Expr Mul(std::vector<Expr> factors) {
    Context& ctx = ContextOf(factors);
    Shape shape = Shape::Scalar();
    for (Expr f : factors) {
        Require(!f->shape().IsBool(), "a factor of a product");
        if (!f->shape().IsScalar()) {
            Require(shape.IsScalar(), "a product has at most one vector or matrix factor");
            shape = f->shape();
        }
    }
    std::vector<Expr> flat = Flatten(NodeKind::Mul, factors);
    return flat.size() == 1 ? flat.front() : ctx.Make(NodeKind::Mul, shape, std::move(flat));
}

Expr Add(Expr a, Expr b) {
    return Add(std::vector<Expr>{a, b});
}
Expr Mul(Expr a, Expr b) {
    return Mul(std::vector<Expr>{a, b});
}
Expr Neg(Expr a) {
    return Mul(a->context().Literal(-1), a);
}
Expr Sub(Expr a, Expr b) {
    return Add(a, Neg(b));
}
Expr Div(Expr a, Expr b) {
    return Mul(a, Pow(b, Rational(-1)));
}

Expr Pow(Expr base, Expr exponent) {
    return Binary(NodeKind::Pow, base, exponent, Shape::Scalar());
}
Expr Pow(Expr base, const Rational& exponent) {
    return Pow(base, base->context().Literal(exponent));
}
Expr Sqrt(Expr a) {
    return Pow(a, Rational(1, 2));
}
Expr Exp(Expr a) {
    return Unary(NodeKind::Exp, a);
}
Expr Expm1(Expr a) {
    return Unary(NodeKind::Expm1, a);
}
Expr Log1p(Expr a) {
    return Unary(NodeKind::Log1p, a);
}
Expr Log(Expr a) {
    return Unary(NodeKind::Log, a);
}
Expr Sin(Expr a) {
    return Unary(NodeKind::Sin, a);
}
Expr Cos(Expr a) {
    return Unary(NodeKind::Cos, a);
}
Expr Tan(Expr a) {
    return Unary(NodeKind::Tan, a);
}
Expr Asin(Expr a) {
    return Unary(NodeKind::Asin, a);
}
Expr Acos(Expr a) {
    return Unary(NodeKind::Acos, a);
}
Expr Atan(Expr a) {
    return Unary(NodeKind::Atan, a);
}
Expr Atan2(Expr y, Expr x) {
    return Binary(NodeKind::Atan2, y, x, Shape::Scalar());
}
Expr Abs(Expr a) {
    return Unary(NodeKind::Abs, a);
}
Expr Sign(Expr a) {
    return Unary(NodeKind::Sign, a);
}
Expr Min(Expr a, Expr b) {
    return Binary(NodeKind::Min, a, b, Shape::Scalar());
}
Expr Max(Expr a, Expr b) {
    return Binary(NodeKind::Max, a, b, Shape::Scalar());
}
Expr Clamp(Expr a, Expr lo, Expr hi) {
    return Min(Max(a, lo), hi);
}

Expr Select(Expr condition, Expr thenValue, Expr elseValue) {
    Require(condition->shape().IsBool(), "a select condition is boolean");
    Require(thenValue->shape() == elseValue->shape(), "both sides of a select");
    return condition->context().Make(NodeKind::Select, thenValue->shape(),
                                     {condition, thenValue, elseValue});
}

Expr Lt(Expr a, Expr b) {
    return Binary(NodeKind::Lt, a, b, Shape::Bool());
}
Expr Le(Expr a, Expr b) {
    return Binary(NodeKind::Le, a, b, Shape::Bool());
}
Expr Gt(Expr a, Expr b) {
    return Lt(b, a);
}
Expr Ge(Expr a, Expr b) {
    return Le(b, a);
}
Expr Eq(Expr a, Expr b) {
    return Binary(NodeKind::Eq, a, b, Shape::Bool());
}
Expr Ne(Expr a, Expr b) {
    return Binary(NodeKind::Ne, a, b, Shape::Bool());
}

Expr And(Expr a, Expr b) {
    Require(a->shape().IsBool() && b->shape().IsBool(), "operands of &&");
    if (CanonicalLess(b, a)) {
        std::swap(a, b);
    }
    return a->context().Make(NodeKind::And, Shape::Bool(), {a, b});
}
Expr Or(Expr a, Expr b) {
    Require(a->shape().IsBool() && b->shape().IsBool(), "operands of ||");
    if (CanonicalLess(b, a)) {
        std::swap(a, b);
    }
    return a->context().Make(NodeKind::Or, Shape::Bool(), {a, b});
}
Expr Not(Expr a) {
    Require(a->shape().IsBool(), "operand of !");
    return a->context().Make(NodeKind::Not, Shape::Bool(), {a});
}

Expr MakeVector(std::vector<Expr> components) {
    Context& ctx = ContextOf(components);
    Require(components.size() >= 2 && components.size() <= 4, "a vector has 2 to 4 components");
    for (Expr c : components) {
        Require(c->shape().IsScalar(), "vector components are scalars");
    }
    const int n = static_cast<int>(components.size());
    return ctx.Make(NodeKind::MakeVector, Shape::Vector(n), std::move(components));
}

Expr MakeMatrix(std::vector<Expr> columns) {
    Context& ctx = ContextOf(columns);
    const int n = static_cast<int>(columns.size());
    for (Expr c : columns) {
        Require(c->shape() == Shape::Vector(n), "a matrix has n columns of n components");
    }
    return ctx.Make(NodeKind::MakeMatrix, Shape::Matrix(n), std::move(columns));
}

Expr Index(Expr v, int i) {
    const Shape s = v->shape();
    Require(s.IsVector() || s.IsMatrix(), "only vectors and matrices are indexed");
    Require(i >= 0 && i < (s.IsMatrix() ? s.cols : s.rows), "index in range");
    const Shape result = s.IsMatrix() ? Shape::Vector(s.rows) : Shape::Scalar();
    return v->context().Make(NodeKind::Index, result, {v},
                             WithPayload([&](Payload& p) { p.index = i; }));
}

Expr Dot(Expr a, Expr b) {
    Require(a->shape().IsVector() && a->shape() == b->shape(), "dot of equal vectors");
    return a->context().Make(NodeKind::Dot, Shape::Scalar(), {a, b});
}

Expr Cross(Expr a, Expr b) {
    Require(a->shape() == Shape::Vector(3) && b->shape() == Shape::Vector(3), "cross of vec3");
    return a->context().Make(NodeKind::Cross, Shape::Vector(3), {a, b});
}

Expr Length(Expr v) {
    return Sqrt(Dot(v, v));
}
Expr Normalize(Expr v) {
    return Mul(Pow(Dot(v, v), Rational(-1, 2)), v);
}

Expr MatVec(Expr m, Expr v) {
    Require(m->shape().IsMatrix() && v->shape() == Shape::Vector(m->shape().cols),
            "matrix times vector");
    return m->context().Make(NodeKind::MatVec, Shape::Vector(m->shape().rows), {m, v});
}

Expr Transpose(Expr m) {
    Require(m->shape().IsMatrix(), "transpose of a matrix");
    return m->context().Make(NodeKind::Transpose, m->shape(), {m});
}

Expr ToWorld(Expr frame, Expr local) {
    return MatVec(frame, local);
}
Expr ToLocal(Expr frame, Expr world) {
    return MatVec(Transpose(frame), world);
}

Expr Zero(Context& ctx, Shape shape) {
    if (shape.IsScalar()) {
        return ctx.Literal(0);
    }
    if (shape.IsVector()) {
        return MakeVector(std::vector<Expr>(shape.rows, ctx.Literal(0)));
    }
    Require(shape.IsMatrix(), "zero of a real shape");
    return MakeMatrix(std::vector<Expr>(shape.cols, Zero(ctx, Shape::Vector(shape.rows))));
}

bool IsZero(Expr e) {
    if (e->IsLiteral()) {
        return e->value().IsZero();
    }
    if (e->Is(NodeKind::MakeVector) || e->Is(NodeKind::MakeMatrix)) {
        return std::all_of(e->operands().begin(), e->operands().end(), IsZero);
    }
    return false;
}

bool IsConstant(Expr e) {
    return e->uniformMask() == 0;
}
bool DependsOn(Expr e, int index) {
    return (e->uniformMask() >> index) & 1;
}

} // namespace aether::symbolic
