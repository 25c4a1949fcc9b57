#include "driver/explanation.h"

#include "frontend/json_writer.h"
#include "lower/strategy_lowering.h"
#include "symbolic/latex_printer.h"
#include "symbolic/pdf.h"
#include "symbolic/printer.h"
#include "symbolic/simplify.h"
#include "symbolic/substitute.h"

#include <algorithm>
#include <ostream>
#include <string>
#include <vector>

namespace aether::driver {

namespace {

const char* MeasureName(symbolic::Measure m) {
    switch (m) {
    case symbolic::Measure::Length:
        return "length";
    case symbolic::Measure::Area:
        return "area";
    case symbolic::Measure::Volume:
        return "volume";
    case symbolic::Measure::SolidAngle:
        return "solid angle";
    }
    return "?";
}

// What explain shows, as text forms of the derived expressions.
struct Explanation {
    std::string strategy;
    std::string location;
    int uniforms = 0;
    // With discrete choices, one explanation per branch: the items it takes, by choice in the
    // order drawn, their probability, and its continuous map's uniforms (dimensions of u).
    std::vector<int> items;
    std::string probability;
    std::vector<int> dimensions;
    std::string sample;
    std::string measure;
    std::string densityAtSample;
    std::string density; // in the point x
    std::vector<std::string> inversePatterns;
    std::vector<std::vector<std::string>> preimages; // u_j in x, per preimage
    std::string pdf;                                 // guarded: 0 outside the image
    // Tables whose samples the map reads: "image warps u0, u1", in the branch's uniforms.
    std::vector<std::string> tables;
    // A vertex strategy's density where its ray reaches no surface: the ray direction's, at x.
    std::string environment;
};

std::string List(const std::vector<int>& v, const char* prefix) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) {
        s += (i ? ", " : "") + std::string(prefix) + std::to_string(v[i]);
    }
    return s;
}

// The derived expressions in one notation: `print` is symbolic::ToString or ToLatex, and
// `times` how a product of two printed factors is written.
using Notation = std::string (*)(symbolic::Expr);

Explanation Explain(const frontend::StrategyItem& s, const lower::LoweredStrategy& lowered,
                    std::size_t b, const symbolic::PdfForm& form, const std::string& location,
                    Notation ToString, const char* times) {
    const lower::LoweredBranch& branch = lowered.branches[b];
    std::vector<int> items;
    for (const lower::DiscreteChoice& c : branch.choices) {
        items.push_back(c.outcome);
    }
    symbolic::Context& ctx = branch.output->context();
    Explanation e{s.name.name,
                  location,
                  lowered.uniformCount,
                  items,
                  ToString(lower::ChoiceProbability(branch, ctx)),
                  branch.dimensions,
                  ToString(symbolic::Simplify(branch.output)),
                  MeasureName(form.density.measure),
                  ToString(form.density.atSample),
                  "",
                  form.inverse.patterns,
                  {},
                  ToString(form.pdf),
                  {},
                  ""};
    for (const lower::TableWarp& w : branch.warps) {
        std::vector<int> engine;
        for (int d = w.dimension; d < w.dimension + w.count; ++d) {
            engine.push_back(int(std::find(branch.dimensions.begin(), branch.dimensions.end(), d)
                                 - branch.dimensions.begin()));
        }
        e.tables.push_back(w.table + " warps " + List(engine, "u"));
    }
    // The density in the point: where the engine could not rewrite the Jacobian factor in x
    // alone, the (first) preimage is substituted for the uniforms.
    symbolic::Expr factor = form.density.factor;
    if (factor->uniformMask() != 0 && !form.inverse.preimages.empty()) {
        symbolic::Replacements atPreimage;
        const symbolic::Preimage& p = form.inverse.preimages.front();
        for (size_t j = 0; j < p.u.size(); ++j) {
            atPreimage.emplace(factor->context().Uniform(int(j)), p.u[j]);
        }
        factor = symbolic::Simplify(symbolic::Substitute(factor, atPreimage));
    }
    const bool plain = form.density.pointFactor->IsLiteral(symbolic::Rational(1));
    e.density =
        plain ? ToString(factor) : ToString(factor) + times + ToString(form.density.pointFactor);
    for (const symbolic::Preimage& p : form.inverse.preimages) {
        std::vector<std::string> u;
        for (symbolic::Expr uj : p.u) {
            u.push_back(ToString(uj));
        }
        e.preimages.push_back(std::move(u));
    }
    return e;
}

