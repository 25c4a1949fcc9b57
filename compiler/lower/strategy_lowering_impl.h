// The strategy lowering walk, shared by its translation units (strategy_lowering.cpp: the
// walk and its entry points; strategy_calls.cpp: calls, choices, inlining, built-ins).
// Internal to lower/.
#pragma once

#include "frontend/ast_visitor.h"
#include "language/builtins.h"
#include "lower/exact_literal.h"
#include "lower/strategy_lowering.h"
#include "symbolic/ops.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <bit>
#include <map>
#include <optional>

namespace aether::lower::strategy_lowering {

using namespace frontend;
using symbolic::Expr;
using symbolic::Shape;

// Thrown inside the lowering walk and caught at its entry: a lowering error ends the walk.
struct Failure {
    LoweringError error;
};

[[noreturn]] inline void Fail(SourceRange range, std::string message) {
    throw Failure{{range, std::move(message)}};
}

// Inlining depth: strategies call strategies, but never recursively in a well-formed program;
// the bound turns recursion into an error instead of a stack overflow.
constexpr int kMaxInlineDepth = 64;

class Lowering : public ExprVisitor<Lowering, Expr> {
public:
    Lowering(const sema::LoadedModule& module, const sema::Semantics& semantics,
             symbolic::Context& ctx, SourceMap& sources)
        : module_(module), semantics_(semantics), ctx_(ctx), sources_(sources) {}

    using ExprVisitor::Visit;

    // Lowers the body once per combination of discrete choices: at the k-th choice it meets, a
    // run takes item plan_[k] (item 0 beyond the plan's end), and the next plan is the odometer
    // step over the choices that run met, so that a choice made only on some branches is
    // enumerated only there.
    LoweredStrategy Run(const StrategyItem& s) {
        LoweredStrategy result;
        Scope scope;
        for (const Parameter& p : s.signature.parameters) {
            if (Expr marker = RuntimeParameter(p)) {
                scope[p.name.name] = marker;
                continue;
            }
            Expr e = ParameterExpr(p);
            scope[p.name.name] = e;
            result.parameters.push_back(e);
        }
        for (;;) {
            nextUniform_ = 0;
            choices_.clear();
            warps_.clear();
            accepted_ = Expr();
            castMade_ = false;
            castOutput_ = Expr();
            cast_.reset();
            scopes_.assign(1, scope);
            const Expr output = VertexOutput(s, LowerBody(*s.body, s.name.range));
            result.uniformCount = std::max(result.uniformCount, nextUniform_);
            result.branches.push_back(Branch(output));
            if (result.branches.size() > kMaxBranches) {
                Fail(s.name.range, "more than " + std::to_string(kMaxBranches)
                                       + " combinations of discrete choices");
            }
            int k = int(choices_.size()) - 1;
            while (k >= 0
                   && choices_[size_t(k)].outcome + 1 >= int(choices_[size_t(k)].weights.size())) {
                --k;
            }
            if (k < 0) {
                break;
            }
            plan_.clear();
            for (int i = 0; i < k; ++i) {
                plan_.push_back(choices_[size_t(i)].outcome);
            }
            plan_.push_back(choices_[size_t(k)].outcome + 1);
        }
        scopes_.clear();
        result.tables = tables_;
        result.vertex = vertex_;
        // What a vertex strategy reads of its path and its casts' records are parameters of
        // its map like the declared ones, after them.
        const auto add = [&](const std::vector<RecordField>& fields) {
            for (const RecordField& f : fields) {
                if (std::find(result.parameters.begin(), result.parameters.end(), f.parameter)
                    == result.parameters.end()) {
                    result.parameters.push_back(f.parameter);
                }
            }
        };
        if (vertex_) {
            add(vertex_->back);
            add(vertex_->pathFields);
        }
        for (const LoweredBranch& b : result.branches) {
            if (b.cast) {
                add(b.cast->fields);
            }
        }
        return result;
    }

    std::vector<Expr> RunInverse(const StrategyItem& s, Expr point, int uniformCount) {

        Scope scope;
        for (const Parameter& p : s.signature.parameters) {
            scope[p.name.name] = ParameterExpr(p);
        }
        scope[s.inverseParameter->name.name] = point;
        scopes_.push_back(std::move(scope));
        Expr value = LowerBody(*s.inverseBody, s.inverseParameter->range);
        scopes_.pop_back();
        if (!choices_.empty()) {
            Fail(choices_.front().range, "an inverse maps the value back without choices");
        }
        const int count = value->shape().IsVector() ? value->shape().rows : 1;
        if (!value->shape().IsScalar() && !value->shape().IsVector()) {
            Fail(s.inverseBody->range, "an inverse returns its uniforms: a float or a vector");
        }
        if (count != uniformCount) {
            Fail(s.inverseBody->range, "the inverse returns " + std::to_string(count) + " uniform"
                                           + (count == 1 ? "" : "s") + ", but the strategy draws "
                                           + std::to_string(uniformCount));
        }
        std::vector<Expr> u;
        for (int j = 0; j < count; ++j) {
            u.push_back(count == 1 ? value : Component(value, j));
        }
        return u;
    }

