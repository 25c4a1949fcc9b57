#include "lower/integrator_analysis.h"

#include <algorithm>

namespace aether::lower::ir {

bool Changes(const Body& body, const Variable* v, Change change) {
    return std::any_of(body.begin(), body.end(),
                       [&](const StmtPtr& s) { return Changes(*s, v, change); });
}

bool Changes(const Stmt& s, const Variable* v, Change change) {
    switch (s.kind) {
    case StmtKind::Declare:
    case StmtKind::Assign:
        return s.variable == v;
    case StmtKind::Append:
    case StmtKind::Sample:
    case StmtKind::ArrayAppend:
        return change == Change::Mutating && s.variable == v;
    case StmtKind::ForRange:
    case StmtKind::ForEach:
    case StmtKind::Combine:
        return s.variable == v || Changes(s.body, v, change);
    case StmtKind::If:
    case StmtKind::While:
    case StmtKind::Block:
        return Changes(s.body, v, change) || Changes(s.otherwise, v, change);
    case StmtKind::Return:
    case StmtKind::Break:
    case StmtKind::Continue:
    case StmtKind::Evaluate:
    case StmtKind::Record:
        return false;
    }
    return true;
}

bool Returns(const Stmt& s, const Variable* v) {
    const auto any = [&](const Body& b) {
        return std::any_of(b.begin(), b.end(), [&](const StmtPtr& t) { return Returns(*t, v); });
    };
    if (s.kind == StmtKind::Return) {
        return !s.operands.empty() && s.operands[0]->kind == ExprKind::Local
               && s.operands[0]->variable == v;
    }
    return any(s.body) || any(s.otherwise);
}

bool LeavesLoop(const Body& body) {
    return std::any_of(body.begin(), body.end(), [](const StmtPtr& s) {
        switch (s->kind) {
        case StmtKind::Break:
        case StmtKind::Continue:
            return true;
        case StmtKind::If:
        case StmtKind::Block:
            return LeavesLoop(s->body) || LeavesLoop(s->otherwise);
        default:
            return false;
        }
    });
}

void LocalsRead(const Expr& e, std::vector<const Variable*>& out) {
    if (e.kind == ExprKind::Local) {
        out.push_back(e.variable);
    }
    for (const ExprPtr& o : e.operands) {
        LocalsRead(*o, out);
    }
}

} // namespace aether::lower::ir
