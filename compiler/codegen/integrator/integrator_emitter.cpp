#include "codegen/integrator/integrator_emitter.h"

#include "codegen/integrator/cpp_names.h"
#include "codegen/integrator/path_form.h"
#include "codegen/integrator/runtime_strategies.h"

#include <algorithm>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <utility>
#include <vector>

namespace aether::codegen {

namespace {

using namespace frontend;

// Thrown at the first construct the back end does not translate; reported once, at its source.
struct Unsupported {
    SourceRange range;
    std::string message;
};

// A local path's form (path_form.h) and what it depends on.
struct TrackedForm {
    PathForm form;
    std::set<std::string> roots;   // locals whose assignment invalidates it
    std::set<std::string> indices; // locals whose every change (an append, too) invalidates it
};

// combine's candidates with known forms get a copy of the loop body each, with weights that
// evaluate only the slots where they can differ; beyond this many, the run-time comparison
// keeps the code small.
constexpr size_t kMaxUnrolledCandidates = 8;

struct Scope {
    std::map<std::string, std::string> names; // the language's name -> the C++ one
    std::map<std::string, TrackedForm> forms; // the language's name -> the path's form
};

class Emitter {
public:
    Emitter(const sema::Program& program, const sema::LoadedModule& module,
            const IntegratorItem& integrator)
        : program_(program), module_(module), integrator_(integrator) {}

    std::string Emit();

private:
    // ------------------------------------------------------------------ names and scopes
    // Declares a local in the innermost scope and returns its C++ name: one that is already
    // visible (a name that shadows an outer one) gets a suffix, since `auto x = x.f();` in
    // C++ would read the x it declares.
    std::string Declare(const std::string& name) {
        std::string cpp = CppName(name);
        while (Visible(cpp)) {
            cpp = CppName(name) + "_" + std::to_string(temporaries_++);
        }
        scopes_.back().names[name] = cpp;
        return cpp;
    }
    // A C++ name of the back end's own (`candidate3`) in the innermost scope: never one a
    // visible local has, and kept from the locals declared after it (under a key no name in
    // the language can spell).
    std::string Temporary(const std::string& prefix) {
        std::string cpp;
        do {
            cpp = prefix + std::to_string(temporaries_++);
        } while (Visible(cpp));
        scopes_.back().names["$" + cpp] = cpp;
        return cpp;
    }
    bool Visible(const std::string& cpp) const {
        return std::any_of(scopes_.begin(), scopes_.end(), [&](const Scope& scope) {
            return std::any_of(scope.names.begin(), scope.names.end(),
                               [&](const auto& entry) { return entry.second == cpp; });
        });
    }
    // The C++ name of a visible local, null when the name is not one.
    const std::string* LocalName(const std::string& name) const {
        for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
            if (const auto found = it->names.find(name); found != it->names.end()) {
                return &found->second;
            }
        }
        return nullptr;
    }
    bool IsLocal(const std::string& name) const { return LocalName(name) != nullptr; }
    bool IsParameter(const std::string& name) const {
        for (const Parameter& p : integrator_.parameters) {
            if (p.name.name == name) {
                return true;
            }
        }
        return false;
    }
    // The runtime strategy an `extern strategy` of the program names, none when the name is
    // not one; an error when it is extern but not the runtime's.
    std::optional<RuntimeStrategy> StrategyNamed(const NameExpr& name) const;
    const FunctionItem* FunctionNamed(const std::string& name) const;

    // ------------------------------------------------------------------ expressions
    std::string Expression(const Expr& e);
    std::string Call(const CallExpr& call);
    std::string MethodCall(const MemberExpr& member, const CallExpr& call);
    std::string IfExpression(const IfExpr& e);
    std::optional<std::string> IntegrandOf(const Expr& e);
    std::optional<std::string> Contribution(const Expr& numerator, const Expr& denominator);
    std::optional<std::string> SliceView(const Expr& e, std::span<const StmtPtr> scope);
    std::string PathOperand(const Expr& e);
    std::string Block(const frontend::Block& block, int indent);

    // ------------------------------------------------------------------ statements
    void Statement(const Stmt& s, int indent, std::ostringstream& out);
    void Body(const frontend::Block& block, int indent, std::ostringstream& out);
    void Var(const VarStmt& var, std::span<const StmtPtr> rest, int indent,
             std::ostringstream& out);
    void For(const ForStmt& s, int indent, std::ostringstream& out);
    void Combine(const ForStmt& s, const CallExpr& call, const std::string& heuristic, int indent,
                 std::ostringstream& out);
    void StaticCombine(const ForStmt& s, const std::string& heuristic,
                       const std::vector<std::string>& candidates, const CandidatePairing& pairing,
                       int indent, std::ostringstream& out);

    // ------------------------------------------------------------------ path forms
    bool PureIndex(const Expr& e, std::set<std::string>& names);
    std::optional<SlotIndex> IndexOf(const Expr& e, std::set<std::string>& names);
    std::optional<TrackedForm> FormOf(const Expr& e);
    const TrackedForm* FormNamed(const std::string& name) const;
    // The innermost scope that declares the name, null when none does.
    const Scope* DeclaringScope(const std::string& name) const;
    Scope* DeclaringScope(const std::string& name) {
        return const_cast<Scope*>(std::as_const(*this).DeclaringScope(name));
    }
    // Forgets the forms a statement may change (before a loop, too: its body repeats).
    void ForgetForms(const Stmt& s);
    // What a statement other than a declaration does to the forms.
    void TrackForms(const Stmt& s);
    void DeclareForm(const std::string& name, std::optional<TrackedForm> form);

    std::string Function(const FunctionItem& f, bool isPixel);
    std::string TypeName(const TypeRef* type, SourceRange where) const;
    double DefaultValue(const Parameter& p) const;

    static std::string Indent(int n) { return std::string(4 * static_cast<size_t>(n), ' '); }