bool HasChoices(const std::vector<Explanation>& branches) {
    return branches.size() > 1 || !branches.front().items.empty();
}

void PrintText(const Explanation& e, std::ostream& out) {
    for (const std::string& t : e.tables) {
        out << "  table      " << t
            << ": the density below times the table's at the preimage's warped uniforms\n";
    }
    out << "  sample     " << e.sample << "\n";
    out << "  measure    " << e.measure << "\n";
    out << "  density    " << e.densityAtSample << "   (at the sample u)\n";
    out << "  inverse    " << e.preimages.size() << " preimage"
        << (e.preimages.size() == 1 ? "" : "s") << " of x";
    if (!e.inversePatterns.empty()) {
        out << "   (patterns:";
        for (const std::string& p : e.inversePatterns) {
            out << ' ' << p;
        }
        out << ')';
    }
    out << '\n';
    for (const auto& preimage : e.preimages) {
        for (size_t j = 0; j < preimage.size(); ++j) {
            out << "             u" << j << " = " << preimage[j] << '\n';
        }
    }
    // The guarded form (0 outside the image) is long; --format json has it.
    out << "  pdf(x)     " << e.density << "   (where x has a preimage; 0 elsewhere)\n";
    if (!e.environment.empty()) {
        out << "  no hit     " << e.environment
            << "   (solid angle: where the ray reaches no surface, the vertex at infinity in "
               "direction x)\n";
    }
}

// A strategy with choices: each branch's derivation after the items it takes. The sample and
// the preimages are in the branch's own uniforms u0, u1, ..., which stand for the dimensions
// listed; pdf(x) is the sum over the branches of probability * pdf.
void PrintText(const std::vector<Explanation>& branches, std::ostream& out) {
    const Explanation& first = branches.front();
    out << "strategy " << first.strategy << " (" << first.location << ")\n";
    std::vector<int> all;
    for (int i = 0; i < first.uniforms; ++i) {
        all.push_back(i);
    }
    out << "  uniforms   " << List(all, "u") << "\n";
    if (!HasChoices(branches)) {
        PrintText(first, out);
        return;
    }
    for (std::size_t b = 0; b < branches.size(); ++b) {
        const Explanation& e = branches[b];
        out << "  branch " << b + 1 << " of " << branches.size() << ": items " << List(e.items, "")
            << ", probability " << e.probability << "; its u0, u1, ... are "
            << List(e.dimensions, "u") << "\n";
        PrintText(e, out);
    }
    out << "  pdf(x)     the sum of probability * pdf(x) over the branches\n";
}

// A LaTeX fragment (an align* environment) with the derivation, for papers and notes.
void PrintLatex(const Explanation& e, std::ostream& out) {
    out << "% aethc explain: strategy " << e.strategy << " (" << e.location << "), " << e.measure
        << " measure\n\\begin{align*}\n";
    out << "  \\text{sample} &= " << e.sample << " \\\\\n";
    out << "  p(u) &= " << e.densityAtSample << " \\\\\n";
    for (size_t i = 0; i < e.preimages.size(); ++i) {
        for (size_t j = 0; j < e.preimages[i].size(); ++j) {
            out << "  u_{" << j << "} &= " << e.preimages[i][j] << " \\\\";
            out << (j + 1 == e.preimages[i].size() && e.preimages.size() > 1
                        ? "  % preimage " + std::to_string(i + 1) + "\n"
                        : "\n");
        }
    }
    out << "  p(x) &= " << e.density << "\n\\end{align*}\n";
}

