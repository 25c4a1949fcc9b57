// The integrator back end's state, shared by its translation units (integrator_emitter.cpp:
// functions, statements and expressions; combine_emitter.cpp: combine; plugin_emitter.cpp: the
// plugin around them). Internal to codegen/integrator.
#pragma once

#include "lower/integrator_ir.h"

#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace aether::codegen {

class CppPrinter {
public:
    explicit CppPrinter(const lower::ir::Integrator& integrator) : integrator_(integrator) {}

    std::string Plugin();

private:
    using Expr = lower::ir::Expr;
    using Stmt = lower::ir::Stmt;
    using Variable = lower::ir::Variable;

    // ---- names: a local's C++ name is its own unless a visible one has it (C++ would read
    // the x that `auto x = x.f();` declares); temporaries never take a visible name.
    std::string Declare(const Variable& v);
    std::string Temporary(const std::string& prefix);
    bool Visible(const std::string& cpp) const;
    const std::string& NameOf(const Variable& v) const;
    void Push() { scopes_.emplace_back(); }
    void Pop() { scopes_.pop_back(); }

    // ---- expressions and statements
    std::string Expression(const Expr& e);
    std::string TypeName(const lower::ir::Type& t) const;
    void Statements(const lower::ir::Body& body, int indent);
    void Statement(const Stmt& s, int indent);
    void Combine(const Stmt& s, int indent);
    void StaticCombine(const Stmt& s, const std::vector<std::string>& candidates, int indent);
    void RuntimeCombine(const Stmt& s, const std::string& list, int indent);
    std::string FunctionDefinition(const lower::ir::Function& f, size_t index);
    std::string Prototype(const lower::ir::Function& f, size_t index, bool named);

    static std::string Indent(int n) { return std::string(4 * static_cast<size_t>(n), ' '); }

    struct Scope {
        std::map<const Variable*, std::string> locals;
        std::vector<std::string> names; // every C++ name declared in the scope
    };

    const lower::ir::Integrator& integrator_;
    std::vector<Scope> scopes_;
    std::ostringstream out_;
    int temporaries_ = 0;
    const lower::ir::Function* function_ = nullptr;
};

// Shared spellings.
std::string StrategyEnumerator(lower::SlotStrategy s);
// The plugin's functions and table for the integrator's vertex strategies written in the
// language (vertex_strategy_emitter.cpp); empty without any.
std::string EmitVertexStrategies(const std::vector<lower::StrategyKernel>& strategies);
std::string HeuristicEnumerator(lower::ir::Heuristic h);

} // namespace aether::codegen
