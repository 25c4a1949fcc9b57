// combine<h>(...): the candidates bound to named locals for as long as the loop looks at
// them, then the body once per candidate with weights from the slots that can differ (a
// paired combine, lower/pair_candidates.cpp), or a loop over the run-time comparison.
#include "codegen/integrator/cpp_printer.h"

namespace aether::codegen {

using namespace lower::ir;

namespace {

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

void CppPrinter::Combine(const Stmt& s, int indent) {
    const std::string pad = Indent(indent);
    out_ << pad << "{\n";
    Push(); // the block's: its candidates
    if (s.operands.size() == 1 && s.operands[0]->type.Is(TypeKind::PathArray)) {
        const std::string array = Temporary("candidates");
        out_ << pad << "    const aether::rt::PathArray& " << array << " = "
             << Expression(*s.operands[0]) << ";\n";
        RuntimeCombine(s, array, indent + 1);
        Pop();
        out_ << pad << "}\n";
        return;
    }
    std::vector<std::string> names;
    for (size_t i = 0; i < s.operands.size(); ++i) {
        const std::string value = Expression(*s.operands[i]);
        const std::string name = Temporary("candidate");
        // Weights are computed when the body asks for them, from the candidates as they are
        // then: a path the body changes is copied, so that they stay the ones combine was given.
        out_ << pad << "    const aether::rt::Path" << (s.copied[i] ? " " : "& ") << name << " = "
             << value << ";\n";
        names.push_back(name);
    }
    if (s.pairing) {
        StaticCombine(s, names, indent + 1);
    } else {
        Push();
        const std::string var = Declare(*s.variable);
        out_ << pad << "    for (const aether::rt::Combination& " << var
             << " : aether::rt::Combinations(" << HeuristicEnumerator(s.heuristic) << ", {";
        for (size_t i = 0; i < names.size(); ++i) {
            out_ << (i ? ", " : "") << "&" << names[i];
        }
        out_ << "})) {\n";
        Statements(s.body, indent + 2);
        Pop();
        out_ << pad << "    }\n";
    }
    Pop();
    out_ << pad << "}\n";
}

// The candidates of a [Path]: every complete one, weighted against all of them.
void CppPrinter::RuntimeCombine(const Stmt& s, const std::string& list, int indent) {
    const std::string pad = Indent(indent);
    const std::string i = Temporary("i");
    out_ << pad << "for (int64_t " << i << " = 0; " << i << " < " << list << ".Size(); ++" << i
         << ") {\n"
         << pad << "    if (!" << list << "[" << i << "].Complete()) {\n"
         << pad << "        continue;\n"
         << pad << "    }\n";
    Push();
    const std::string var = Declare(*s.variable);
    out_ << pad << "    const aether::rt::Combination " << var << "{&" << list << "[" << i << "], "
         << HeuristicEnumerator(s.heuristic) << ", " << list << ".Pointers(), static_cast<int>("
         << i << ")};\n";
    Statements(s.body, indent + 1);
    Pop();
    out_ << pad << "}\n";
}

// The body once per complete candidate, in order, with a weight from the ratios of the slots
// that can differ (where the candidates have the numbers of slots their forms say: none of
// their slices was clamped), and the run-time comparison otherwise.
void CppPrinter::StaticCombine(const Stmt& s, const std::vector<std::string>& candidates,
                               int indent) {
    const std::string pad = Indent(indent);
    const lower::CandidatePairing& pairing = s.pairing->pairing;
    const std::string heuristic = HeuristicEnumerator(s.heuristic);
    const std::string list = Temporary("candidates");
    out_ << pad << "const aether::rt::Path* const " << list << "[] = {";
    for (size_t i = 0; i < candidates.size(); ++i) {
        out_ << (i ? ", " : "") << "&" << candidates[i];
    }
    out_ << "};\n";
    std::string base;
    if (s.pairing->slotBase) {
        const std::string value = Expression(*s.pairing->slotBase);
        base = Temporary("slots");
        out_ << pad << "const int64_t " << base << " = " << value << ";\n";
    }
    const std::string aligned = Temporary("aligned");
    out_ << pad << "const bool " << aligned << " = ";
    for (size_t i = 0; i < candidates.size(); ++i) {
        out_ << (i ? "\n" + pad + "    && " : "") << candidates[i]
             << ".SlotCount() == " << SlotExpression(base, pairing.counts[i]);
    }
    out_ << ";\n";
    for (size_t i = 0; i < candidates.size(); ++i) {
        std::string ratios;
        for (size_t j = 0; j < candidates.size(); ++j) {
            const std::optional<std::vector<lower::SlotDifference>>& d = pairing.differences[i][j];
            std::string r;
            if (i == j || (d && d->empty())) {
                r = "1.0f";
            } else if (!d) {
                r = "0.0f";
            } else {
                std::vector<std::string> slots;
                for (const lower::SlotDifference& slot : *d) {
                    const std::string k = SlotExpression(base, slot.offset);
                    slots.push_back(k + ", "
                                    + (slot.other ? StrategyEnumerator(*slot.other)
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
        out_ << pad << "if (" << candidates[i] << ".Complete()) {\n";
        Push();
        const std::string var = Declare(*s.variable);
        out_ << pad << "    const aether::rt::CombinationOf " << var << "{&" << candidates[i]
             << ", [&] {\n"
             << pad << "        return " << aligned << "\n"
             << pad << "                   ? aether::rt::WeightFromRatios(" << heuristic << ", {"
             << ratios << "}, " << i << ")\n"
             << pad << "                   : aether::rt::CandidateWeight(" << heuristic << ", "
             << list << ", " << i << ");\n"
             << pad << "    }};\n";
        Statements(s.body, indent + 1);
        Pop();
        out_ << pad << "}\n";
    }
}

} // namespace aether::codegen