    // ---- expressions
    Expr VisitIntLiteral(const IntLiteralExpr& e) { return Tag(ctx_.Literal(e.value), e.range); }
    Expr VisitFloatLiteral(const FloatLiteralExpr& e) {
        const auto value = ExactDecimal(e.spelling);
        if (!value) {
            Fail(e.range, "the literal " + e.spelling + " has no exact 64-bit rational value");
        }
        return Tag(ctx_.Literal(*value), e.range);
    }
    Expr VisitStringLiteral(const StringLiteralExpr& e) {
        Fail(e.range, "strings have no place in a strategy's value");
    }
    Expr VisitBoolLiteral(const BoolLiteralExpr& e) { return ctx_.Bool(e.value); }

    Expr VisitName(const NameExpr& e) {
        for (auto scope = scopes_.rbegin(); scope != scopes_.rend(); ++scope) {
            if (auto it = scope->find(e.name); it != scope->end()) {
                return it->second;
            }
        }
        // Anything but a local: what sema resolved the name to.
        if (const sema::Resolution* r = semantics_.ResolutionOf(e)) {
            if (r->kind == sema::Resolution::Kind::Builtin
                && r->builtin->id == language::BuiltinId::Pi) {
                return ctx_.Pi();
            }
            if (const auto* c =
                    r->kind == sema::Resolution::Kind::Item ? r->item->As<ConstItem>() : nullptr) {
                return Visit(*c->value);
            }
        }
        Fail(e.range, "'" + e.name + "' cannot be used as a value in a strategy's expression");
    }

    Expr VisitUnary(const UnaryExpr& e) {
        Expr operand = Visit(*e.operand);
        return Tag(e.op == UnaryOp::Negate ? symbolic::Neg(operand) : symbolic::Not(operand),
                   e.range);
    }

    Expr VisitBinary(const BinaryExpr& e) {
        Expr a = Visit(*e.lhs);
        Expr b = Visit(*e.rhs);
        const bool vectors = !a->shape().IsScalar() && !b->shape().IsScalar()
                             && !a->shape().IsBool() && !b->shape().IsBool();
        switch (e.op) {
        case BinaryOp::Add:
            return Tag(symbolic::Add(a, b), e.range);
        case BinaryOp::Sub:
            return Tag(symbolic::Sub(a, b), e.range);
        case BinaryOp::Mul:
            if (a->shape().IsMatrix() && b->shape().IsVector()) {
                return Tag(symbolic::MatVec(a, b), e.range);
            }
            if (vectors) {
                Fail(e.range, "componentwise products of vectors are not supported in strategies");
            }
            return Tag(symbolic::Mul(a, b), e.range);
        case BinaryOp::Div:
            if (!b->shape().IsScalar()) {
                Fail(e.range, "division by a vector is not supported in strategies");
            }
            return Tag(symbolic::Div(a, b), e.range);
        case BinaryOp::Rem:
            Fail(e.range, "'%' has no derivative; it cannot be part of a strategy's value");
        case BinaryOp::Lt:
            return Tag(symbolic::Lt(a, b), e.range);
        case BinaryOp::Le:
            return Tag(symbolic::Le(a, b), e.range);
        case BinaryOp::Gt:
            return Tag(symbolic::Gt(a, b), e.range);
        case BinaryOp::Ge:
            return Tag(symbolic::Ge(a, b), e.range);
        case BinaryOp::Eq:
            return Tag(symbolic::Eq(a, b), e.range);
        case BinaryOp::Ne:
            return Tag(symbolic::Ne(a, b), e.range);
        case BinaryOp::And:
            return Tag(symbolic::And(a, b), e.range);
        case BinaryOp::Or:
            return Tag(symbolic::Or(a, b), e.range);
        }
        Fail(e.range, "unsupported operator");
    }

    Expr VisitConstant(const ConstantExpr& e);

    Expr VisitCall(const CallExpr& e);

