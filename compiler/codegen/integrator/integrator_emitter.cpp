#include "codegen/integrator/integrator_emitter.h"

#include "codegen/integrator/cpp_names.h"
#include "codegen/integrator/cpp_printer.h"

#include <algorithm>

namespace aether::codegen {

using namespace lower::ir;

std::string StrategyEnumerator(lower::SlotStrategy s) {
    if (s.IsGenerated()) {
        return "aether::rt::GeneratedStrategy(" + std::to_string(s.generated) + ")";
    }
    return std::string("aether::rt::StrategyId::") + lower::RuntimeStrategyIdentifier(s.runtime);
}

std::string HeuristicEnumerator(Heuristic h) {
    static const char* const kNames[] = {"Balance", "Power", "Cutoff", "Maximum"};
    return std::string("aether::rt::MisHeuristic::") + kNames[static_cast<size_t>(h)];
}

std::string CppPrinter::Declare(const Variable& v) {
    std::string cpp = CppName(v.name);
    while (Visible(cpp)) {
        cpp = CppName(v.name) + "_" + std::to_string(temporaries_++);
    }
    scopes_.back().locals[&v] = cpp;
    scopes_.back().names.push_back(cpp);
    return cpp;
}

std::string CppPrinter::Temporary(const std::string& prefix) {
    std::string cpp;
    do {
        cpp = prefix + std::to_string(temporaries_++);
    } while (Visible(cpp));
    scopes_.back().names.push_back(cpp);
    return cpp;
}

bool CppPrinter::Visible(const std::string& cpp) const {
    return std::any_of(scopes_.begin(), scopes_.end(), [&](const Scope& scope) {
        return std::find(scope.names.begin(), scope.names.end(), cpp) != scope.names.end();
    });
}

const std::string& CppPrinter::NameOf(const Variable& v) const {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
        if (const auto found = it->locals.find(&v); found != it->locals.end()) {
            return found->second;
        }
    }
    static const std::string kUnknown = "/* undeclared */";
    return kUnknown;
}

std::string CppPrinter::TypeName(const Type& t) const {
    switch (t.kind) {
    case TypeKind::Void:
        return "void";
    case TypeKind::Bool:
        return "bool";
    case TypeKind::Int:
        return "int64_t";
    case TypeKind::Float:
        return "float";
    case TypeKind::Vec2:
        return "aether::rt::Vec2f";
    case TypeKind::Rgb:
        return "aether::rt::Rgb";
    case TypeKind::Vertex:
        return "aether::rt::Vertex";
    case TypeKind::Path:
        return "aether::rt::Path";
    case TypeKind::PathArray:
        return "aether::rt::PathArray";
    case TypeKind::Candidate:
        return "aether::rt::Combination";
    case TypeKind::Tuple: {
        std::string s = "std::tuple<";
        for (size_t i = 0; i < t.elements.size(); ++i) {
            s += (i ? ", " : "") + TypeName(t.elements[i]);
        }
        return s + ">";
    }
    }
    return "void";
}

namespace {

// Text as a C++ string literal (a file name may hold quotes or backslashes).
std::string StringLiteral(const std::string& text) {
    std::string literal = "\"";
    for (const char c : text) {
        if (c == '"' || c == '\\') {
            literal += '\\';
        }
        literal += c == '\n' ? ' ' : c;
    }
    return literal + "\"";
}

} // namespace

