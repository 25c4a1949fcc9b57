// Rules for vectors and matrices. Most of them scalarise: a component of an explicit vector,
// sum, product, cross product or matrix product becomes a scalar expression, so that the
// scalar rules can work on it. Vectors of locally constant parameters stay whole.
#include "symbolic/canonical_order.h"
#include "symbolic/ops.h"
#include "symbolic/rule.h"

namespace aether::symbolic {
namespace {

// These rules look at the whole node (bound to x) and decline by returning no expression.
using Structural = Expr (*)(Expr);

Expr NodeRule(const RuleInput& in, NodeKind kind, NodeKind operandKind, Structural f) {
    Expr e = in[kX];
    if (!e->Is(kind) || !e->operand(0)->Is(operandKind)) {
        return Expr();
    }
    return f(e);
}

Expr ComponentOfVector(Expr e) {
    return e->operand(0)->operand(e->index());
}

Expr ComponentOfSum(Expr e) {
    std::vector<Expr> terms;
    for (Expr t : e->operand(0)->operands()) {
        terms.push_back(Index(t, e->index()));
    }
    return Add(std::move(terms));
}

Expr ComponentOfProduct(Expr e) {
    std::vector<Expr> factors;
    for (Expr f : e->operand(0)->operands()) {
        factors.push_back(f->shape().IsScalar() ? f : Index(f, e->index()));
    }
    return Mul(std::move(factors));
}

// Component i of a x b: a[i+1] b[i+2] - a[i+2] b[i+1] (indices mod 3).
Expr CrossComponent(Expr a, Expr b, int i) {
    const int j = (i + 1) % 3;
    const int k = (i + 2) % 3;
    return Index(a, j) * Index(b, k) - Index(a, k) * Index(b, j);
}

Expr ComponentOfCross(Expr e) {
    return CrossComponent(e->operand(0)->operand(0), e->operand(0)->operand(1), e->index());
}

Expr ComponentOfMatVec(Expr e) {
    Expr m = e->operand(0)->operand(0);
    Expr v = e->operand(0)->operand(1);
    std::vector<Expr> terms;
    for (int j = 0; j < m->shape().cols; ++j) {
        terms.push_back(Index(Index(m, j), e->index()) * Index(v, j));
    }
    return Add(std::move(terms));
}

Expr ColumnOfTranspose(Expr e) {
    Expr m = e->operand(0)->operand(0);
    std::vector<Expr> row;
    for (int j = 0; j < m->shape().cols; ++j) {
        row.push_back(Index(Index(m, j), e->index()));
    }
    return MakeVector(std::move(row));
}

Expr ComponentOfSelect(Expr e) {
    Expr s = e->operand(0);
    return Select(s->operand(0), Index(s->operand(1), e->index()),
                  Index(s->operand(2), e->index()));
}

// A rule over Index nodes whose operand has kind `operand`, rewritten by f.
template <NodeKind operand, Structural f>
Expr IndexOf(const RuleInput& in) {
    return NodeRule(in, NodeKind::Index, operand, f);
}

// dot(a, b) as a sum of component products, when one side is an explicit vector.
Expr DotOfComponents(const RuleInput& in) {
    Expr a = in[kX];
    Expr b = in[kY];
    if (!a->Is(NodeKind::MakeVector) && !b->Is(NodeKind::MakeVector)) {
        return Expr();
    }
    std::vector<Expr> terms;
    for (int i = 0; i < a->shape().rows; ++i) {
        terms.push_back(Index(a, i) * Index(b, i));
    }
    return Add(std::move(terms));
}

// The scalar factors of a product with a vector, pulled out of a bilinear operation.
Expr PullScalars(const RuleInput& in, Expr (*f)(Expr, Expr)) {
    for (int side = 0; side < 2; ++side) {
        Expr v = in[side == 0 ? kX : kY];
        if (!v->Is(NodeKind::Mul)) {
            continue;
        }
        std::vector<Expr> scalars(v->operands().begin(), v->operands().end() - 1);
        Expr vector = v->operands().back();
        Expr inner = side == 0 ? f(vector, in[kY]) : f(in[kX], vector);
        scalars.push_back(inner);
        return Mul(std::move(scalars));
    }
    return Expr();
}

// dot(a + b, c) = dot(a, c) + dot(b, c) when the sum varies with the uniforms; a locally
// constant sum (an edge v1 - v0) is kept whole, as it is cheaper.
Expr DistributeDot(const RuleInput& in) {
    for (int side = 0; side < 2; ++side) {
        Expr s = in[side == 0 ? kX : kY];
        if (!s->Is(NodeKind::Add) || IsConstant(s)) {
            continue;
        }
        std::vector<Expr> terms;
        for (Expr t : s->operands()) {
            terms.push_back(side == 0 ? Dot(t, in[kY]) : Dot(in[kX], t));
        }
        return Add(std::move(terms));
    }
    return Expr();
}

// A declared unit direction has unit length.
Expr UnitDot(const RuleInput& in) {
    Expr v = in[kX];
    if (!v->Is(NodeKind::Parameter) || !v->payload().orthonormal || !v->shape().IsVector()) {
        return Expr();
    }
    return in.ctx.Literal(1);
}

// Columns i and j of an orthonormal frame: dot is 1 when i = j and 0 otherwise.
Expr FrameDot(const RuleInput& in) {
    Expr a = in[kX];
    Expr b = in[kY];
    if (!a->Is(NodeKind::Index) || !b->Is(NodeKind::Index) || a->operand(0) != b->operand(0)) {
        return Expr();
    }
    Expr frame = a->operand(0);
    if (!frame->Is(NodeKind::Parameter) || !frame->payload().orthonormal) {
        return Expr();
    }
    return in.ctx.Literal(a->index() == b->index() ? 1 : 0);
}

Expr CrossOfComponents(const RuleInput& in) {
    if (!in[kX]->Is(NodeKind::MakeVector) || !in[kY]->Is(NodeKind::MakeVector)) {
        return Expr();
    }
    std::vector<Expr> parts;
    for (int i = 0; i < 3; ++i) {
        parts.push_back(CrossComponent(in[kX], in[kY], i));
    }
    return MakeVector(std::move(parts));
}

// M * (x, y, z) = x M[0] + y M[1] + z M[2], the columns weighted by the components.
Expr MatVecOfComponents(const RuleInput& in) {
    Expr v = in[kY];
    if (!v->Is(NodeKind::MakeVector)) {
        return Expr();
    }
    std::vector<Expr> terms;
    for (int j = 0; j < v->shape().rows; ++j) {
        terms.push_back(v->operand(static_cast<std::size_t>(j)) * Index(in[kX], j));
    }
    return Add(std::move(terms));
}

Expr FrameInverse(const RuleInput& in) {
    Expr f = in[kX];
    if (!f->Is(NodeKind::Parameter) || !f->payload().orthonormal) {
        return Expr();
    }
    return in[kZ];
}

Expr VectorOfComponents(const RuleInput& in) {
    Expr e = in[kX];
    if (!e->Is(NodeKind::MakeVector) || !e->operand(0)->Is(NodeKind::Index)) {
        return Expr();
    }
    Expr v = e->operand(0)->operand(0);
    if (!(v->shape() == e->shape())) {
        return Expr();
    }
    for (std::size_t i = 0; i < e->arity(); ++i) {
        Expr c = e->operand(i);
        if (!c->Is(NodeKind::Index) || c->operand(0) != v || c->index() != static_cast<int>(i)) {
            return Expr();
        }
    }
    return v;
}

} // namespace

const RuleTable& VectorRules() {
    static Wilds p;
    using enum FloatSafety;
    static const Expr m = p.ctx.Wild(kX, WildKind::Any, Shape::Matrix(3));
    static const Expr a = p.ctx.Wild(kX, WildKind::Any, Shape::Vector(3));
    static const Expr b = p.ctx.Wild(kY, WildKind::Any, Shape::Vector(3));
    static const Expr v = p.ctx.Wild(kZ, WildKind::Any, Shape::Vector(3));
    static const RuleTable table = {
        // Components of explicit vectors, sums, products, cross and matrix products: the
        // same arithmetic evaluation performs, so exact or one reassociation of a sum.
        Rewrite("index-of-vector", p.x, IndexOf<NodeKind::MakeVector, ComponentOfVector>, Exact),
        Rewrite("index-of-matrix", p.x, IndexOf<NodeKind::MakeMatrix, ComponentOfVector>, Exact),
        Rewrite("index-of-sum", p.x, IndexOf<NodeKind::Add, ComponentOfSum>, Exact),
        Rewrite("index-of-product", p.x, IndexOf<NodeKind::Mul, ComponentOfProduct>, Exact),
        Rewrite("index-of-cross", p.x, IndexOf<NodeKind::Cross, ComponentOfCross>, Exact),
        Rewrite("index-of-matvec", p.x, IndexOf<NodeKind::MatVec, ComponentOfMatVec>, Rounding),
        Rewrite("index-of-transpose", p.x, IndexOf<NodeKind::Transpose, ColumnOfTranspose>, Exact),
        Rewrite("index-of-select", p.x, IndexOf<NodeKind::Select, ComponentOfSelect>, Exact),
        // Dot products: orthonormal frames, then scalarisation and bilinearity (reassociation
        // of the sum: one rounding per term).
        Rewrite("dot-frame", Dot(a, b), FrameDot, Rounding),
        Rewrite("dot-unit", Dot(a, a), UnitDot, Rounding),
        Rewrite("dot-of-components", Dot(a, b), DotOfComponents, Rounding),
        Rewrite(
            "dot-scalars-out", Dot(a, b), [](const RuleInput& in) { return PullScalars(in, Dot); },
            Rounding),
        Rewrite("dot-distribute", Dot(a, b), DistributeDot, Rounding),
        // dot and cross are (anti)commutative to the bit: the same products, the same sum.
        Rewrite("dot-order", Dot(a, b), Dot(b, a), Exact).When([](const RuleInput& in) {
            return CanonicalLess(in[kY], in[kX]);
        }),
        Rewrite(
            "cross-self", Cross(a, a),
            [](const RuleInput& in) { return Zero(in.ctx, Shape::Vector(3)); }, Domain),
        Rewrite("cross-order", Cross(a, b), -Cross(b, a), Exact).When([](const RuleInput& in) {
            return CanonicalLess(in[kY], in[kX]);
        }),
        Rewrite(
            "cross-scalars-out", Cross(a, b),
            [](const RuleInput& in) { return PullScalars(in, Cross); }, Rounding),
        Rewrite("cross-of-components", Cross(a, b), CrossOfComponents, Exact),
        // Matrix products: by columns for an explicit vector; a frame undoes its transpose.
        Rewrite("matvec-of-components", MatVec(m, b), MatVecOfComponents, Rounding),
        Rewrite("matvec-frame-inverse", MatVec(Transpose(m), MatVec(m, v)), FrameInverse, Rounding),
        Rewrite("transpose-transpose", Transpose(Transpose(m)), m, Exact),
        Rewrite("vector-of-components", p.x, VectorOfComponents, Exact),
    };
    return table;
}

} // namespace aether::symbolic
