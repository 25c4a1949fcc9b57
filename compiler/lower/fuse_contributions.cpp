#include "lower/integrator_ir_printer.h"
#include "lower/integrator_mutator.h"
#include "lower/integrator_passes.h"

namespace aether::lower {

namespace {

using namespace ir;

class Fuse : public Mutator {
public:
    explicit Fuse(const Integrator& integrator) : integrator_(integrator) {}

    using Mutator::Mutate;
    ExprPtr Mutate(const ExprPtr& e) override {
        const ExprPtr x = MutateOperands(e);
        if (x->kind != ExprKind::Binary || x->binaryOp != BinaryOp::Div
            || x->operands[1]->kind != ExprKind::PathPdf) {
            return x;
        }
        const ExprPtr& path = x->operands[1]->operands[0];
        const ExprPtr& numerator = x->operands[0];
        if (IsIntegrandOf(*numerator, *path)) {
            return MakeExpr(ExprKind::PathContribution, Type::Of(TypeKind::Rgb), {path});
        }
        if (numerator->kind != ExprKind::Binary || numerator->binaryOp != BinaryOp::Mul) {
            return x;
        }
        // A factor times the integrand, either way round.
        for (const size_t i : {size_t{1}, size_t{0}}) {
            const ExprPtr& integrand = numerator->operands[i];
            const ExprPtr& factor = numerator->operands[1 - i];
            if (!IsIntegrandOf(*integrand, *path)) {
                continue;
            }
            const ExprPtr contribution =
                MakeExpr(ExprKind::PathContribution, Type::Of(TypeKind::Rgb), {path});
            if (factor->kind == ExprKind::CandidateWeight) {
                return MakeExpr(ExprKind::WeightedContribution, Type::Of(TypeKind::Rgb),
                                {factor->operands[0], path});
            }
            auto product = std::make_shared<Expr>(*numerator);
            product->operands[i] = contribution;
            return product;
        }
        return x;
    }

private:
    // integrand(q) where q is the same path expression as p (expressions have no effects, so
    // equal text is an equal value).
    bool IsIntegrandOf(const Expr& e, const Expr& p) const {
        return e.kind == ExprKind::PathIntegrand
               && Print(integrator_, *e.operands[0]) == Print(integrator_, p);
    }

    const Integrator& integrator_;
};

} // namespace

void FuseContributions(Integrator& integrator) {
    Fuse fuse(integrator);
    for (Function& f : integrator.functions) {
        f.body = fuse.MutateBody(f.body);
    }
}

} // namespace aether::lower