std::string CppPrinter::Expression(const Expr& e) {
    const auto operand = [&](size_t i) { return Expression(*e.operands[i]); };
    const auto list = [&](size_t from) {
        std::string s;
        for (size_t i = from; i < e.operands.size(); ++i) {
            s += (i > from ? ", " : "") + operand(i);
        }
        return s;
    };
    switch (e.kind) {
    case ExprKind::IntLiteral:
        return "int64_t{" + std::to_string(e.integer) + "}";
    case ExprKind::FloatLiteral:
        return FloatSpelling(e.spelling);
    case ExprKind::BoolLiteral:
        return e.integer ? "true" : "false";
    case ExprKind::Local:
        return NameOf(*e.variable);
    case ExprKind::Parameter:
        return "params." + CppName(integrator_.parameters[static_cast<size_t>(e.integer)].name);
    case ExprKind::Unary:
        return std::string(Spelling(e.unaryOp)) + "(" + operand(0) + ")";
    case ExprKind::Binary:
        return "(" + operand(0) + " " + Spelling(e.binaryOp) + " " + operand(1) + ")";
    case ExprKind::Select:
        return "(" + operand(0) + " ? " + operand(1) + " : " + operand(2) + ")";
    case ExprKind::Builtin: {
        const language::Builtin& b = language::BuiltinInfo(e.builtin);
        if (b.kind == language::BuiltinKind::Constant) {
            return std::string(b.cpp);
        }
        // rgb(r, g, b) constructs from three floats; everything else is a call.
        if (e.builtin == language::BuiltinId::Rgb && e.operands.size() == 3) {
            return std::string(b.cpp) + "{" + list(0) + "}";
        }
        return std::string(b.cpp) + "(" + list(0) + ")";
    }
    case ExprKind::Call:
        return CppName(integrator_.functions[static_cast<size_t>(e.integer)].name)
               + "(params, context" + (e.operands.empty() ? "" : ", ") + list(0) + ")";
    case ExprKind::NewPath:
        return "aether::rt::Path(context)";
    case ExprKind::PathSize:
        return operand(0) + ".Size()";
    case ExprKind::PathBack:
        return operand(0) + ".Back()";
    case ExprKind::PathSlice:
        return operand(0) + ".Slice(" + operand(1) + ", " + operand(2) + ")";
    case ExprKind::PathSliceView:
        return operand(0) + ".SliceView(" + operand(1) + ", " + operand(2) + ")";
    case ExprKind::PathConcat:
        return operand(0) + ".Concat(" + operand(1) + ", " + StringLiteral(e.spelling) + ")";
    case ExprKind::PathReverse:
        return operand(0) + ".Reverse(" + StringLiteral(e.spelling) + ")";
    case ExprKind::PathPdf:
        return operand(0) + ".Pdf()";
    case ExprKind::PathIntegrand:
        return "(" + operand(0) + ").Integrand()";
    case ExprKind::PathProject:
        return "(" + operand(0) + ").FilmPosition()";
    case ExprKind::PathContribution:
        return "(" + operand(0) + ").Contribution()";
    case ExprKind::CandidatePath:
        return "(*" + operand(0) + ".path)";
    case ExprKind::CandidateWeight:
        return operand(0) + ".Weight()";
    case ExprKind::WeightedContribution:
        return operand(0) + ".Weighted((" + operand(1) + ").Contribution())";
    case ExprKind::MakeTuple:
        return "std::make_tuple(" + list(0) + ")";
    case ExprKind::TupleElement:
        return "std::get<" + std::to_string(e.integer) + ">(" + operand(0) + ")";
    case ExprKind::EmptyArray:
        return "aether::rt::PathArray()";
    case ExprKind::ArraySize:
        return operand(0) + ".Size()";
    case ExprKind::ArrayElement:
        return operand(0) + "[" + operand(1) + "]";
    }
    return "/* ? */";
}

namespace {

// The statement's source position as a C++ string literal, for the runtime's errors.
std::string Where(const Stmt& s) {
    return StringLiteral(s.location.file + ":" + std::to_string(s.location.line) + ":"
                         + std::to_string(s.location.column));
}

} // namespace

void CppPrinter::Statements(const Body& body, int indent) {
    Push();
    for (const StmtPtr& s : body) {
        Statement(*s, indent);
    }
    Pop();
}

