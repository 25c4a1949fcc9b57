#include "frontend/ast_dump.h"

#include "frontend/ast_visitor.h"

#include <ostream>

namespace aether::frontend {

namespace {

// A node's position as it appears in the dump: <line:column>.
struct Position {
    LineColumn at;
};

std::ostream& operator<<(std::ostream& out, Position p) {
    return out << '<' << p.at.line << ':' << p.at.column << '>';
}

class Dumper : public TypeVisitor<Dumper>,
               public ExprVisitor<Dumper>,
               public StmtVisitor<Dumper>,
               public ItemVisitor<Dumper> {
public:
    Dumper(const SourceFile& file, std::ostream& out) : file_(file), out_(out) {}

    using ExprVisitor::Visit;
    using ItemVisitor::Visit;
    using StmtVisitor::Visit;
    using TypeVisitor::Visit;

    void DumpModule(const Module& module) {
        Line() << "Module " << file_.Name() << '\n';
        Indented([&] {
            for (const Import& import : module.imports) {
                Line() << "Import ";
                for (size_t i = 0; i < import.path.size(); ++i) {
                    out_ << (i ? "." : "") << import.path[i].name;
                }
                if (import.alias) {
                    out_ << " as " << import.alias->name;
                }
                out_ << ' ' << At(import.range) << '\n';
            }
            for (const ItemPtr& item : module.items) {
                Visit(*item);
            }
        });
    }

    // ---- types
    void VisitNamed(const NamedType& t) { Line() << "NamedType " << t.name.name << '\n'; }
    void VisitArray(const ArrayType& t) {
        Line() << "ArrayType";
        if (t.size) {
            out_ << " size=" << *t.size;
        }
        out_ << '\n';
        Indented([&] { Visit(*t.element); });
    }
    void VisitTuple(const TupleType& t) {
        Line() << "TupleType\n";
        Indented([&] {
            for (const TypePtr& e : t.elements) {
                Visit(*e);
            }
        });
    }
    void VisitCallable(const CallableType& t) {
        Line() << "CallableType " << (t.isStrategy ? "strategy" : "fn") << '\n';
        Indented([&] {
            for (const TypePtr& p : t.parameters) {
                Visit(*p);
            }
            Line() << "Result\n";
            Indented([&] { Visit(*t.result); });
        });
    }

    // ---- expressions
    void VisitIntLiteral(const IntLiteralExpr& e) { Node(e) << ' ' << e.value << '\n'; }
    void VisitFloatLiteral(const FloatLiteralExpr& e) { Node(e) << ' ' << e.spelling << '\n'; }
    void VisitStringLiteral(const StringLiteralExpr& e) {
        Node(e) << " \"";
        for (const char c : e.value) {
            out_ << (c == '\n' ? "\\n" : c == '\t' ? "\\t" : c == '"' ? "\\\"" : std::string(1, c));
        }
        out_ << "\"\n";
    }
    void VisitBoolLiteral(const BoolLiteralExpr& e) {
        Node(e) << (e.value ? " true" : " false") << '\n';
    }
    void VisitName(const NameExpr& e) { Node(e) << ' ' << e.name << '\n'; }
    void VisitUnary(const UnaryExpr& e) {
        Node(e) << ' ' << Spelling(e.op) << '\n';
        Indented([&] { Visit(*e.operand); });
    }
    void VisitBinary(const BinaryExpr& e) {
        Node(e) << ' ' << Spelling(e.op) << '\n';
        Indented([&] {
            Visit(*e.lhs);
            Visit(*e.rhs);
        });
    }
    void VisitConstant(const ConstantExpr& e) {
        Node(e) << '\n';
        Indented([&] { Visit(*e.operand); });
    }
    void VisitCall(const CallExpr& e) {
        Node(e);
        for (size_t i = 0; i < e.genericArgs.size(); ++i) {
            out_ << (i ? ", " : " <") << e.genericArgs[i].name;
        }
        out_ << (e.genericArgs.empty() ? "" : ">") << '\n';
        Indented([&] {
            Visit(*e.callee);
            DumpArguments(e.arguments);
        });
    }
    void VisitMember(const MemberExpr& e) {
        Node(e) << " ." << e.member.name << '\n';
        Indented([&] { Visit(*e.base); });
    }
    void VisitIndex(const IndexExpr& e) {
        Node(e) << '\n';
        Indented([&] {
            Visit(*e.base);
            Visit(*e.index);
        });
    }
    void VisitTuple(const TupleExpr& e) { DumpElements(e, e.elements); }
    void VisitArray(const ArrayExpr& e) { DumpElements(e, e.elements); }
    void VisitIf(const IfExpr& e) {
        Node(e) << '\n';
        Indented([&] {
            Visit(*e.condition);
            DumpBlock("Then", *e.thenBlock);
            DumpBlock("Else", *e.elseBlock);
        });
    }

    // ---- statements
    void VisitLet(const LetStmt& s) {
        Node(s) << ' ';
        DumpBinding(s.binding);
        out_ << '\n';
        Indented([&] {
            if (s.type) {
                Visit(*s.type);
            }
            Visit(*s.value);
        });
    }
    void VisitVar(const VarStmt& s) {
        Node(s) << ' ' << s.name.name << '\n';
        Indented([&] {
            if (s.type) {
                Visit(*s.type);
            }
            Visit(*s.value);
        });
    }
    void VisitAssign(const AssignStmt& s) {
        Node(s) << ' ' << Spelling(s.op) << '\n';
        Indented([&] {
            Visit(*s.target);
            Visit(*s.value);
        });
    }
    void VisitIf(const IfStmt& s) {
        Node(s) << '\n';
        Indented([&] {
            Visit(*s.condition);
            DumpBlock("Then", *s.thenBlock);
            if (s.elseBranch) {
                Line() << "Else\n";
                Indented([&] { Visit(*s.elseBranch); });
            }
        });
    }
    void VisitWhile(const WhileStmt& s) {
        Node(s) << '\n';
        Indented([&] {
            Visit(*s.condition);
            DumpBlock("Body", *s.body);
        });
    }
    void VisitFor(const ForStmt& s) {
        Node(s) << ' ' << s.variable.name << (s.end ? " range" : " each") << '\n';
        Indented([&] {
            Visit(*s.begin);
            if (s.end) {
                Visit(*s.end);
            }
            DumpBlock("Body", *s.body);
        });
    }
    void VisitReturn(const ReturnStmt& s) {
        Node(s) << '\n';
        if (s.value) {
            Indented([&] { Visit(*s.value); });
        }
    }
    void VisitBreak(const BreakStmt& s) { Node(s) << '\n'; }
    void VisitContinue(const ContinueStmt& s) { Node(s) << '\n'; }
    void VisitExpr(const ExprStmt& s) {
        Node(s) << '\n';
        Indented([&] { Visit(*s.expr); });
    }
    void VisitBlock(const BlockStmt& s) { DumpBlock("BlockStmt", *s.block); }

    // ---- items
    void VisitConst(const ConstItem& i) {
        ItemHeader(i);
        Indented([&] {
            if (i.type) {
                Visit(*i.type);
            }
            Visit(*i.value);
        });
    }
    void VisitStruct(const StructItem& i) {
        ItemHeader(i);
        Indented([&] {
            for (const Field& f : i.fields) {
                DumpDoc(f.doc);
                Line() << "Field " << f.name.name << ' ' << At(f.name.range) << '\n';
                Indented([&] { Visit(*f.type); });
            }
        });
    }
    void VisitFunction(const FunctionItem& i) {
        ItemHeader(i);
        Indented([&] {
            DumpSignature(i.signature);
            DumpBlock("Body", *i.body);
        });
    }
    void VisitStrategy(const StrategyItem& i) {
        ItemHeader(i);
        Indented([&] {
            DumpSignature(i.signature);
            DumpBlock("Body", *i.body);
            if (i.inverseBody) {
                Line() << "Inverse\n";
                Indented([&] {
                    DumpParameter(*i.inverseParameter);
                    DumpBlock("Body", *i.inverseBody);
                });
            }
        });
    }
    void VisitIntegrator(const IntegratorItem& i) {
        ItemHeader(i);
        Indented([&] {
            for (const Parameter& p : i.parameters) {
                DumpParameter(p);
            }
            for (const auto& f : i.functions) {
                Visit(*f);
            }
        });
    }
    void VisitMutation(const MutationItem& i) {
        ItemHeader(i);
        Indented([&] {
            DumpSignature(i.signature);
            DumpBlock("Body", *i.body);
        });
    }
    void VisitExtern(const ExternItem& i) {
        ItemHeader(i);
        Indented([&] { DumpSignature(i.signature); });
    }

private:
    template <typename F>
    void Indented(F body) {
        ++indent_;
        body();
        --indent_;
    }
    std::ostream& Line() {
        for (int i = 0; i < indent_; ++i) {
            out_ << "  ";
        }
        return out_;
    }
    Position At(SourceRange range) const { return {file_.Position(range.begin.offset)}; }
    template <typename N>
    std::ostream& Node(const N& n) {
        return Line() << Name(n.kind) << ' ' << At(n.range);
    }
    void DumpDoc(const std::string& doc) {
        if (!doc.empty()) {
            Line() << "Doc \"";
            for (const char c : doc) {
                out_ << (c == '\n' ? "\\n" : std::string(1, c));
            }
            out_ << "\"\n";
        }
    }
    void ItemHeader(const Item& i) {
        Node(i) << ' ' << i.name.name << '\n';
        Indented([&] {
            DumpDoc(i.doc);
            for (const Attribute& a : i.attributes) {
                Line() << "Attribute " << a.name.name << ' ' << At(a.range) << '\n';
                Indented([&] { DumpArguments(a.arguments); });
            }
        });
    }
    void DumpParameter(const Parameter& p) {
        Line() << "Parameter " << p.name.name << ' ' << At(p.range) << '\n';
        Indented([&] {
            Visit(*p.type);
            if (p.defaultValue) {
                Line() << "Default\n";
                Indented([&] { Visit(*p.defaultValue); });
            }
        });
    }
    void DumpSignature(const Signature& s) {
        for (const Parameter& p : s.parameters) {
            DumpParameter(p);
        }
        if (s.result) {
            Line() << "Result\n";
            Indented([&] { Visit(*s.result); });
        }
    }
    void DumpArguments(const std::vector<Argument>& arguments) {
        for (const Argument& a : arguments) {
            if (a.name) {
                Line() << "NamedArgument " << a.name->name << '\n';
                Indented([&] { Visit(*a.value); });
            } else {
                Visit(*a.value);
            }
        }
    }
    template <typename N>
    void DumpElements(const N& n, const std::vector<ExprPtr>& elements) {
        Node(n) << '\n';
        Indented([&] {
            for (const ExprPtr& e : elements) {
                Visit(*e);
            }
        });
    }
    void DumpBinding(const Binding& b) {
        if (b.name) {
            out_ << b.name->name;
            return;
        }
        out_ << '(';
        for (size_t i = 0; i < b.elements.size(); ++i) {
            out_ << (i ? ", " : "");
            DumpBinding(b.elements[i]);
        }
        out_ << ')';
    }
    void DumpBlock(const char* label, const Block& block) {
        Line() << label << ' ' << At(block.range) << '\n';
        Indented([&] {
            for (const StmtPtr& s : block.statements) {
                Visit(*s);
            }
            if (block.tail) {
                Line() << "Tail\n";
                Indented([&] { Visit(*block.tail); });
            }
        });
    }

    const SourceFile& file_;
    std::ostream& out_;
    int indent_ = 0;
};

} // namespace

void DumpAst(const Module& module, const SourceFile& file, std::ostream& out) {
    Dumper(file, out).DumpModule(module);
}

} // namespace aether::frontend
