#include "symbolic/cost.h"

#include <cstdlib>
#include <unordered_set>
#include <vector>

namespace aether::symbolic {
namespace {

template <typename Weight>
int Sum(Expr root, Weight weight) {
    std::unordered_set<const Node*> seen;
    std::vector<Expr> stack{root};
    int total = 0;
    while (!stack.empty()) {
        Expr e = stack.back();
        stack.pop_back();
        if (!seen.insert(e.get()).second) {
            continue;
        }
        total += weight(e);
        stack.insert(stack.end(), e->operands().begin(), e->operands().end());
    }
    return total;
}

bool IsLeaf(Expr e) {
    return e->arity() == 0;
}

} // namespace

int NodeCost(Expr e) {
    const int n = static_cast<int>(e->arity());
    const int lanes = e->shape().Size();
    switch (e->kind()) {
    case NodeKind::Literal:
    case NodeKind::Constant:
    case NodeKind::Uniform:
    case NodeKind::Parameter:
    case NodeKind::Wild:
    case NodeKind::MakeVector:
    case NodeKind::MakeMatrix:
    case NodeKind::Index:
        return 0;
    case NodeKind::Add:
        return (n - 1) * lanes;
    case NodeKind::Mul:
        return (n - 1) * lanes;
    case NodeKind::Pow: {
        Expr p = e->operand(1);
        if (!p->IsLiteral()) {
            return 40; // exp(y log x)
        }
        const Rational r = p->value();
        const int division = r.IsNegative() ? 4 : 0;
        if (r.IsInteger()) {
            return division
                   + (std::abs(r.num()) <= 4 ? static_cast<int>(std::abs(r.num())) - 1 : 40);
        }
        return division + (r.den() == 2 ? 4 + static_cast<int>(std::abs(r.num()) / 2) : 40);
    }
    case NodeKind::Exp:
    case NodeKind::Log:
    case NodeKind::Expm1:
    case NodeKind::Log1p:
    case NodeKind::Sin:
    case NodeKind::Cos:
        return 20;
    case NodeKind::Tan:
    case NodeKind::Asin:
    case NodeKind::Acos:
    case NodeKind::Atan:
        return 25;
    case NodeKind::Atan2:
        return 30;
    case NodeKind::Abs:
    case NodeKind::Sign:
    case NodeKind::Min:
    case NodeKind::Max:
    case NodeKind::Lt:
    case NodeKind::Le:
    case NodeKind::Eq:
    case NodeKind::Ne:
    case NodeKind::And:
    case NodeKind::Or:
    case NodeKind::Not:
        return 1;
    case NodeKind::Select:
        return 2;
    case NodeKind::Dot:
        return 2 * e->operand(0)->shape().rows - 1;
    case NodeKind::Cross:
        return 9;
    case NodeKind::MatVec:
        return e->operand(0)->shape().Size() * 2 - e->shape().rows;
    case NodeKind::Transpose:
        return 0;
    }
    return 0;
}

int Cost(Expr e) {
    return Sum(e, NodeCost);
}

int OperationCount(Expr e) {
    // A reciprocal that is a factor of a product is that product's division, not an
    // operation of its own: a * b^-1 is one operation, as a / b is.
    std::unordered_set<const Node*> divisions;
    Sum(e, [&](Expr x) {
        if (x->Is(NodeKind::Mul)) {
            for (Expr f : x->operands()) {
                if (f->Is(NodeKind::Pow) && f->operand(1)->IsLiteral(Rational(-1))) {
                    divisions.insert(f.get());
                }
            }
        }
        return 0;
    });
    return Sum(e, [&](Expr x) {
        if (IsLeaf(x) || x->Is(NodeKind::MakeVector) || x->Is(NodeKind::MakeMatrix)
            || x->Is(NodeKind::Index) || divisions.count(x.get()) != 0) {
            return 0;
        }
        return static_cast<int>(x->Is(NodeKind::Add) || x->Is(NodeKind::Mul) ? x->arity() - 1 : 1);
    });
}
} // namespace aether::symbolic