    const sema::Program& program_;
    const sema::LoadedModule& module_;
    const IntegratorItem& integrator_;
    std::vector<Scope> scopes_;
    int temporaries_ = 0;
};

std::optional<RuntimeStrategy> Emitter::StrategyNamed(const NameExpr& name) const {
    if (IsLocal(name.name) || IsParameter(name.name)) {
        return std::nullopt;
    }
    for (const auto& m : program_.modules) {
        for (const ItemPtr& item : m->ast.items) {
            const auto* ext = item->As<ExternItem>();
            if (!ext || !ext->isStrategy || ext->name.name != name.name) {
                continue;
            }
            if (const std::optional<RuntimeStrategy> s = FindRuntimeStrategy(name.name)) {
                return s;
            }
            throw Unsupported{name.range, "extern strategy '" + name.name
                                              + "' has no implementation in the runtime"};
        }
    }
    return std::nullopt;
}

const FunctionItem* Emitter::FunctionNamed(const std::string& name) const {
    for (const auto& f : integrator_.functions) {
        if (f->name.name == name) {
            return f.get();
        }
    }
    for (const ItemPtr& item : module_.ast.items) {
        if (const auto* f = item->As<FunctionItem>(); f && f->name.name == name) {
            return f;
        }
    }
    return nullptr;
}

std::string Emitter::Expression(const Expr& e) {
    switch (e.kind) {
    case ExprKind::IntLiteral:
        return "int64_t{" + std::to_string(e.As<IntLiteralExpr>()->value) + "}";
    case ExprKind::FloatLiteral:
        return FloatSpelling(e.As<FloatLiteralExpr>()->spelling);
    case ExprKind::BoolLiteral:
        return e.As<BoolLiteralExpr>()->value ? "true" : "false";
    case ExprKind::Name: {
        const auto& name = *e.As<NameExpr>();
        if (const std::string* local = LocalName(name.name)) {
            return *local;
        }
        if (IsParameter(name.name)) {
            return "params." + CppName(name.name);
        }
        if (name.name == "pi") {
            return "std::numbers::pi_v<float>";
        }
        throw Unsupported{name.range, "'" + name.name + "' cannot be used as a value here"};
    }
    case ExprKind::Unary: {
        const auto& u = *e.As<UnaryExpr>();
        return std::string(u.op == UnaryOp::Not ? "!" : "-") + "(" + Expression(*u.operand) + ")";
    }
    case ExprKind::Binary: {
        const auto& b = *e.As<BinaryExpr>();
        if (b.op == BinaryOp::Div) {
            if (const std::optional<std::string> c = Contribution(*b.lhs, *b.rhs)) {
                return *c;
            }
        }
        return "(" + Expression(*b.lhs) + " " + Spelling(b.op) + " " + Expression(*b.rhs) + ")";
    }
    case ExprKind::Call:
        return Call(*e.As<CallExpr>());
    case ExprKind::Member: {
        const auto& m = *e.As<MemberExpr>();
        if (m.member.name == "weight") {
            return Expression(*m.base) + ".Weight()";
        }
        if (m.member.name == "path") {
            return "(*" + Expression(*m.base) + ".path)";
        }
        throw Unsupported{m.member.range,
                          "member '" + m.member.name + "' is not available in integrators yet"};
    }
    case ExprKind::If:
        return IfExpression(*e.As<IfExpr>());
    default:
        break;
    }
    throw Unsupported{e.range,
                      std::string("this ") + Name(e.kind)
                          + " expression is not translated by the integrator back end yet"};
}

// The path P of `integrand(P)`, spelled as C++.
std::optional<std::string> Emitter::IntegrandOf(const Expr& e) {
    const auto* call = e.As<CallExpr>();
    const auto* callee = call ? call->callee->As<NameExpr>() : nullptr;
    if (!callee || callee->name != "integrand" || call->arguments.size() != 1) {
        return std::nullopt;
    }
    return PathOperand(*call->arguments[0].value);
}

// A path read within one expression: a slice of a local path there is a view, since nothing
// in an expression assigns to the local.
std::string Emitter::PathOperand(const Expr& e) {
    if (const std::optional<std::string> view = SliceView(e, {})) {
        return *view;
    }
    return Expression(e);
}

// integrand(P) / P.pdf(), also as a factor of a product (w * integrand(P) / P.pdf()): the
// path's contribution, which the runtime forms from its memoized throughput instead of
// multiplying the density in and dividing it out again.
std::optional<std::string> Emitter::Contribution(const Expr& numerator, const Expr& denominator) {
    const auto* pdf = denominator.As<CallExpr>();
    const auto* member = pdf ? pdf->callee->As<MemberExpr>() : nullptr;
    if (!member || member->member.name != "pdf" || !pdf->arguments.empty()) {
        return std::nullopt;
    }
    const std::string path = PathOperand(*member->base);
    if (IntegrandOf(numerator) == path) {
        return "(" + path + ").Contribution()";
    }
    const auto* product = numerator.As<BinaryExpr>();
    if (!product || product->op != BinaryOp::Mul) {
        return std::nullopt;
    }
    // A candidate's weight times its contribution: the weight is computed only where the
    // contribution is not 0.
    const auto weighted = [&](const Expr& factor) -> std::optional<std::string> {
        const auto* m = factor.As<MemberExpr>();
        if (!m || m->member.name != "weight") {
            return std::nullopt;
        }
        return Expression(*m->base) + ".Weighted((" + path + ").Contribution())";
    };
    if (IntegrandOf(*product->rhs) == path) {
        if (std::optional<std::string> w = weighted(*product->lhs)) {
            return w;
        }
        return "(" + Expression(*product->lhs) + " * (" + path + ").Contribution())";
    }
    if (IntegrandOf(*product->lhs) == path) {
        if (std::optional<std::string> w = weighted(*product->rhs)) {
            return w;
        }
        return "((" + path + ").Contribution() * " + Expression(*product->rhs) + ")";
    }
    return std::nullopt;
}

std::string Emitter::IfExpression(const IfExpr& e) {
    if (!e.thenBlock->statements.empty() || !e.elseBlock || !e.elseBlock->statements.empty()
        || !e.thenBlock->tail || !e.elseBlock->tail) {
        throw Unsupported{e.range, "an if-expression with statements in its branches is not "
                                   "translated by the integrator back end yet"};
    }
    return "(" + Expression(*e.condition) + " ? " + Expression(*e.thenBlock->tail) + " : "
           + Expression(*e.elseBlock->tail) + ")";
}

std::string Emitter::Call(const CallExpr& call) {
    std::vector<std::string> args;
    for (const Argument& a : call.arguments) {
        if (a.name) {
            throw Unsupported{a.name->range,
                              "named arguments are not translated in integrators yet"};
        }
    }
    if (const auto* member = call.callee->As<MemberExpr>()) {
        return MethodCall(*member, call);
    }
    const auto* callee = call.callee->As<NameExpr>();
    if (!callee) {
        throw Unsupported{call.range, "only named functions can be called in integrators"};
    }
    const std::string& name = callee->name;
    for (const Argument& a : call.arguments) {
        args.push_back(Expression(*a.value));
    }
    const auto joined = [&] {
        std::string s;
        for (size_t i = 0; i < args.size(); ++i) {
            s += (i ? ", " : "") + args[i];
        }
        return s;
    };
    if (const FunctionItem* f = FunctionNamed(name)) {
        return CppName(f->name.name) + "(params, context" + (args.empty() ? "" : ", ") + joined()
               + ")";
    }
    if (name == "Path" && args.empty()) {
        return "aether::rt::Path(context)";
    }
    if (name == "rgb") {
        if (args.size() == 1) {
            return "aether::rt::Rgb(static_cast<float>(" + args[0] + "))";
        }
        return "aether::rt::Rgb{static_cast<float>(" + args[0] + "), static_cast<float>(" + args[1]
               + "), static_cast<float>(" + args[2] + ")}";
    }
    if (name == "integrand" && args.size() == 1) {
        return "(" + args[0] + ").Integrand()";
    }
    if (name == "float" && args.size() == 1) {
        return "static_cast<float>(" + args[0] + ")";
    }
    if (name == "int" && args.size() == 1) {
        return "static_cast<int64_t>(" + args[0] + ")";
    }
    static const std::set<std::string> kMath = {"sqrt", "exp", "log", "sin", "cos",
                                                "tan",  "abs", "min", "max", "pow"};
    if (kMath.count(name)) {
        return "std::" + name + "(" + joined() + ")";
    }
    throw Unsupported{callee->range,
                      "'" + name + "' is not translated by the integrator back end yet"};
}

std::string Emitter::MethodCall(const MemberExpr& member, const CallExpr& call) {
    const std::string base = Expression(*member.base);
    const std::string& m = member.member.name;
    std::vector<std::string> args;
    // append's first argument is a strategy, not a value.
    for (size_t i = m == "append" ? 1 : 0; i < call.arguments.size(); ++i) {
        args.push_back(Expression(*call.arguments[i].value));
    }
    if (m == "append") {
        const auto* strategy =
            call.arguments.empty() ? nullptr : call.arguments[0].value->As<NameExpr>();
        const std::optional<RuntimeStrategy> s = strategy ? StrategyNamed(*strategy) : std::nullopt;
        if (!s) {
            throw Unsupported{call.range, "append takes a strategy the runtime implements (see "
                                          "stdlib/path/strategies.aeth)"};
        }
        std::string out = base + ".Append(" + RuntimeStrategyEnumerator(*s);
        for (const std::string& a : args) {
            out += ", " + a;
        }
        return out + ")";
    }
    static const std::map<std::string, std::string> kMethods = {
        {"sample", "Sample"}, {"pdf", "Pdf"}, {"size", "Size"}, {"slice", "Slice"}};
    const auto it = kMethods.find(m);
    if (it == kMethods.end()) {
        throw Unsupported{member.member.range,
                          "'" + m + "' is not translated by the integrator back end yet"};
    }
    std::string out = base + "." + it->second + "(";
    for (size_t i = 0; i < args.size(); ++i) {
        out += (i ? ", " : "") + args[i];
    }
    return out + ")";
}

void Emitter::Body(const frontend::Block& block, int indent, std::ostringstream& out) {
    scopes_.emplace_back();
    const std::span<const StmtPtr> statements(block.statements);
    for (size_t i = 0; i < statements.size(); ++i) {
        const Stmt& s = *statements[i];
        if (s.kind == StmtKind::While || s.kind == StmtKind::For) {
            ForgetForms(s);
        }
        if (const auto* var = s.As<VarStmt>()) {
            Var(*var, statements.subspan(i + 1), indent, out);
        } else {
            Statement(s, indent, out);
        }
        TrackForms(s);
    }
    if (block.tail) {
        throw Unsupported{block.tail->range, "a block's value is only allowed in if-expressions"};
    }
    scopes_.pop_back();
}

void Emitter::Statement(const Stmt& s, int indent, std::ostringstream& out) {
    const std::string pad = Indent(indent);
    switch (s.kind) {
    case StmtKind::Let: {
        const auto& let = *s.As<LetStmt>();
        if (!let.binding.name) {
            throw Unsupported{let.range, "tuple bindings are not translated in integrators yet"};
        }
        const std::string value = Expression(*let.value);
        std::optional<TrackedForm> form = FormOf(*let.value);
        out << pad << "const auto " << Declare(let.binding.name->name) << " = " << value << ";\n";
        ForgetForms(s);
        DeclareForm(let.binding.name->name, std::move(form));
        return;
    }
    case StmtKind::Var:
        Var(*s.As<VarStmt>(), {}, indent, out);
        return;
    case StmtKind::Assign: {
        const auto& a = *s.As<AssignStmt>();
        out << pad << Expression(*a.target) << " " << Spelling(a.op) << " " << Expression(*a.value)
            << ";\n";
        return;
    }
    case StmtKind::If: {
        const auto& i = *s.As<IfStmt>();
        out << pad << "if (" << Expression(*i.condition) << ") {\n";
        Body(*i.thenBlock, indent + 1, out);
        out << pad << "}";
        if (i.elseBranch) {
            out << " else {\n";
            Statement(*i.elseBranch, indent + 1, out);
            out << pad << "}";
        }
        out << "\n";
        return;
    }
    case StmtKind::While: {
        const auto& w = *s.As<WhileStmt>();
        out << pad << "while (" << Expression(*w.condition) << ") {\n";
        Body(*w.body, indent + 1, out);
        out << pad << "}\n";
        return;
    }
    case StmtKind::For:
        For(*s.As<ForStmt>(), indent, out);
        return;
    case StmtKind::Return: {
        const auto& r = *s.As<ReturnStmt>();
        out << pad << "return" << (r.value ? " " + Expression(*r.value) : "") << ";\n";
        return;
    }
    case StmtKind::Break:
        out << pad << "break;\n";
        return;
    case StmtKind::Continue:
        out << pad << "continue;\n";
        return;
    case StmtKind::Expr:
        out << pad << Expression(*s.As<ExprStmt>()->expr) << ";\n";
        return;
    case StmtKind::Block:
        out << pad << "{\n";
        Body(*s.As<BlockStmt>()->block, indent + 1, out);
        out << pad << "}\n";
        return;
    }
}

namespace {

// What a loop body may do to a path variable that combine's candidates rely on: assign to it
// (or declare another variable of that name, which later assignments would then mean) or,
// with Mutating, also append to it or sample it (statements, as the two return nothing).
enum class Change { Assigning, Mutating };

bool Changes(const frontend::Block& block, const std::string& name, Change change);

bool Changes(const Stmt& s, const std::string& name, Change change) {
    switch (s.kind) {
    case StmtKind::Let: {
        const std::function<bool(const Binding&)> declares = [&](const Binding& b) {
            return (b.name && b.name->name == name)
                   || std::any_of(b.elements.begin(), b.elements.end(), declares);
        };
        return declares(s.As<LetStmt>()->binding);
    }
    case StmtKind::Var:
        return s.As<VarStmt>()->name.name == name;
    case StmtKind::Assign: {
        // x = ..., x += ..., and assignments to parts of x (x.f = ...).
        const Expr* target = s.As<AssignStmt>()->target.get();
        while (const auto* m = target->As<MemberExpr>()) {
            target = m->base.get();
        }
        const auto* n = target->As<NameExpr>();
        return !n || n->name == name;
    }
    case StmtKind::If: {
        const auto& i = *s.As<IfStmt>();
        return Changes(*i.thenBlock, name, change)
               || (i.elseBranch && Changes(*i.elseBranch, name, change));
    }
    case StmtKind::While:
        return Changes(*s.As<WhileStmt>()->body, name, change);
    case StmtKind::For: {
        const auto& f = *s.As<ForStmt>();
        return f.variable.name == name || Changes(*f.body, name, change);
    }
    case StmtKind::Block:
        return Changes(*s.As<BlockStmt>()->block, name, change);
    case StmtKind::Expr: {
        const auto* call = s.As<ExprStmt>()->expr->As<CallExpr>();
        const auto* member = call ? call->callee->As<MemberExpr>() : nullptr;
        const auto* base = member ? member->base->As<NameExpr>() : nullptr;
        return change == Change::Mutating && base && base->name == name
               && (member->member.name == "append" || member->member.name == "sample");
    }
    case StmtKind::Return:
    case StmtKind::Break:
    case StmtKind::Continue:
        return false;
    }
    return true;
}

bool Changes(std::span<const StmtPtr> statements, const std::string& name, Change change) {
    return std::any_of(statements.begin(), statements.end(),
                       [&](const StmtPtr& s) { return Changes(*s, name, change); });
}

bool Changes(const frontend::Block& block, const std::string& name, Change change) {
    return Changes(std::span<const StmtPtr>(block.statements), name, change);
}

// Whether a statement returns the variable itself (which would then outlive its block).
bool Returns(const Stmt& s, const std::string& name) {
    const auto any = [&](const frontend::Block& b) {
        return std::any_of(b.statements.begin(), b.statements.end(),
                           [&](const StmtPtr& t) { return Returns(*t, name); });
    };
    switch (s.kind) {
    case StmtKind::Return: {
        const auto* value = s.As<ReturnStmt>()->value.get();
        const auto* n = value ? value->As<NameExpr>() : nullptr;
        return n && n->name == name;
    }
    case StmtKind::If: {
        const auto& i = *s.As<IfStmt>();
        return any(*i.thenBlock) || (i.elseBranch && Returns(*i.elseBranch, name));
    }
    case StmtKind::While:
        return any(*s.As<WhileStmt>()->body);
    case StmtKind::For:
        return any(*s.As<ForStmt>()->body);
    case StmtKind::Block:
        return any(*s.As<BlockStmt>()->block);
    default:
        return false;
    }
}

} // namespace

// An index expression whose value stays the same while the locals it reads do: literals,
// locals and parameters, arithmetic, min and max, and the size of a local path.
bool Emitter::PureIndex(const Expr& e, std::set<std::string>& names) {
    switch (e.kind) {
    case ExprKind::IntLiteral:
        return true;
    case ExprKind::Name: {
        const std::string& name = e.As<NameExpr>()->name;
        names.insert(name);
        return IsLocal(name) || IsParameter(name);
    }
    case ExprKind::Unary: {
        const auto& u = *e.As<UnaryExpr>();
        return u.op == UnaryOp::Negate && PureIndex(*u.operand, names);
    }
    case ExprKind::Binary: {
        const auto& b = *e.As<BinaryExpr>();
        return (b.op == BinaryOp::Add || b.op == BinaryOp::Sub || b.op == BinaryOp::Mul)
               && PureIndex(*b.lhs, names) && PureIndex(*b.rhs, names);
    }
    case ExprKind::Call: {
        const auto& call = *e.As<CallExpr>();
        if (const auto* member = call.callee->As<MemberExpr>()) {
            const auto* base = member->base->As<NameExpr>();
            if (!base || member->member.name != "size" || !call.arguments.empty()
                || !IsLocal(base->name)) {
                return false;
            }
            names.insert(base->name);
            return true;
        }
        const auto* callee = call.callee->As<NameExpr>();
        return callee && (callee->name == "min" || callee->name == "max")
               && !FunctionNamed(callee->name)
               && std::all_of(call.arguments.begin(), call.arguments.end(),
                              [&](const Argument& a) { return PureIndex(*a.value, names); });
    }
    default:
        return false;
    }
}

// A pure index as a C++ base and a constant offset (n + 1: n and 1), adding the locals it
// reads to names.
std::optional<SlotIndex> Emitter::IndexOf(const Expr& e, std::set<std::string>& names) {
    if (const auto* literal = e.As<IntLiteralExpr>()) {
        return SlotIndex{"", static_cast<int64_t>(literal->value)};
    }
    if (const auto* b = e.As<BinaryExpr>();
        b && (b->op == BinaryOp::Add || b->op == BinaryOp::Sub)) {
        const auto* rhs = b->rhs->As<IntLiteralExpr>();
        const auto* lhs = b->lhs->As<IntLiteralExpr>();
        if (rhs) {
            std::optional<SlotIndex> i = IndexOf(*b->lhs, names);
            const auto k = static_cast<int64_t>(rhs->value);
            if (i) {
                i->offset += b->op == BinaryOp::Add ? k : -k;
            }
            return i;
        }
        if (lhs && b->op == BinaryOp::Add) {
            std::optional<SlotIndex> i = IndexOf(*b->rhs, names);
            if (i) {
                i->offset += static_cast<int64_t>(lhs->value);
            }
            return i;
        }
    }
    if (!PureIndex(e, names)) {
        return std::nullopt;
    }
    return SlotIndex{Expression(e), 0};
}

// The form of a path expression: Path(), a slice of a local path, or a local path of known
// form; none otherwise.
std::optional<TrackedForm> Emitter::FormOf(const Expr& e) {
    if (const auto* n = e.As<NameExpr>()) {
        const TrackedForm* f = FormNamed(n->name);
        return f ? std::optional<TrackedForm>(*f) : std::nullopt;
    }
    const auto* call = e.As<CallExpr>();
    if (!call) {
        return std::nullopt;
    }
    if (const auto* callee = call->callee->As<NameExpr>()) {
        if (callee->name == "Path" && call->arguments.empty() && !FunctionNamed("Path")) {
            return TrackedForm{};
        }
        return std::nullopt;
    }
    const auto* member = call->callee->As<MemberExpr>();
    const auto* base = member ? member->base->As<NameExpr>() : nullptr;
    if (!base || member->member.name != "slice" || call->arguments.size() != 2
        || !IsLocal(base->name)) {
        return std::nullopt;
    }
    TrackedForm tracked;
    const std::optional<SlotIndex> begin = IndexOf(*call->arguments[0].value, tracked.indices);
    const std::optional<SlotIndex> end = IndexOf(*call->arguments[1].value, tracked.indices);
    if (!begin || !end) {
        return std::nullopt;
    }
    const TrackedForm* path = FormNamed(base->name);
    const std::string root = *LocalName(base->name);
    std::optional<PathForm> sliced =
        SliceForm(path ? path->form : PathForm{root, {}, {}, {}}, root, *begin, *end);
    if (!sliced) {
        return std::nullopt;
    }
    tracked.form = std::move(*sliced);
    if (tracked.form.root.empty()) {
        tracked.indices.clear(); // strategies, known: nothing they depend on
    } else {
        tracked.roots.insert(base->name);
    }
    return tracked;
}

// The form of the visible local of that name, null when it has none.
const TrackedForm* Emitter::FormNamed(const std::string& name) const {
    const Scope* scope = DeclaringScope(name);
    if (!scope) {
        return nullptr;
    }
    const auto f = scope->forms.find(name);
    return f == scope->forms.end() ? nullptr : &f->second;
}

const Scope* Emitter::DeclaringScope(const std::string& name) const {
    for (auto it = scopes_.rbegin(); it != scopes_.rend(); ++it) {
        if (it->names.count(name)) {
            return &*it;
        }
    }
    return nullptr;
}

void Emitter::DeclareForm(const std::string& name, std::optional<TrackedForm> form) {
    if (form) {
        scopes_.back().forms[name] = std::move(*form);
    }
}

void Emitter::ForgetForms(const Stmt& s) {
    for (Scope& scope : scopes_) {
        for (auto it = scope.forms.begin(); it != scope.forms.end();) {
            const TrackedForm& f = it->second;
            const bool stale =
                Changes(s, it->first, Change::Mutating)
                || std::any_of(
                    f.roots.begin(), f.roots.end(),
                    [&](const std::string& r) { return Changes(s, r, Change::Assigning); })
                || std::any_of(f.indices.begin(), f.indices.end(), [&](const std::string& n) {
                       return Changes(s, n, Change::Mutating);
                   });
            it = stale ? scope.forms.erase(it) : std::next(it);
        }
    }
}

void Emitter::TrackForms(const Stmt& s) {
    if (s.kind == StmtKind::Let || s.kind == StmtKind::Var) {
        return; // their own forms are declared with them
    }
    const auto* e = s.As<ExprStmt>();
    const auto* call = e ? e->expr->As<CallExpr>() : nullptr;
    const auto* member = call ? call->callee->As<MemberExpr>() : nullptr;
    const auto* path = member ? member->base->As<NameExpr>() : nullptr;
    // Sampling changes no slot's strategy.
    if (path && member->member.name == "sample" && call->arguments.empty()) {
        return;
    }
    const auto* strategy = path && member->member.name == "append" && !call->arguments.empty()
                               ? call->arguments[0].value->As<NameExpr>()
                               : nullptr;
    const std::optional<RuntimeStrategy> appended =
        strategy ? StrategyNamed(*strategy) : std::nullopt;
    if (!appended) {
        ForgetForms(s);
        return;
    }
    // An append keeps the slots there are; it changes the path's size, which indices read.
    for (Scope& scope : scopes_) {
        std::erase_if(scope.forms, [&](const auto& entry) {
            return entry.first != path->name && entry.second.indices.count(path->name);
        });
    }
    Scope* scope = DeclaringScope(path->name);
    if (!scope) {
        return;
    }
    const auto f = scope->forms.find(path->name);
    if (f == scope->forms.end()) {
        return;
    }
    // An append in a block inside the path's (a branch, which may not run) and one to a full
    // known path (which does nothing) leave a form that no longer describes it.
    if (scope != &scopes_.back()
        || (f->second.form.root.empty() && f->second.form.suffix.size() == kPathCapacity)) {
        scope->forms.erase(f);
    } else {
        f->second.form.suffix.push_back(*appended);
    }
}

// var d = P.slice(i, j) is a view of P's slots where P outlives d and the rest of d's block
// neither assigns P nor returns d: a path tracer's `direct = cam.slice(0, n)`, extended by
// one vertex, then copies no slot.
void Emitter::Var(const VarStmt& var, std::span<const StmtPtr> rest, int indent,
                  std::ostringstream& out) {
    const bool returned = std::any_of(rest.begin(), rest.end(),
                                      [&](const StmtPtr& s) { return Returns(*s, var.name.name); });
    const std::optional<std::string> view = returned ? std::nullopt : SliceView(*var.value, rest);
    const std::string value = view ? *view : Expression(*var.value);
    std::optional<TrackedForm> form = FormOf(*var.value);
    out << Indent(indent) << "auto " << Declare(var.name.name) << " = " << value << ";\n";
    ForgetForms(var);
    DeclareForm(var.name.name, std::move(form));
}

void Emitter::For(const ForStmt& s, int indent, std::ostringstream& out) {
    const std::string pad = Indent(indent);
    if (s.end) {
        // The bounds are evaluated once, before the first iteration (in the enclosing scope).
        const std::string begin = Expression(*s.begin), last = Expression(*s.end);
        scopes_.emplace_back();
        const std::string end = Temporary("end");
        const std::string var = Declare(s.variable.name);
        out << pad << "for (int64_t " << var << " = " << begin << ", " << end << " = " << last
            << "; " << var << " < " << end << "; ++" << var << ") {\n";
        Body(*s.body, indent + 1, out);
        scopes_.pop_back();
        out << pad << "}\n";
        return;
    }
    const auto* call = s.begin->As<CallExpr>();
    const auto* callee = call ? call->callee->As<NameExpr>() : nullptr;
    if (!callee || callee->name != "combine") {
        throw Unsupported{s.begin->range, "for-in loops over combine<...>(...) only, in "
                                          "integrators for now"};
    }
    static const std::map<std::string, std::string> kHeuristics = {
        {"balance", "Balance"}, {"power", "Power"}, {"cutoff", "Cutoff"}, {"maximum", "Maximum"}};
    const std::string h = call->genericArgs.empty() ? "balance" : call->genericArgs[0].name;
    if (!kHeuristics.count(h)) {
        throw Unsupported{call->genericArgs[0].range, "unknown heuristic '" + h + "'"};
    }
    if (call->arguments.empty() || call->arguments.size() > kMaxCombineCandidates) {
        throw Unsupported{call->range, "combine takes 1 to " + std::to_string(kMaxCombineCandidates)
                                           + " candidate paths"};
    }
    Combine(s, *call, "aether::rt::MisHeuristic::" + kHeuristics.at(h), indent, out);
}

namespace {

// Whether a loop body leaves its loop (break or continue outside loops of its own), which
// copies of the body in sequence could not do.
bool LeavesLoop(const frontend::Block& block);

bool LeavesLoop(const Stmt& s) {
    switch (s.kind) {
    case StmtKind::Break:
    case StmtKind::Continue:
        return true;
    case StmtKind::If: {
        const auto& i = *s.As<IfStmt>();
        return LeavesLoop(*i.thenBlock) || (i.elseBranch && LeavesLoop(*i.elseBranch));
    }
    case StmtKind::Block:
        return LeavesLoop(*s.As<BlockStmt>()->block);
    default:
        return false;
    }
}

bool LeavesLoop(const frontend::Block& block) {
    return std::any_of(block.statements.begin(), block.statements.end(),
                       [](const StmtPtr& s) { return LeavesLoop(*s); });
}

// Slot base + offset as C++ (base: a local holding it, empty for none).
std::string SlotExpression(const std::string& base, int64_t offset) {
    if (base.empty()) {
        return "int64_t{" + std::to_string(offset) + "}";
    }
    if (offset == 0) {
        return base;
    }
    return base + (offset > 0 ? " + " : " - ") + std::to_string(offset > 0 ? offset : -offset);
}

} // namespace

void Emitter::Combine(const ForStmt& s, const CallExpr& call, const std::string& heuristic,
                      int indent, std::ostringstream& out) {
    const std::string pad = Indent(indent);
    // The candidates' forms, from the paths as they are before the loop.
    std::vector<PathForm> forms;
    for (const Argument& a : call.arguments) {
        if (std::optional<TrackedForm> f = FormOf(*a.value)) {
            forms.push_back(std::move(f->form));
        }
    }
    const std::optional<CandidatePairing> pairing =
        forms.size() == call.arguments.size() && forms.size() <= kMaxUnrolledCandidates
                && !LeavesLoop(*s.body)
            ? PairCandidates(forms)
            : std::nullopt;
    // The candidates live in named locals for as long as the loop looks at them; a slice of a
    // local path that the loop does not assign to is a view of that path's slots.
    out << pad << "{\n";
    std::vector<std::string> names;
    scopes_.emplace_back(); // the block's: its candidates
    for (const Argument& a : call.arguments) {
        const std::string name = Temporary("candidate");
        const std::optional<std::string> view = SliceView(*a.value, s.body->statements);
        // Weights are computed when the body asks for them, from the candidates as they are
        // then: a path the body changes is copied, so that they stay the ones combine was given.
        const auto* variable = a.value->As<NameExpr>();
        const bool copy = variable && Changes(*s.body, variable->name, Change::Mutating);
        out << pad << "    const aether::rt::Path" << (copy ? " " : "& ") << name << " = "
            << (view ? *view : Expression(*a.value)) << ";\n";
        names.push_back(name);
    }
    if (pairing) {
        StaticCombine(s, heuristic, names, *pairing, indent + 1, out);
    } else {
        scopes_.emplace_back();
        const std::string var = Declare(s.variable.name);
        out << pad << "    for (const aether::rt::Combination& " << var
            << " : aether::rt::Combinations(" << heuristic << ", {";
        for (size_t i = 0; i < names.size(); ++i) {
            out << (i ? ", " : "") << "&" << names[i];
        }
        out << "})) {\n";
        Body(*s.body, indent + 2, out);
        scopes_.pop_back();
        out << pad << "    }\n";
    }
    scopes_.pop_back();
    out << pad << "}\n";
}

// combine's candidates whose forms the back end knows: the body once per complete candidate,
// in order, with a weight from the ratios of the slots that can differ (where the candidates
// have the numbers of slots their forms say: none of their slices was clamped), and the
// run-time comparison otherwise.
void Emitter::StaticCombine(const ForStmt& s, const std::string& heuristic,
                            const std::vector<std::string>& candidates,
                            const CandidatePairing& pairing, int indent, std::ostringstream& out) {
    const std::string pad = Indent(indent);
    const std::string list = Temporary("candidates");
    out << pad << "const aether::rt::Path* const " << list << "[] = {";
    for (size_t i = 0; i < candidates.size(); ++i) {
        out << (i ? ", " : "") << "&" << candidates[i];
    }
    out << "};\n";
    std::string base;
    if (!pairing.base.empty()) {
        base = Temporary("slots");
        out << pad << "const int64_t " << base << " = " << pairing.base << ";\n";
    }
    const std::string aligned = Temporary("aligned");
    out << pad << "const bool " << aligned << " = ";
    for (size_t i = 0; i < candidates.size(); ++i) {
        out << (i ? "\n" + pad + "    && " : "") << candidates[i]
            << ".SlotCount() == " << SlotExpression(base, pairing.counts[i]);
    }
    out << ";\n";
    for (size_t i = 0; i < candidates.size(); ++i) {
        std::string ratios;
        for (size_t j = 0; j < candidates.size(); ++j) {
            const std::optional<std::vector<SlotDifference>>& d = pairing.differences[i][j];
            std::string r;
            if (i == j || (d && d->empty())) {
                r = "1.0f";
            } else if (!d) {
                r = "0.0f";
            } else {
                std::vector<std::string> slots;
                for (const SlotDifference& slot : *d) {
                    const std::string k = SlotExpression(base, slot.offset);
                    slots.push_back(k + ", "
                                    + (slot.other ? RuntimeStrategyEnumerator(*slot.other)
                                                  : candidates[j] + ".Strategy(" + k + ")"));
                }
                if (slots.size() == 1) {
                    r = "aether::rt::SlotDensityRatio(" + candidates[i] + ", " + slots[0] + ")";
                } else {
                    r = "aether::rt::SlotDensityRatio(" + candidates[i] + ", {";
                    for (size_t k = 0; k < slots.size(); ++k) {
                        r += (k ? ", {" : "{") + slots[k] + "}";
                    }
                    r += "})";
                }
            }
            ratios += (j ? ", " : "") + r;
        }
        out << pad << "if (" << candidates[i] << ".Complete()) {\n";
        scopes_.emplace_back();
        const std::string var = Declare(s.variable.name);
        out << pad << "    const aether::rt::CombinationOf " << var << "{&" << candidates[i]
            << ", [&] {\n"
            << pad << "        return " << aligned << "\n"
            << pad << "                   ? aether::rt::WeightFromRatios(" << heuristic << ", {"
            << ratios << "}, " << i << ")\n"
            << pad << "                   : aether::rt::CandidateWeight(" << heuristic << ", "
            << list << ", " << i << ");\n"
            << pad << "    }};\n";
        Body(*s.body, indent + 1, out);
        scopes_.pop_back();
        out << pad << "}\n";
    }
}

// P.slice(i, j) for a local path P that the statements of the view's scope leave unassigned,
// as a view of P's slots: P then outlives the view (declared outside its scope) and keeps the
// slots it shares (sampled slots never change, and the view falls back to a copy where it
// would reach others).
std::optional<std::string> Emitter::SliceView(const Expr& e, std::span<const StmtPtr> scope) {
    const auto* call = e.As<CallExpr>();
    const auto* member = call ? call->callee->As<MemberExpr>() : nullptr;
    const auto* base = member ? member->base->As<NameExpr>() : nullptr;
    if (!base || member->member.name != "slice" || call->arguments.size() != 2
        || !IsLocal(base->name) || Changes(scope, base->name, Change::Assigning)) {
        return std::nullopt;
    }
    return *LocalName(base->name) + ".SliceView(" + Expression(*call->arguments[0].value) + ", "
           + Expression(*call->arguments[1].value) + ")";
}

std::string Emitter::TypeName(const TypeRef* type, SourceRange where) const {
    const auto* named = type ? type->As<NamedType>() : nullptr;
    static const std::map<std::string, std::string> kTypes = {{"int", "int64_t"},
                                                              {"float", "float"},
                                                              {"bool", "bool"},
                                                              {"rgb", "aether::rt::Rgb"},
                                                              {"Path", "aether::rt::Path"}};
    if (named && kTypes.count(named->name.name)) {
        return kTypes.at(named->name.name);
    }
    throw Unsupported{type ? type->range : where,
                      "this type is not translated by the integrator back end yet"};
}

std::string Emitter::Function(const FunctionItem& f, bool isPixel) {
    std::ostringstream out;
    const std::string result =
        f.signature.result ? TypeName(f.signature.result.get(), f.range) : "void";
    out << "static " << result << " " << (isPixel ? "Pixel" : CppName(f.name.name))
        << "([[maybe_unused]] const Parameters& params, [[maybe_unused]] const "
           "aether::rt::PathContext& context";
    scopes_.emplace_back();
    for (const Parameter& p : f.signature.parameters) {
        const std::string t = TypeName(p.type.get(), p.range);
        out << ", " << (t == "aether::rt::Path" ? "const aether::rt::Path&" : t) << " "
            << Declare(p.name.name);
    }
    out << ") {\n";
    Body(*f.body, 1, out);
    scopes_.pop_back();
    out << "}\n";
    return out.str();
}

double Emitter::DefaultValue(const Parameter& p) const {
    const Expr* e = p.defaultValue.get();
    if (!e) {
        throw Unsupported{p.range, "integrator parameters need a default value"};
    }
    double sign = 1;
    if (const auto* u = e->As<UnaryExpr>(); u && u->op == UnaryOp::Negate) {
        sign = -1;
        e = u->operand.get();
    }
    if (const auto* i = e->As<IntLiteralExpr>()) {
        return sign * static_cast<double>(i->value);
    }
    if (const auto* f = e->As<FloatLiteralExpr>()) {
        return sign * std::stod(f->spelling);
    }
    if (const auto* b = e->As<BoolLiteralExpr>(); b && sign > 0) {
        return b->value ? 1 : 0;
    }
    throw Unsupported{e->range, "an integrator parameter's default must be a literal"};
}

std::string Emitter::Emit() {
    std::ostringstream out;
    const FunctionItem* pixel = nullptr;
    for (const auto& f : integrator_.functions) {
        if (f->name.name == "pixel") {
            pixel = f.get();
        }
    }
    if (!pixel || !pixel->signature.result) {
        throw Unsupported{integrator_.name.range,
                          "the integrator needs `fn pixel(x: int, y: int) -> rgb`"};
    }
    std::ostringstream functions;
    scopes_.emplace_back();
    for (const auto& f : integrator_.functions) {
        if (f.get() != pixel) {
            functions << Function(*f, false) << "\n";
        }
    }
    functions << Function(*pixel, true);

    out << "// Generated by aethc from " << module_.file->Name() << ": integrator "
        << integrator_.name.name << ". Do not edit: edit the .aeth file.\n"
        << "#include \"integrator/combine.h\"\n#include \"integrator/path.h\"\n#include "
           "\"integrator/plugin.h\"\n\n"
        << "#include <algorithm>\n#include <array>\n#include <cmath>\n#include <cstdint>\n#include "
           "<numbers>\n#include <string>\n\n"
        << "namespace {\n\n";
    out << "struct Parameters {\n";
    for (const Parameter& p : integrator_.parameters) {
        out << "    " << TypeName(p.type.get(), p.range) << " " << CppName(p.name.name) << ";\n";
    }
    out << "};\n\n" << functions.str() << "\n";
    out << "const aether::rt::IntegratorParameterInfo kParameters[] = {\n";
    for (const Parameter& p : integrator_.parameters) {
        const std::string t = TypeName(p.type.get(), p.range);
        const char* kind = t == "int64_t" ? "Int" : t == "bool" ? "Bool" : "Float";
        if (t != "int64_t" && t != "bool" && t != "float") {
            throw Unsupported{p.range, "integrator parameters are int, float or bool"};
        }
        std::ostringstream value;
        value.precision(17);
        value << DefaultValue(p);
        out << "    {\"" << p.name.name << "\", aether::rt::IntegratorParameterInfo::Type::" << kind
            << ", " << value.str() << "},\n";
    }
    out << "    {nullptr, aether::rt::IntegratorParameterInfo::Type::Int, 0},\n};\n\n";
    out << "struct State {\n    const aether::rt::RenderScene* scene;\n    Parameters "
           "params;\n};\n\n"
        << "void* Create(const aether::rt::RenderScene* scene, [[maybe_unused]] const double* "
           "values, [[maybe_unused]] std::string* error) {\n"
        << "    Parameters params{};\n";
    int index = 0;
    for (const Parameter& p : integrator_.parameters) {
        out << "    params." << CppName(p.name.name) << " = static_cast<"
            << TypeName(p.type.get(), p.range) << ">(values[" << index++ << "]);\n";
    }
    out << "    return new State{scene, params};\n}\n\n"
        << "void Destroy(void* state) {\n    delete static_cast<State*>(state);\n}\n\n"
        << "aether::rt::Rgb Radiance(const void* opaque, int x, int y, aether::rt::Vec2f pFilm, "
           "aether::rt::Sampler* sampler) {\n"
        << "    const State& state = *static_cast<const State*>(opaque);\n"
        << "    aether::rt::PathArena arena;\n"
        << "    const aether::rt::PathContext context{state.scene, sampler, pFilm, &arena};\n"
        << "    return Pixel(state.params, context, x, y);\n}\n\n"
        << "const aether::rt::IntegratorPlugin kPlugin{aether::rt::kIntegratorAbiVersion, \""
        << integrator_.name.name << "\", " << integrator_.parameters.size()
        << ", kParameters, Create, Destroy, Radiance};\n\n"
        << "} // namespace\n\n"
        << "extern \"C\" const aether::rt::IntegratorPlugin* aether_integrator_plugin() {\n"
        << "    return &kPlugin;\n}\n";
    return out.str();
}

} // namespace

