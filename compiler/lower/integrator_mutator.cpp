#include "lower/integrator_mutator.h"

namespace aether::lower::ir {

ExprPtr Mutator::Mutate(const ExprPtr& e) {
    return MutateOperands(e);
}

StmtPtr Mutator::Mutate(const StmtPtr& s) {
    return MutateChildren(s);
}

Body Mutator::MutateBody(const Body& body) {
    Body out;
    out.reserve(body.size());
    for (const StmtPtr& s : body) {
        out.push_back(Mutate(s));
    }
    return out == body ? body : out;
}

ExprPtr Mutator::MutateOperands(const ExprPtr& e) {
    std::vector<ExprPtr> operands;
    operands.reserve(e->operands.size());
    for (const ExprPtr& o : e->operands) {
        operands.push_back(Mutate(o));
    }
    return WithOperands(e, std::move(operands));
}

StmtPtr Mutator::MutateChildren(const StmtPtr& s) {
    std::vector<ExprPtr> operands;
    operands.reserve(s->operands.size());
    for (const ExprPtr& o : s->operands) {
        operands.push_back(o ? Mutate(o) : o);
    }
    return WithChildren(s, std::move(operands), MutateBody(s->body), MutateBody(s->otherwise));
}

StmtPtr WithChildren(const StmtPtr& s, std::vector<ExprPtr> operands, Body body, Body otherwise) {
    if (operands == s->operands && body == s->body && otherwise == s->otherwise) {
        return s;
    }
    auto copy = std::make_shared<Stmt>(*s);
    copy->operands = std::move(operands);
    copy->body = std::move(body);
    copy->otherwise = std::move(otherwise);
    return copy;
}

} // namespace aether::lower::ir