    Expr VisitMember(const MemberExpr& e) {
        // alias.constant: a constant of a module imported under an alias.
        if (const sema::Resolution* r = semantics_.ItemOf(e)) {
            if (const auto* c = r->item->As<ConstItem>()) {
                return Visit(*c->value);
            }
        }
        Expr base = Visit(*e.base);
        if (const Record* record = RecordOf(base)) {
            return Tag(Field(*record, e.member), e.range);
        }
        // A vector's x, y, z, w; an rgb's r, g, b (lowered as a vec3).
        const sema::Type* type = semantics_.TypeOf(*e.base);
        const std::string components =
            type && type->Is(sema::TypeKind::Rgb) ? std::string("rgb") : std::string("xyzw");
        const size_t i = components.find(e.member.name);
        if (base->shape().IsVector() && e.member.name.size() == 1 && i != std::string::npos
            && int(i) < base->shape().rows) {
            return Tag(Component(base, int(i)), e.range);
        }
        Fail(e.member.range, "the member '" + e.member.name + "' is not lowered in strategies");
    }

    Expr VisitIndex(const IndexExpr& e) {
        Expr base = Visit(*e.base);
        const auto* literal = e.index->As<IntLiteralExpr>();
        if (!literal || base->shape().IsScalar() || literal->value < 0
            || literal->value
                   >= base->shape().cols * (base->shape().IsMatrix() ? 1 : base->shape().rows)) {
            Fail(e.range, "a strategy indexes vectors and matrices by constants only");
        }
        return Tag(base->shape().IsVector() ? Component(base, int(literal->value))
                                            : symbolic::Index(base, int(literal->value)),
                   e.range);
    }

    Expr VisitTuple(const TupleExpr& e) {
        Fail(e.range, "strategies with several outputs are not lowered to the symbolic engine yet");
    }
    Expr VisitArray(const ArrayExpr& e) {
        Fail(e.range, "arrays (discrete choices) are not lowered to the symbolic engine yet");
    }

    // A condition known on this branch (a choice's outcome compared with a constant) lowers
    // the taken side only. Otherwise both sides become a select, drawing the same dimensions:
    // only one of them is ever taken.
    Expr VisitIf(const IfExpr& e) {
        Expr condition = Visit(*e.condition);
        const Expr known = symbolic::Simplify(condition);
        if (known->IsLiteral()) {
            return LowerValueBlock(known->IsLiteral(symbolic::Rational(0)) ? *e.elseBlock
                                                                           : *e.thenBlock);
        }
        const int first = nextUniform_;
        Expr a = LowerValueBlock(*e.thenBlock);
        const int afterThen = nextUniform_;
        nextUniform_ = first;
        Expr b = LowerValueBlock(*e.elseBlock);
        nextUniform_ = std::max(nextUniform_, afterThen);
        return Tag(symbolic::Select(condition, a, b), e.range);
    }

private:
    using Scope = std::map<std::string, Expr>;

    // Component i of a vector; of a vector written out, the component itself, so that the
    // lowered map reads as the source does (u.x is u0, not vec2(u0, u1)[0]).
    static Expr Component(Expr v, int i) {
        if (v->Is(symbolic::NodeKind::MakeVector)) {
            return v->operand(size_t(i));
        }
        return symbolic::Index(v, i);
    }

    Expr Tag(Expr e, SourceRange range) {
        ctx_.SetSourceTag(e, sources_.Add(range));
        return e;
    }

    static std::optional<Shape> ShapeOf(const TypeRef& type) {
        const auto* named = type.As<NamedType>();
        if (!named) {
            return std::nullopt;
        }
        const std::string& n = named->name.name;
        if (n == "float" || n == "int") {
            return Shape::Scalar();
        }
        if (n == "bool") {
            return Shape::Bool();
        }
        if (n == "vec2" || n == "vec3" || n == "vec4") {
            return Shape::Vector(n[3] - '0');
        }
        if (n == "mat3" || n == "Frame") {
            return Shape::Matrix(3);
        }
        return std::nullopt;
    }

    Expr ParameterExpr(const Parameter& p) {
        const auto* table = p.type->As<NamedType>();
        if (table && (table->name.name == "Table1D" || table->name.name == "Table2D")) {
            tables_[p.name.name] = table->name.name == "Table1D" ? 1 : 2;
            return Tag(ctx_.Parameter(p.name.name, Shape::Scalar()), p.range);
        }
        const auto shape = ShapeOf(*p.type);
        if (!shape) {
            Fail(p.range, "parameters of this type are not lowered to the symbolic engine yet");
        }
        // A Frame is an orthonormal basis: the engine may use that (its inverse is its
        // transpose).
        const auto* named = p.type->As<NamedType>();
        const bool orthonormal = named && named->name.name == "Frame";
        return Tag(ctx_.Parameter(p.name.name, *shape, orthonormal), p.range);
    }