bool DefinesIntegrator(const sema::LoadedModule& module) {
    for (const ItemPtr& item : module.ast.items) {
        if (item->As<IntegratorItem>()) {
            return true;
        }
    }
    return false;
}

std::optional<std::string> EmitIntegratorPlugin(const sema::Program& program, std::string_view name,
                                                frontend::DiagnosticEngine& diags) {
    if (program.modules.empty()) {
        return std::nullopt;
    }
    return EmitIntegratorPlugin(program, *program.modules.front(), name, diags);
}

std::optional<std::string> EmitIntegratorPlugin(const sema::Program& program,
                                                const sema::LoadedModule& module,
                                                std::string_view name,
                                                frontend::DiagnosticEngine& diags) {
    std::vector<const IntegratorItem*> found;
    for (const ItemPtr& item : module.ast.items) {
        if (const auto* i = item->As<IntegratorItem>();
            i && (name.empty() || i->name.name == name)) {
            found.push_back(i);
        }
    }
    if (found.size() != 1) {
        const std::string what =
            name.empty() ? "an integrator" : "integrator '" + std::string(name) + "'";
        diags.Report(DiagnosticKind::NoSuchIntegrator, SourceRange::Point({module.file->Id(), 0}),
                     found.empty() ? module.name + " defines no " + what.substr(what.find(' ') + 1)
                                   : module.name
                                         + " defines several integrators; keep one per "
                                           "module to render it");
        return std::nullopt;
    }
    try {
        return Emitter(program, module, *found.front()).Emit();
    } catch (const Unsupported& u) {
        const bool runtime = u.message.find("runtime") != std::string::npos
                             && u.message.find("extern strategy") != std::string::npos;
        diags.Report(runtime ? DiagnosticKind::NoRuntimeStrategy : DiagnosticKind::NoSuchIntegrator,
                     u.range, u.message);
        return std::nullopt;
    }
}

} // namespace aether::codegen
