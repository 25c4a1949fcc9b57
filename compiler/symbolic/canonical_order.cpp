#include "symbolic/canonical_order.h"

#include "symbolic/context.h"

#include <algorithm>
#include <span>

namespace aether::symbolic {
namespace {

int Rank(NodeKind kind) {
    switch (kind) {
    case NodeKind::Literal:
        return 0;
    case NodeKind::Constant:
        return 1;
    case NodeKind::Uniform:
        return 2;
    case NodeKind::Parameter:
        return 3;
    case NodeKind::Wild:
        return 4;
    case NodeKind::Index:
        return 5;
    default:
        return 6 + static_cast<int>(kind);
    }
}

template <typename T>
int Three(const T& a, const T& b) {
    return a < b ? -1 : (b < a ? 1 : 0);
}

// A term of a sum seen as coefficient * factors, so that like terms compare by their
// factors first ("a leading coefficient is free"): u0 - 2 u1 + u0 u1, not -2 u1 + u0 + u0 u1.
struct Term {
    Rational coefficient = 1;
    std::span<const Expr> factors;
};

Term AsTerm(const Expr& e) {
    if (!e->Is(NodeKind::Mul)) {
        return {1, std::span<const Expr>(&e, 1)};
    }
    std::span<const Expr> ops = e->operands();
    if (ops.front()->IsLiteral()) {
        return {ops.front()->value(), ops.subspan(1)};
    }
    return {1, ops};
}

int CompareTerms(Expr a, Expr b) {
    const Term ta = AsTerm(a);
    const Term tb = AsTerm(b);
    const std::size_t n = std::min(ta.factors.size(), tb.factors.size());
    for (std::size_t i = 0; i < n; ++i) {
        if (int r = CompareCanonical(ta.factors[i], tb.factors[i])) {
            return r;
        }
    }
    if (int r = Three(ta.factors.size(), tb.factors.size())) {
        return r;
    }
    if (int r = Three(ta.coefficient, tb.coefficient)) {
        return r;
    }
    return Three(a->Is(NodeKind::Mul), b->Is(NodeKind::Mul));
}

} // namespace

int CompareCanonical(Expr a, Expr b) {
    if (a == b) {
        return 0;
    }
    if ((a->Is(NodeKind::Mul) || b->Is(NodeKind::Mul)) && !a->IsLiteral() && !b->IsLiteral()) {
        return CompareTerms(a, b);
    }
    // A power sorts with its base, so that x, x^2 and x^-1 are neighbours in a product.
    if (a->Is(NodeKind::Pow) != b->Is(NodeKind::Pow)) {
        if (a->Is(NodeKind::Pow) && a->operand(0) != b) {
            return CompareCanonical(a->operand(0), b);
        }
        if (b->Is(NodeKind::Pow) && b->operand(0) != a) {
            return CompareCanonical(a, b->operand(0));
        }
        return a->Is(NodeKind::Pow) ? 1 : -1;
    }
    if (int r = Three(Rank(a->kind()), Rank(b->kind()))) {
        return r;
    }
    // Components of one vector sort together: v[0], v[1], w[0].
    if (a->Is(NodeKind::Index)) {
        if (int r = CompareCanonical(a->operand(0), b->operand(0))) {
            return r;
        }
        return Three(a->index(), b->index());
    }
    const Payload& pa = a->payload();
    const Payload& pb = b->payload();
    if (int r = Three(pa.value, pb.value)) {
        return r;
    }
    if (int r = Three(pa.index, pb.index)) {
        return r;
    }
    if (int r = pa.name.compare(pb.name)) {
        return r < 0 ? -1 : 1;
    }
    if (int r =
            Three(a->shape().rows * 8 + a->shape().cols, b->shape().rows * 8 + b->shape().cols)) {
        return r;
    }
    const std::size_t n = std::min(a->arity(), b->arity());
    for (std::size_t i = 0; i < n; ++i) {
        if (int r = CompareCanonical(a->operand(i), b->operand(i))) {
            return r;
        }
    }
    if (int r = Three(a->arity(), b->arity())) {
        return r;
    }
    // Structurally different nodes that agree on all of the above differ in a flag.
    return Three(a->hash(), b->hash());
}

} // namespace aether::symbolic