    // A strategy or function body: lets, then the returned value (or the block's value).
    Expr LowerBody(const Block& body, SourceRange owner) {
        scopes_.emplace_back();
        for (const StmtPtr& s : body.statements) {
            if (const auto* let = s->As<LetStmt>()) {
                if (!let->binding.name) {
                    Fail(let->range,
                         "taking tuples apart is not lowered to the symbolic engine yet");
                }
                binding_ = let->binding.name->name;
                scopes_.back()[let->binding.name->name] = Visit(*let->value);
                binding_.clear();
            } else if (const auto* require = RequireCall(*s)) {
                const Expr condition = Visit(*require->arguments.front().value);
                accepted_ = accepted_ ? symbolic::And(accepted_, condition) : condition;
                acceptedRange_ = require->range;
            } else if (const auto* ret = s->As<ReturnStmt>()) {
                if (!ret->value) {
                    Fail(ret->range, "a strategy returns its value");
                }
                Expr value = Visit(*ret->value);
                scopes_.pop_back();
                return value;
            } else {
                Fail(s->range, "only 'let', 'require' and 'return' are lowered in strategy "
                               "bodies");
            }
        }
        if (!body.tail) {
            Fail(owner, "the body does not return a value");
        }
        Expr value = Visit(*body.tail);
        scopes_.pop_back();
        return value;
    }

    Expr LowerValueBlock(const Block& block) { return LowerBody(block, block.range); }

    // `require(condition);` as a statement, or null.
    static const CallExpr* RequireCall(const Stmt& s) {
        const auto* statement = s.As<ExprStmt>();
        const auto* call = statement ? statement->expr->As<CallExpr>() : nullptr;
        const auto* callee = call ? call->callee->As<NameExpr>() : nullptr;
        return callee && callee->name == "require" && call->arguments.size() == 1 ? call : nullptr;
    }

    Expr Uniform() { return ctx_.Uniform(nextUniform_++); }

    std::vector<Expr> Arguments(const CallExpr& e) {
        std::vector<Expr> args;
        for (const Argument& a : e.arguments) {
            if (a.name) {
                Fail(a.name->range, "named arguments are not lowered in strategies yet");
            }
            args.push_back(Visit(*a.value));
        }
        return args;
    }

    // ---- vertex strategies (strategy_records.cpp): the path, the scene, vertices and ray
    // casts' records are markers, parameters no source name can spell, whose fields are the
    // engine's parameters.
    struct Record {
        enum class Kind { Path, Scene, Vertex, Hit } kind;
        std::string name;                   // the parameters' prefix: "path.back()", "hit"
        std::shared_ptr<ConstantCall> cast; // Hit: the ray cast
    };
    Expr RuntimeParameter(const Parameter& p);
    const Record* RecordOf(Expr e) const;
    Expr Marker(Record record);
    Expr Field(const Record& record, const Identifier& member);
    Expr FieldParameter(const Record& record, const std::string& field, Shape shape,
                        bool orthonormal);
    Expr CallRecordMethod(const CallExpr& e, const MemberExpr& callee, const Record& record);
    // The strategy's value: for a vertex strategy, its ray cast's point_from_ray.
    Expr VertexOutput(const StrategyItem& s, Expr output);

    Expr CallBuiltin(const CallExpr& e, const std::string& name, const std::vector<Expr>& a);
    Expr Choose(const CallExpr& e);
    LoweredBranch Branch(Expr output);
    Expr CallMethod(const CallExpr& e, const MemberExpr& callee);
    Expr Inline(const CallExpr& e, const Item& item, const std::vector<Expr>& args);

    const sema::LoadedModule& module_;
    const sema::Semantics& semantics_;
    symbolic::Context& ctx_;
    SourceMap& sources_;
    std::vector<Scope> scopes_;
    int nextUniform_ = 0;
    int inlineDepth_ = 0;
    std::vector<int> plan_;                           // outcomes this run takes, by choice in order
    std::vector<DiscreteChoice> choices_;             // the choices this run has met
    std::vector<TableWarp> warps_;                    // the tables this run has sampled
    Expr accepted_;                                   // this run's require(...)s, conjoined
    SourceRange acceptedRange_;                       // the last of them
    std::map<std::string, int> tables_;               // the strategy's table parameters
    std::map<const symbolic::Node*, Record> records_; // by marker
    std::optional<VertexInputs> vertex_;              // what a vertex strategy reads of its path
    bool castMade_ = false;                           // this run has cast its ray
    Expr castOutput_;                                 // this run's point_from_ray, and its cast
    std::shared_ptr<const ConstantCall> cast_;
    std::string binding_; // the let being lowered, which names a record
};

} // namespace aether::lower::strategy_lowering
