#include "symbolic/mutator.h"

#include "symbolic/ops.h"

namespace aether::symbolic {

Expr Rebuild(Expr e, std::vector<Expr> ops) {
    switch (e->kind()) {
    case NodeKind::Literal:
    case NodeKind::Constant:
    case NodeKind::Uniform:
    case NodeKind::Parameter:
    case NodeKind::Wild:
        return e;
    case NodeKind::Add:
        return Add(std::move(ops));
    case NodeKind::Mul:
        return Mul(std::move(ops));
    case NodeKind::Pow:
        return Pow(ops[0], ops[1]);
    case NodeKind::Exp:
        return Exp(ops[0]);
    case NodeKind::Log:
        return Log(ops[0]);
    case NodeKind::Expm1:
        return Expm1(ops[0]);
    case NodeKind::Log1p:
        return Log1p(ops[0]);
    case NodeKind::Sin:
        return Sin(ops[0]);
    case NodeKind::Cos:
        return Cos(ops[0]);
    case NodeKind::Tan:
        return Tan(ops[0]);
    case NodeKind::Asin:
        return Asin(ops[0]);
    case NodeKind::Acos:
        return Acos(ops[0]);
    case NodeKind::Atan:
        return Atan(ops[0]);
    case NodeKind::Atan2:
        return Atan2(ops[0], ops[1]);
    case NodeKind::Abs:
        return Abs(ops[0]);
    case NodeKind::Sign:
        return Sign(ops[0]);
    case NodeKind::Min:
        return Min(ops[0], ops[1]);
    case NodeKind::Max:
        return Max(ops[0], ops[1]);
    case NodeKind::Select:
        return Select(ops[0], ops[1], ops[2]);
    case NodeKind::Lt:
        return Lt(ops[0], ops[1]);
    case NodeKind::Le:
        return Le(ops[0], ops[1]);
    case NodeKind::Eq:
        return Eq(ops[0], ops[1]);
    case NodeKind::Ne:
        return Ne(ops[0], ops[1]);
    case NodeKind::And:
        return And(ops[0], ops[1]);
    case NodeKind::Or:
        return Or(ops[0], ops[1]);
    case NodeKind::Not:
        return Not(ops[0]);
    case NodeKind::MakeVector:
        return MakeVector(std::move(ops));
    case NodeKind::MakeMatrix:
        return MakeMatrix(std::move(ops));
    case NodeKind::Index:
        return Index(ops[0], e->index());
    case NodeKind::Dot:
        return Dot(ops[0], ops[1]);
    case NodeKind::Cross:
        return Cross(ops[0], ops[1]);
    case NodeKind::MatVec:
        return MatVec(ops[0], ops[1]);
    case NodeKind::Transpose:
        return Transpose(ops[0]);
    }
    return e;
}

Expr Mutator::Mutate(Expr e) {
    if (auto it = memo_.find(e.get()); it != memo_.end()) {
        return it->second;
    }
    Expr result = Dispatch(e);
    memo_.emplace(e.get(), result);
    return result;
}

Expr Mutator::MutateOperands(Expr e) {
    std::vector<Expr> ops;
    ops.reserve(e->arity());
    bool changed = false;
    for (Expr x : e->operands()) {
        ops.push_back(Mutate(x));
        changed |= ops.back() != x;
    }
    return changed ? Rebuild(e, std::move(ops)) : e;
}

Expr Mutator::Dispatch(Expr e) {
    switch (e->kind()) {
#define AETHER_NODE_KIND(name, arity)                                                              \
    case NodeKind::name:                                                                           \
        return Visit##name(e);
#include "symbolic/node_kinds.def"
#undef AETHER_NODE_KIND
    }
    return e;
}

} // namespace aether::symbolic
