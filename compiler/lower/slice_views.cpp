#include "lower/integrator_analysis.h"
#include "lower/integrator_mutator.h"
#include "lower/integrator_passes.h"

#include <algorithm>

namespace aether::lower {

namespace {

using namespace ir;

bool IsSliceOfLocal(const Expr& e) {
    return e.kind == ExprKind::PathSlice && e.operands[0]->kind == ExprKind::Local;
}

ExprPtr AsView(const ExprPtr& slice) {
    auto view = std::make_shared<Expr>(*slice);
    view->kind = ExprKind::PathSliceView;
    return view;
}

// A slice of a local path read within one expression (its contribution, density, integrand or
// size): nothing in an expression assigns to the local, so the view outlives no change.
class ExpressionViews : public Mutator {
public:
    using Mutator::Mutate;
    ExprPtr Mutate(const ExprPtr& e) override {
        const ExprPtr x = MutateOperands(e);
        switch (x->kind) {
        case ExprKind::PathContribution:
        case ExprKind::PathPdf:
        case ExprKind::PathIntegrand:
        case ExprKind::PathSize:
        case ExprKind::WeightedContribution: {
            const size_t i = x->kind == ExprKind::WeightedContribution ? 1 : 0;
            if (!IsSliceOfLocal(*x->operands[i])) {
                return x;
            }
            std::vector<ExprPtr> operands = x->operands;
            operands[i] = AsView(operands[i]);
            return WithOperands(x, std::move(operands));
        }
        default:
            return x;
        }
    }
};

// Views that live longer than one expression: in a variable whose block leaves the path
// alone, and as combine's candidates.
class StatementViews : public Mutator {
public:
    Body MutateBody(const Body& body) override {
        Body out;
        for (size_t i = 0; i < body.size(); ++i) {
            const StmtPtr s = Mutate(body[i]);
            const Body rest(body.begin() + static_cast<std::ptrdiff_t>(i) + 1, body.end());
            if (s->kind == StmtKind::Declare && s->variable->type.Is(TypeKind::Path)
                && IsSliceOfLocal(*s->operands[0])
                && !Changes(rest, s->operands[0]->operands[0]->variable, Change::Assigning)
                && std::none_of(rest.begin(), rest.end(),
                                [&](const StmtPtr& t) { return Returns(*t, s->variable); })) {
                out.push_back(WithChildren(s, {AsView(s->operands[0])}, s->body, s->otherwise));
                continue;
            }
            out.push_back(s);
        }
        return out == body ? body : out;
    }

    using Mutator::Mutate;
    StmtPtr Mutate(const StmtPtr& s) override {
        const StmtPtr x = MutateChildren(s);
        if (x->kind != StmtKind::Combine) {
            return x;
        }
        std::vector<ExprPtr> candidates = x->operands;
        for (ExprPtr& c : candidates) {
            if (IsSliceOfLocal(*c)
                && !Changes(x->body, c->operands[0]->variable, Change::Assigning)) {
                c = AsView(c);
            }
        }
        return WithChildren(x, std::move(candidates), x->body, x->otherwise);
    }
};

} // namespace

void SliceViews(Integrator& integrator) {
    ExpressionViews expressions;
    StatementViews statements;
    for (Function& f : integrator.functions) {
        f.body = statements.MutateBody(expressions.MutateBody(f.body));
    }
}

} // namespace aether::lower
