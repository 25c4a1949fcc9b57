#include "lower/integrator_ir.h"

namespace aether::lower::ir {

std::string ToString(const Type& t) {
    switch (t.kind) {
    case TypeKind::Void:
        return "void";
    case TypeKind::Bool:
        return "bool";
    case TypeKind::Int:
        return "int";
    case TypeKind::Float:
        return "float";
    case TypeKind::Vec2:
        return "vec2";
    case TypeKind::Rgb:
        return "rgb";
    case TypeKind::Vertex:
        return "Vertex";
    case TypeKind::Path:
        return "Path";
    case TypeKind::PathArray:
        return "[Path; " + std::to_string(kPathArrayCapacity) + "]";
    case TypeKind::Candidate:
        return "Candidate";
    case TypeKind::Tuple: {
        std::string s = "(";
        for (size_t i = 0; i < t.elements.size(); ++i) {
            s += (i ? ", " : "") + ToString(t.elements[i]);
        }
        return s + ")";
    }
    }
    return "?";
}

const char* Name(ExprKind k) {
    switch (k) {
#define AETHER_IR_EXPR(kind, description)                                                          \
    case ExprKind::kind:                                                                           \
        return #kind;
#include "lower/integrator_ir_nodes.def"
    }
    return "?";
}

const char* Name(StmtKind k) {
    switch (k) {
#define AETHER_IR_STMT(kind, description)                                                          \
    case StmtKind::kind:                                                                           \
        return #kind;
#include "lower/integrator_ir_nodes.def"
    }
    return "?";
}

const char* Spelling(UnaryOp op) {
    return op == UnaryOp::Not ? "!" : "-";
}

const char* Spelling(BinaryOp op) {
    static const char* const kSpellings[] = {
        "+", "-", "*", "/", "%", "==", "!=", "<", "<=", ">", ">=", "&&", "||"};
    return kSpellings[static_cast<size_t>(op)];
}

const char* Spelling(AssignOp op) {
    static const char* const kSpellings[] = {"=", "+=", "-=", "*=", "/="};
    return kSpellings[static_cast<size_t>(op)];
}

const char* Spelling(Heuristic h) {
    static const char* const kSpellings[] = {"balance", "power", "cutoff", "maximum"};
    return kSpellings[static_cast<size_t>(h)];
}

std::shared_ptr<Expr> MakeExpr(ExprKind kind, Type type, std::vector<ExprPtr> operands) {
    auto e = std::make_shared<Expr>();
    e->kind = kind;
    e->type = std::move(type);
    e->operands = std::move(operands);
    return e;
}

ExprPtr WithOperands(const ExprPtr& e, std::vector<ExprPtr> operands) {
    if (operands == e->operands) {
        return e;
    }
    auto copy = std::make_shared<Expr>(*e);
    copy->operands = std::move(operands);
    return copy;
}

std::string StrategyName(const Integrator& integrator, SlotStrategy s) {
    return s.IsGenerated() ? integrator.vertexStrategies.at(static_cast<size_t>(s.generated)).name
                           : RuntimeStrategyName(s.runtime);
}

} // namespace aether::lower::ir
