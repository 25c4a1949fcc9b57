#include "codegen/cpp/scalarize.h"

#include "symbolic/mutator.h"
#include "symbolic/ops.h"
#include "symbolic/printer.h"

#include <stdexcept>
#include <vector>

namespace aether::codegen::cpp {

using symbolic::Expr;
using symbolic::NodeKind;

namespace {

[[noreturn]] void Unsupported(Expr e, const char* what) {
    throw std::logic_error(std::string("scalarize: ") + what + ": " + symbolic::ToString(e));
}

} // namespace

Expr Scalarizer::Scalar(Expr e) {
    if (auto it = scalars_.find(e.get()); it != scalars_.end()) {
        return it->second;
    }
    Expr result = ScalarUncached(e);
    scalars_.emplace(e.get(), result);
    return result;
}

Expr Scalarizer::Component(Expr v, int i) {
    const std::pair<const symbolic::Node*, int> key{v.get(), i};
    if (auto it = components_.find(key); it != components_.end()) {
        return it->second;
    }
    Expr result = ComponentUncached(v, i);
    components_.emplace(key, result);
    return result;
}

Expr Scalarizer::ScalarUncached(Expr e) {
    if (!e->shape().IsScalar() && !e->shape().IsBool()) {
        Unsupported(e, "not a scalar");
    }
    switch (e->kind()) {
    case NodeKind::Index:
        return Component(e->operand(0), e->index());
    case NodeKind::Dot: {
        std::vector<Expr> terms;
        for (int i = 0; i < e->operand(0)->shape().rows; ++i) {
            terms.push_back(Component(e->operand(0), i) * Component(e->operand(1), i));
        }
        return symbolic::Add(std::move(terms));
    }
    default:
        break;
    }
    if (e->arity() == 0) {
        return e;
    }
    std::vector<Expr> ops;
    bool changed = false;
    for (Expr x : e->operands()) {
        ops.push_back(Scalar(x));
        changed |= ops.back() != x;
    }
    return changed ? symbolic::Rebuild(e, std::move(ops)) : e;
}

Expr Scalarizer::ComponentUncached(Expr v, int i) {
    if (v->shape().IsMatrix()) {
        Unsupported(v, "a matrix where a vector is expected");
    }
    switch (v->kind()) {
    case NodeKind::Parameter:
        return symbolic::Index(v, i);
    case NodeKind::MakeVector:
        return Scalar(v->operand(static_cast<std::size_t>(i)));
    case NodeKind::Add: {
        std::vector<Expr> terms;
        for (Expr t : v->operands()) {
            terms.push_back(Component(t, i));
        }
        return symbolic::Add(std::move(terms));
    }
    case NodeKind::Mul: {
        // Scalars first, then the one vector operand (ops.h's invariant).
        std::vector<Expr> factors;
        for (Expr f : v->operands()) {
            factors.push_back(f->shape().IsScalar() ? Scalar(f) : Component(f, i));
        }
        return symbolic::Mul(std::move(factors));
    }
    case NodeKind::Select:
        return symbolic::Select(Scalar(v->operand(0)), Component(v->operand(1), i),
                                Component(v->operand(2), i));
    case NodeKind::Cross: {
        const int j = (i + 1) % 3;
        const int k = (i + 2) % 3;
        Expr a = v->operand(0);
        Expr b = v->operand(1);
        return Component(a, j) * Component(b, k) - Component(a, k) * Component(b, j);
    }
    case NodeKind::MatVec: {
        std::vector<Expr> terms;
        for (int k = 0; k < v->operand(1)->shape().rows; ++k) {
            terms.push_back(Entry(v->operand(0), i, k) * Component(v->operand(1), k));
        }
        return symbolic::Add(std::move(terms));
    }
    case NodeKind::Index: // a column of a matrix
        return Entry(v->operand(0), i, v->index());
    default:
        Unsupported(v, "no components");
    }
}

Expr Scalarizer::Entry(Expr m, int row, int column) {
    switch (m->kind()) {
    case NodeKind::Parameter:
        return symbolic::Index(symbolic::Index(m, column), row);
    case NodeKind::MakeMatrix:
        return Component(m->operand(static_cast<std::size_t>(column)), row);
    case NodeKind::Transpose:
        return Entry(m->operand(0), column, row);
    case NodeKind::Add: {
        std::vector<Expr> terms;
        for (Expr t : m->operands()) {
            terms.push_back(Entry(t, row, column));
        }
        return symbolic::Add(std::move(terms));
    }
    case NodeKind::Mul: {
        std::vector<Expr> factors;
        for (Expr f : m->operands()) {
            factors.push_back(f->shape().IsScalar() ? Scalar(f) : Entry(f, row, column));
        }
        return symbolic::Mul(std::move(factors));
    }
    case NodeKind::Select:
        return symbolic::Select(Scalar(m->operand(0)), Entry(m->operand(1), row, column),
                                Entry(m->operand(2), row, column));
    default:
        Unsupported(m, "no matrix entries");
    }
}

} // namespace aether::codegen::cpp
