// The integrator IR: what an integrator of a checked program becomes before any back end sees
// it. Names are resolved (a local is a Variable, an integrator parameter its index, a call its
// function's index with the arguments in parameter order), every value has a type, and the
// path operations are nodes of their own, so passes (lower/integrator_passes.h) and printers
// (codegen/integrator, the IR dump) switch on one list of kinds (integrator_ir_nodes.def).
//
// Nodes are immutable and shared: a pass that changes nothing returns the node it was given
// (lower/integrator_mutator.h), so a dump after it shows exactly what it did.
#pragma once

#include "language/builtins.h"
#include "lower/path_form.h"
#include "lower/runtime_strategies.h"
#include "lower/strategy_kernel.h"
#include "symbolic/context.h"

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace aether::lower::ir {

// The types of integrator values. A [Path] array holds at most kPathArrayCapacity paths,
// inline (no allocation per sample); a tuple's elements are in `elements`.
enum class TypeKind : uint8_t {
    Void,
    Bool,
    Int,
    Float,
    Vec2,
    Rgb,
    Vertex,
    Path,
    PathArray,
    Candidate,
    Tuple
};

inline constexpr size_t kPathArrayCapacity = 64;

struct Type {
    TypeKind kind = TypeKind::Void;
    std::vector<Type> elements;

    static Type Of(TypeKind k) { return Type{k, {}}; }
    bool Is(TypeKind k) const { return kind == k; }
    bool operator==(const Type&) const = default;
};

std::string ToString(const Type& t);

// A local of the integrator: a parameter of a function, a binding, a loop variable. Variables
// are owned by their Function; `id` makes two of the same name distinct (shadowing).
struct Variable {
    std::string name;
    Type type;
    int id = 0;
    bool isMutable = false;
};

// Where a node came from in the source, for diagnostics of later passes and for the dump.
struct Location {
    std::string file;
    uint32_t line = 0, column = 0;
};

enum class ExprKind : uint8_t {
#define AETHER_IR_EXPR(kind, description) kind,
#include "lower/integrator_ir_nodes.def"
};
enum class StmtKind : uint8_t {
#define AETHER_IR_STMT(kind, description) kind,
#include "lower/integrator_ir_nodes.def"
};
const char* Name(ExprKind k);
const char* Name(StmtKind k);

enum class UnaryOp : uint8_t { Negate, Not };
enum class BinaryOp : uint8_t { Add, Sub, Mul, Div, Mod, Eq, Ne, Lt, Le, Gt, Ge, And, Or };
enum class AssignOp : uint8_t { Set, Add, Sub, Mul, Div };
enum class Heuristic : uint8_t { Balance, Power, Cutoff, Maximum };
const char* Spelling(UnaryOp op);
const char* Spelling(BinaryOp op);
const char* Spelling(AssignOp op);
const char* Spelling(Heuristic h);

struct Expr;
struct Stmt;
using ExprPtr = std::shared_ptr<const Expr>;
using StmtPtr = std::shared_ptr<const Stmt>;
using Body = std::vector<StmtPtr>;

struct Expr {
    ExprKind kind;
    Type type;
    std::vector<ExprPtr> operands;
    int64_t integer = 0;                // IntLiteral, BoolLiteral, Parameter, Call, TupleElement
    std::string spelling;               // FloatLiteral; PathConcat, PathReverse: file:line:col
    const Variable* variable = nullptr; // Local
    UnaryOp unaryOp = UnaryOp::Negate;  // Unary
    BinaryOp binaryOp = BinaryOp::Add;  // Binary
    // Builtin: an entry of language/builtins.def whose C++ column integrators print.
    language::BuiltinId builtin = language::BuiltinId::Pi;
};

// combine's candidates whose forms the compiler knows (pair-candidates): candidate i has
// slotBase + pairing.counts[i] slots, and weights need only the slots of pairing.differences.
struct StaticPairing {
    ExprPtr slotBase; // null: the counts are constants
    CandidatePairing pairing;
};

struct Stmt {
    StmtKind kind;
    Location location;
    std::vector<ExprPtr> operands;
    const Variable* variable = nullptr; // Declare, Assign, ForRange, ForEach, Combine, Append,
                                        // Sample, ArrayAppend
    AssignOp assignOp = AssignOp::Set;  // Assign
    SlotStrategy strategy;              // Append
    Heuristic heuristic = Heuristic::Balance;     // Combine
    std::shared_ptr<const StaticPairing> pairing; // Combine, once paired
    // While, ForRange: whether each iteration checks for an interrupted render (bound-loops
    // clears it for ranges of a few iterations, which end soon anyway).
    bool checksInterrupt = true;
    // Combine: the candidates the body changes (locals it appends to, samples or assigns),
    // which the weights must see as they were, so they are held by copy.
    std::vector<bool> copied;
    Body body, otherwise;
};

struct Function {
    std::string name;
    std::vector<const Variable*> parameters;
    Type result;
    Body body;
    std::vector<std::unique_ptr<Variable>> variables; // every local, parameters first
};

struct IntegratorParameter {
    std::string name;
    Type type;
    double defaultValue = 0;
};

// An integrator: its parameters and functions (its own, then module-level ones it calls), which
// calls name by index.
struct Integrator {
    std::string name;
    std::string sourceFile;
    std::vector<IntegratorParameter> parameters;
    std::vector<Function> functions;
    size_t entry = 0; // the index of `pixel`
    // The vertex strategies written in the language that its paths append (numbered by
    // SlotStrategy::generated), through the strategy passes, and the engine's context their
    // expressions live in.
    std::vector<StrategyKernel> vertexStrategies;
    std::shared_ptr<symbolic::Context> symbols;
};

// The name of a slot's strategy as the source spells it.
std::string StrategyName(const Integrator& integrator, SlotStrategy s);

// Shorthands for building nodes: a new node, mutable until it is handed on as an ExprPtr.
std::shared_ptr<Expr> MakeExpr(ExprKind kind, Type type, std::vector<ExprPtr> operands = {});
// The node with other operands, or the node itself where they are the same.
ExprPtr WithOperands(const ExprPtr& e, std::vector<ExprPtr> operands);

} // namespace aether::lower::ir
