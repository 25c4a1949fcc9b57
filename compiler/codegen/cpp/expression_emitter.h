// Scalar expressions as C++: each node that is used more than once becomes a named temporary
// (`const Float t3 = ...;`), computed once; everything else is written inline with only the
// parentheses C++'s precedence needs. Square roots and arc functions are the guarded ones of
// math/kernel.h, since a value that is in the domain in real arithmetic may round out of it.
#pragma once

#include "symbolic/expr.h"

#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>

namespace aether::codegen::cpp {

enum class Precision { F32, F64 };

// A literal in the generated code's precision: "0.5f" or "0.5".
std::string FloatLiteral(double value, Precision precision);

class ExpressionEmitter {
public:
    // Statements are indented by `indent`; temporaries are numbered from `firstTemporary`, so
    // that emitters of nested blocks of one function never shadow each other's names.
    explicit ExpressionEmitter(Precision precision, std::string indent = "    ",
                               int firstTemporary = 0)
        : precision_(precision), indent_(std::move(indent)), temporaries_(firstTemporary) {}

    // How leaves are spelled: uniform j, and a parameter (scalar) or its components
    // (`name.x`, `name[c].y` for the columns of a matrix).
    void BindUniform(int index, std::string text);
    void BindParameter(const std::string& name, std::string text);

    // Counts the uses of every node under `root`; call for every root before emitting any, so
    // that a node shared between roots is a temporary.
    void CountUses(symbolic::Expr root);

    // A C++ expression for scalar or boolean `e` (already scalarized). The statements that
    // define the temporaries it uses are appended to Statements().
    std::string Emit(symbolic::Expr e);
    const std::string& Statements() const { return statements_; }
    // The number the next temporary would get.
    int NextTemporary() const { return temporaries_; }
    // The point is a unit direction (a density in solid angle): a component of its sum with a
    // normalized vector parameter, x + normalize(wo), is then HalfVectorSum, the lengths'
    // rounding removed.
    void SetUnitPoint(symbolic::Expr point) { unitPoint_ = std::move(point); }
    // Whether what was emitted so far reads the parameter bound as `name`.
    bool Reads(const std::string& name) const { return read_.count(name) != 0; }

private:
    struct Text {
        std::string text;
        int precedence;
    };
    Text EmitNode(symbolic::Expr e);
    Text EmitUncached(symbolic::Expr e);
    Text EmitAdd(symbolic::Expr e);
    bool EmitHalfVectorSum(symbolic::Expr e, Text* text);
    std::string Excess(symbolic::Expr vector, const symbolic::Expr& scale);
    Text EmitMul(symbolic::Expr e);
    Text EmitPow(symbolic::Expr base, const symbolic::Expr& exponent);
    std::string At(symbolic::Expr e, int precedence);
    std::string Atom(symbolic::Expr e); // e as a name or literal (a temporary if need be)
    std::string Define(symbolic::Expr e, const std::string& text); // a temporary for e
    std::string Call(const char* function, symbolic::Expr e);
    std::string Leaf(symbolic::Expr e);

    Precision precision_;
    std::string indent_;
    std::unordered_map<int, std::string> uniforms_;
    std::unordered_map<std::string, std::string> parameters_;
    std::unordered_set<std::string> read_;
    symbolic::Expr unitPoint_;
    std::unordered_map<std::string, std::string> excess_; // UnitExcess temporaries by argument
    std::unordered_map<const symbolic::Node*, int> uses_;
    std::unordered_map<const symbolic::Node*, Text> emitted_;
    std::string statements_;
    int temporaries_ = 0;
};

} // namespace aether::codegen::cpp