void CppPrinter::Statement(const Stmt& s, int indent) {
    const std::string pad = Indent(indent);
    const auto operand = [&](size_t i) { return Expression(*s.operands[i]); };
    switch (s.kind) {
    case StmtKind::Declare: {
        const std::string value = operand(0);
        out_ << pad << (s.variable->isMutable ? "auto " : "const auto ") << Declare(*s.variable)
             << " = " << value << ";\n";
        return;
    }
    case StmtKind::Assign:
        out_ << pad << NameOf(*s.variable) << " " << Spelling(s.assignOp) << " " << operand(0)
             << ";\n";
        return;
    case StmtKind::If:
        out_ << pad << "if (" << operand(0) << ") {\n";
        Statements(s.body, indent + 1);
        out_ << pad << "}";
        if (!s.otherwise.empty()) {
            out_ << " else {\n";
            Statements(s.otherwise, indent + 1);
            out_ << pad << "}";
        }
        out_ << "\n";
        return;
    case StmtKind::While:
        // A loop the program never leaves still stops a render that was interrupted.
        out_ << pad << "while (" << operand(0) << ") {\n";
        if (s.checksInterrupt) {
            out_ << pad << "    context.CheckInterrupt();\n";
        }
        Statements(s.body, indent + 1);
        out_ << pad << "}\n";
        return;
    case StmtKind::ForRange: {
        // The bounds are evaluated once, before the first iteration.
        const std::string begin = operand(0), last = operand(1);
        Push();
        const std::string end = Temporary("end");
        const std::string var = Declare(*s.variable);
        // A range as long as the program likes stops on Ctrl-C, as a while loop does.
        out_ << pad << "for (int64_t " << var << " = " << begin << ", " << end << " = " << last
             << "; " << var << " < " << end << "; ++" << var << ") {\n";
        if (s.checksInterrupt) {
            out_ << pad << "    context.CheckInterrupt();\n";
        }
        Statements(s.body, indent + 1);
        Pop();
        out_ << pad << "}\n";
        return;
    }
    case StmtKind::ForEach: {
        const std::string array = operand(0);
        Push();
        const std::string pointer = Temporary("element");
        const std::string var = Declare(*s.variable);
        out_ << pad << "for (const aether::rt::Path* const " << pointer << " : " << array << ") {\n"
             << pad << "    const aether::rt::Path& " << var << " = *" << pointer << ";\n";
        Statements(s.body, indent + 1);
        Pop();
        out_ << pad << "}\n";
        return;
    }
    case StmtKind::Combine:
        Combine(s, indent);
        return;
    case StmtKind::Return:
        out_ << pad << "return" << (s.operands.empty() ? "" : " " + operand(0)) << ";\n";
        return;
    case StmtKind::Break:
        out_ << pad << "break;\n";
        return;
    case StmtKind::Continue:
        out_ << pad << "continue;\n";
        return;
    case StmtKind::Evaluate:
        out_ << pad << operand(0) << ";\n";
        return;
    case StmtKind::Append: {
        out_ << pad << NameOf(*s.variable) << ".Append(" << StrategyEnumerator(s.strategy);
        for (size_t i = 0; i < s.operands.size(); ++i) {
            out_ << ", " << operand(i);
        }
        // The runtime's strategies take at most a pixel (x, y) as arguments.
        for (size_t i = s.operands.size(); i < 2; ++i) {
            out_ << ", 0";
        }
        out_ << ", " << Where(s) << ");\n";
        return;
    }
    case StmtKind::Sample:
        out_ << pad << NameOf(*s.variable) << ".Sample();\n";
        return;
    case StmtKind::ArrayAppend:
        out_ << pad << NameOf(*s.variable) << ".Append(" << operand(0) << ", " << Where(s)
             << ");\n";
        return;
    case StmtKind::Record:
        out_ << pad << "context.Record(" << operand(0) << ", " << operand(1) << ");\n";
        return;
    case StmtKind::Block:
        out_ << pad << "{\n";
        Statements(s.body, indent + 1);
        out_ << pad << "}\n";
        return;
    }
}

std::string CppPrinter::Prototype(const Function& f, size_t index, bool named) {
    std::string s = "static " + TypeName(f.result) + " "
                    + (index == integrator_.entry ? "Pixel" : CppName(f.name))
                    + "([[maybe_unused]] const Parameters& params, [[maybe_unused]] const "
                      "aether::rt::PathContext& context";
    for (const Variable* p : f.parameters) {
        const std::string t = TypeName(p->type);
        const bool reference = p->type.Is(TypeKind::Path) || p->type.Is(TypeKind::PathArray)
                               || p->type.Is(TypeKind::Tuple);
        s += ", " + (reference ? "const " + t + "&" : t);
        if (named) {
            s += " " + Declare(*p);
        }
    }
    return s + ")";
}

std::string CppPrinter::FunctionDefinition(const lower::ir::Function& f, size_t index) {
    function_ = &f;
    Push();
    out_.str("");
    out_ << Prototype(f, index, true) << " {\n";
    Statements(f.body, 1);
    Pop();
    out_ << "}\n";
    return out_.str();
}

} // namespace aether::codegen
