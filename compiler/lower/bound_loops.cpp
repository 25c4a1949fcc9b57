#include "lower/integrator_mutator.h"
#include "lower/integrator_passes.h"

namespace aether::lower {

namespace {

using namespace ir;

// Far more than any range bounded by sizes runs, far less than one that could hang a render.
constexpr int64_t kSmall = 1 << 16;

// An upper bound on e's value where the IR shows one: a literal, a path's or array's size
// (at most 64) plus a constant, or the min of anything and such an expression.
std::optional<int64_t> UpperBound(const Expr& e) {
    switch (e.kind) {
    case ExprKind::IntLiteral:
        return e.integer;
    case ExprKind::PathSize:
    case ExprKind::ArraySize:
        return int64_t{64};
    case ExprKind::Binary: {
        const std::optional<int64_t> a = UpperBound(*e.operands[0]);
        const Expr& k = *e.operands[1];
        if (a && k.kind == ExprKind::IntLiteral && k.integer >= -kSmall && k.integer <= kSmall) {
            if (e.binaryOp == BinaryOp::Add) {
                return *a + k.integer;
            }
            if (e.binaryOp == BinaryOp::Sub) {
                return *a - k.integer;
            }
        }
        return std::nullopt;
    }
    case ExprKind::Builtin:
        if (e.builtin == language::BuiltinId::Min) {
            const std::optional<int64_t> a = UpperBound(*e.operands[0]);
            const std::optional<int64_t> b = UpperBound(*e.operands[1]);
            return a && b ? std::min(*a, *b) : a ? a : b;
        }
        return std::nullopt;
    default:
        return std::nullopt;
    }
}

class Bound : public Mutator {
public:
    using Mutator::Mutate;
    StmtPtr Mutate(const StmtPtr& s) override {
        const StmtPtr x = MutateChildren(s);
        if (x->kind != StmtKind::ForRange || !x->checksInterrupt) {
            return x;
        }
        const Expr& begin = *x->operands[0];
        const std::optional<int64_t> end = UpperBound(*x->operands[1]);
        const bool small = begin.kind == ExprKind::IntLiteral && begin.integer >= -kSmall && end
                           && *end - begin.integer <= kSmall;
        if (!small) {
            return x;
        }
        auto copy = std::make_shared<Stmt>(*x);
        copy->checksInterrupt = false;
        return copy;
    }
};

} // namespace

void BoundLoops(Integrator& integrator) {
    Bound bound;
    for (Function& f : integrator.functions) {
        f.body = bound.MutateBody(f.body);
    }
}

} // namespace aether::lower
