// aether-symbolic-pdf: the engine's densities and inverses of the strategy catalogue at points
// read from standard input, for checks against independent references (tests/symbolic).
//
//   sample NAME u0 u1     ->  x... pdf(x) density(u)   (x = f(u), pdf by DerivePdf, double)
//   point NAME x...       ->  k pdf pdf_float u... u_float...   (k: the preimage that passes
//                             the forward guard; the float columns evaluate its density and
//                             inverse in single precision at x rounded to float), or "none"
//   exprs NAME            ->  each preimage's density (in the point) and u_j, one per line as
//                             "density K TEXT" and "u K J TEXT", then "end"
//
// Every number is printed with 17 significant digits, so the double values round-trip.
#include "symbolic/catalog/strategies.h"
#include "symbolic/evaluate.h"
#include "symbolic/ops.h"
#include "symbolic/pdf.h"
#include "symbolic/printer.h"

#include <cstdio>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

using namespace aether::symbolic;

namespace {

struct Derived {
    catalog::Strategy strategy;
    PdfForm form;
};

int Components(Expr e) {
    return e->shape().IsScalar() ? 1 : e->shape().rows;
}

void Print(double x) {
    std::printf(" %.17g", x);
}

} // namespace

int main() {
    Context ctx;
    std::map<std::string, Derived> derived;
    for (catalog::Strategy& s : catalog::AllStrategies(ctx)) {
        Expr point = ctx.Parameter("x", s.output->shape());
        Result<PdfForm> form = DerivePdf(s.output, point);
        if (!form) {
            std::fprintf(stderr, "%s: %s\n", s.name.c_str(), form.error().message.c_str());
            return 1;
        }
        Derived d{s, *form};
        derived.emplace(s.name, std::move(d));
    }
    std::string line;
    while (std::getline(std::cin, line)) {
        std::istringstream in(line);
        std::string command;
        std::string name;
        in >> command >> name;
        auto it = derived.find(name);
        if (it == derived.end()) {
            std::fprintf(stderr, "unknown strategy '%s'\n", name.c_str());
            return 1;
        }
        Derived& d = it->second;
        Bindings b = d.strategy.bindings;
        std::printf("%s", name.c_str());
        if (command == "sample") {
            b.uniforms.resize(static_cast<std::size_t>(d.strategy.uniforms));
            for (double& u : b.uniforms) {
                in >> u;
            }
            const Value x = Evaluate(d.strategy.output, b);
            for (int i = 0; i < Components(d.strategy.output); ++i) {
                Print(x[i]);
            }
            b.parameters["x"] = x;
            Print(EvaluateScalar(d.form.pdf, b));
            Print(EvaluateScalar(d.form.density.atSample, b));
        } else if (command == "point") {
            Value x{d.strategy.output->shape(), {}};
            for (int i = 0; i < Components(d.strategy.output); ++i) {
                in >> x[i];
            }
            b.parameters["x"] = x;
            std::size_t k = 0;
            while (k < d.form.guards.size() && EvaluateScalar(d.form.guards[k], b) == 0) {
                ++k;
            }
            if (k == d.form.guards.size()) {
                std::printf(" none\n");
                continue;
            }
            std::printf(" %zu", k);
            const Preimage& p = d.form.inverse.preimages[k];
            Bindings at = b;
            for (Expr u : p.u) {
                at.uniforms.push_back(EvaluateScalar(u, b));
            }
            Expr density = d.form.densities[k];
            Print(EvaluateScalar(d.form.pdf, b));
            std::vector<double> uFloat;
            for (Expr u : p.u) {
                uFloat.push_back(static_cast<double>(EvaluateScalarFloat(u, b)));
            }
            Print(static_cast<double>(EvaluateScalarFloat(density, b)));
            for (double u : at.uniforms) {
                Print(u);
            }
            for (double u : uFloat) {
                Print(u);
            }
        } else if (command == "exprs") {
            std::printf("\n");
            for (std::size_t k = 0; k < d.form.inverse.preimages.size(); ++k) {
                std::printf("density %zu %s\n", k, ToString(d.form.densities[k]).c_str());
                const Preimage& p = d.form.inverse.preimages[k];
                for (std::size_t j = 0; j < p.u.size(); ++j) {
                    std::printf("u %zu %zu %s\n", k, j, ToString(p.u[j]).c_str());
                }
            }
            std::printf("end");
        } else {
            std::fprintf(stderr, "unknown command '%s'\n", command.c_str());
            return 1;
        }
        std::printf("\n");
    }
    return 0;
}