void PrintLatex(const std::vector<Explanation>& branches, std::ostream& out) {
    for (std::size_t b = 0; b < branches.size(); ++b) {
        const Explanation& e = branches[b];
        if (HasChoices(branches)) {
            out << "% branch " << b + 1 << " of " << branches.size() << ": items "
                << List(e.items, "") << ", probability " << e.probability << "; u_0, u_1, ... are "
                << List(e.dimensions, "u") << "\n";
        }
        PrintLatex(e, out);
    }
}

std::string JsonList(const std::vector<int>& v) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) {
        s += (i ? ", " : "") + std::to_string(v[i]);
    }
    return s + "]";
}

// The derivation's fields, from "sample" to "pdf".
void PrintJsonFields(const Explanation& e, std::ostream& out) {
    using frontend::WriteJsonString;
    out << "\"sample\": ";
    WriteJsonString(e.sample, out);
    out << ", \"measure\": ";
    WriteJsonString(e.measure, out);
    out << ", \"density_at_sample\": ";
    WriteJsonString(e.densityAtSample, out);
    out << ", \"density\": ";
    WriteJsonString(e.density, out);
    out << ", \"inverse\": {\"patterns\": [";
    for (size_t i = 0; i < e.inversePatterns.size(); ++i) {
        out << (i ? ", " : "");
        WriteJsonString(e.inversePatterns[i], out);
    }
    out << "], \"preimages\": [";
    for (size_t i = 0; i < e.preimages.size(); ++i) {
        out << (i ? ", [" : "[");
        for (size_t j = 0; j < e.preimages[i].size(); ++j) {
            out << (j ? ", " : "");
            WriteJsonString(e.preimages[i][j], out);
        }
        out << ']';
    }
    out << "]}, \"pdf\": ";
    WriteJsonString(e.pdf, out);
    out << ", \"tables\": [";
    for (std::size_t i = 0; i < e.tables.size(); ++i) {
        out << (i ? ", " : "");
        WriteJsonString(e.tables[i], out);
    }
    out << "]";
}

// With choices, "branches" holds each branch's items, probability, dimensions and derivation.
void PrintJson(const std::vector<Explanation>& branches, std::ostream& out) {
    using frontend::WriteJsonString;
    const Explanation& first = branches.front();
    out << "{\"strategy\": ";
    WriteJsonString(first.strategy, out);
    out << ", \"location\": ";
    WriteJsonString(first.location, out);
    out << ", \"uniforms\": " << first.uniforms << ", ";
    if (!HasChoices(branches)) {
        PrintJsonFields(first, out);
        out << "}\n";
        return;
    }
    out << "\"branches\": [";
    for (std::size_t b = 0; b < branches.size(); ++b) {
        const Explanation& e = branches[b];
        out << (b ? ", " : "") << "{\"items\": " << JsonList(e.items) << ", \"probability\": ";
        WriteJsonString(e.probability, out);
        out << ", \"dimensions\": " << JsonList(e.dimensions) << ", ";
        PrintJsonFields(e, out);
        out << "}";
    }
    out << "]}\n";
}

} // namespace

std::string StrategyLocation(const frontend::StrategyItem& strategy,
                             const frontend::SourceFile& file) {
    const auto at = file.Position(strategy.range.begin.offset);
    return file.Name() + ":" + std::to_string(at.line);
}

void WriteExplanation(const lower::DerivedStrategy& derived, const std::string& location,
                      ExplanationFormat format, std::ostream& out) {
    const bool latex = format == ExplanationFormat::Latex;
    std::vector<Explanation> branches;
    for (std::size_t b = 0; b < derived.forms.size(); ++b) {
        branches.push_back(Explain(*derived.item, derived.lowered, b, derived.forms[b], location,
                                   latex ? symbolic::ToLatex : symbolic::ToString,
                                   latex ? " \\cdot " : " * "));
        if (b < derived.environments.size() && format == ExplanationFormat::Text) {
            branches.back().environment =
                Explain(*derived.item, derived.lowered, b, derived.environments[b], location,
                        symbolic::ToString, " * ")
                    .density;
        }
    }
    if (latex) {
        PrintLatex(branches, out);
    } else if (format == ExplanationFormat::Json) {
        PrintJson(branches, out);
    } else {
        PrintText(branches, out);
    }
}

} // namespace aether::driver
