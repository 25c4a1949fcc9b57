#include "lower/integrator_ir_printer.h"

#include <sstream>

namespace aether::lower::ir {

namespace {

class Printer {
public:
    explicit Printer(const Integrator& integrator) : integrator_(integrator) {}

    std::string Expression(const Expr& e) const {
        switch (e.kind) {
        case ExprKind::IntLiteral:
            return std::to_string(e.integer);
        case ExprKind::FloatLiteral:
            return e.spelling;
        case ExprKind::BoolLiteral:
            return e.integer ? "true" : "false";
        case ExprKind::Local:
            return LocalName(*e.variable);
        case ExprKind::Parameter:
            return "params." + integrator_.parameters[static_cast<size_t>(e.integer)].name;
        case ExprKind::Unary:
            return std::string(Spelling(e.unaryOp)) + "(" + Expression(*e.operands[0]) + ")";
        case ExprKind::Binary:
            return "(" + Expression(*e.operands[0]) + " " + Spelling(e.binaryOp) + " "
                   + Expression(*e.operands[1]) + ")";
        case ExprKind::Builtin: {
            const language::Builtin& b = language::BuiltinInfo(e.builtin);
            return b.kind == language::BuiltinKind::Constant ? std::string(b.name)
                                                             : std::string(b.name) + Operands(e);
        }
        case ExprKind::Call:
            return integrator_.functions[static_cast<size_t>(e.integer)].name + Operands(e);
        case ExprKind::TupleElement:
            return Expression(*e.operands[0]) + "." + std::to_string(e.integer);
        default:
            return std::string(Name(e.kind)) + Operands(e);
        }
    }

    void Statements(const Body& body, int indent, std::ostringstream& out) const {
        for (const StmtPtr& s : body) {
            Statement(*s, indent, out);
        }
    }

    static std::string LocalName(const Variable& v) { return v.name + "." + std::to_string(v.id); }

private:
    std::string Operands(const Expr& e) const {
        std::string s = "(";
        for (size_t i = 0; i < e.operands.size(); ++i) {
            s += (i ? ", " : "") + Expression(*e.operands[i]);
        }
        return s + ")";
    }

    void Statement(const Stmt& s, int indent, std::ostringstream& out) const {
        const std::string pad(2 * static_cast<size_t>(indent), ' ');
        const auto operand = [&](size_t i) { return Expression(*s.operands[i]); };
        const auto nested = [&](const Body& body) {
            out << " {\n";
            Statements(body, indent + 1, out);
            out << pad << "}";
        };
        out << pad;
        switch (s.kind) {
        case StmtKind::Declare:
            out << (s.variable->isMutable ? "var " : "let ") << LocalName(*s.variable) << ": "
                << ToString(s.variable->type) << " = " << operand(0);
            break;
        case StmtKind::Assign:
            out << LocalName(*s.variable) << " " << Spelling(s.assignOp) << " " << operand(0);
            break;
        case StmtKind::If:
            out << "if " << operand(0);
            nested(s.body);
            if (!s.otherwise.empty()) {
                out << " else";
                nested(s.otherwise);
            }
            break;
        case StmtKind::While:
            out << "while " << operand(0);
            nested(s.body);
            break;
        case StmtKind::ForRange:
            out << "for " << LocalName(*s.variable) << " in " << operand(0) << " .. " << operand(1)
                << (s.checksInterrupt ? "" : " bounded");
            nested(s.body);
            break;
        case StmtKind::ForEach:
            out << "for " << LocalName(*s.variable) << " in " << operand(0);
            nested(s.body);
            break;
        case StmtKind::Combine: {
            out << "combine<" << Spelling(s.heuristic) << "> " << LocalName(*s.variable) << " in (";
            for (size_t i = 0; i < s.operands.size(); ++i) {
                out << (i ? ", " : "") << operand(i);
            }
            out << ")";
            if (s.pairing) {
                out << " paired(slots "
                    << (s.pairing->slotBase ? Expression(*s.pairing->slotBase) : "0");
                for (const int64_t c : s.pairing->pairing.counts) {
                    out << " " << (c >= 0 ? "+" : "") << c;
                }
                out << ")";
            }
            nested(s.body);
            break;
        }
        case StmtKind::Return:
            out << "return" << (s.operands.empty() ? "" : " " + operand(0));
            break;
        case StmtKind::Break:
            out << "break";
            break;
        case StmtKind::Continue:
            out << "continue";
            break;
        case StmtKind::Evaluate:
            out << operand(0);
            break;
        case StmtKind::Append: {
            out << "append " << LocalName(*s.variable) << " "
                << StrategyName(integrator_, s.strategy) << "(";
            for (size_t i = 0; i < s.operands.size(); ++i) {
                out << (i ? ", " : "") << operand(i);
            }
            out << ")";
            break;
        }
        case StmtKind::Sample:
            out << "sample " << LocalName(*s.variable);
            break;
        case StmtKind::ArrayAppend:
            out << "push " << LocalName(*s.variable) << " " << operand(0);
            break;
        case StmtKind::Record:
            out << "record " << operand(0) << " " << operand(1);
            break;
        case StmtKind::Block:
            out << "block";
            nested(s.body);
            break;
        }
        out << "\n";
    }

    const Integrator& integrator_;
};

} // namespace

std::string Print(const Integrator& integrator) {
    const Printer printer(integrator);
    std::ostringstream out;
    out << "integrator " << integrator.name << "(";
    for (size_t i = 0; i < integrator.parameters.size(); ++i) {
        const IntegratorParameter& p = integrator.parameters[i];
        out << (i ? ", " : "") << p.name << ": " << ToString(p.type) << " = " << p.defaultValue;
    }
    out << ")\n";
    // The vertex strategies its paths append, derived: their densities' measure.
    for (const StrategyKernel& k : integrator.vertexStrategies) {
        out << "vertex strategy " << k.name << " (" << k.location << "): "
            << (k.branches.front().form.density.measure == symbolic::Measure::SolidAngle
                    ? "solid angle"
                    : "area")
            << " density, " << k.uniformCount << " uniform" << (k.uniformCount == 1 ? "" : "s")
            << "\n";
    }
    for (const Function& f : integrator.functions) {
        out << "fn " << f.name << "(";
        for (size_t i = 0; i < f.parameters.size(); ++i) {
            out << (i ? ", " : "") << Printer::LocalName(*f.parameters[i]) << ": "
                << ToString(f.parameters[i]->type);
        }
        out << ") -> " << ToString(f.result) << " {\n";
        printer.Statements(f.body, 1, out);
        out << "}\n";
    }
    return out.str();
}

std::string Print(const Integrator& integrator, const Expr& e) {
    return Printer(integrator).Expression(e);
}

} // namespace aether::lower::ir
