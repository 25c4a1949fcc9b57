// Front-end speed: lexing, parsing and semantic analysis of a generated 10 000-line module,
// against a baseline that only scans the same bytes for newlines (the floor of any pass over
// the text). Report: "check / scan" and the absolute time per module.
#include "sema/check.h"
#include "sema/module_loader.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

namespace {

// 10 000 lines: 1000 strategies of 10 lines each, like the standard library's samplers.
std::string MakeModule() {
    std::string text;
    for (int i = 0; i < 1000; ++i) {
        const std::string n = std::to_string(i);
        text += "/// Sampler number " + n
                + ".\n"
                  "strategy sampler_"
                + n
                + "(roughness: float, wo: vec3) -> vec3 {\n"
                  "    let u = uniform2();\n"
                  "    let r = sqrt(u.x) * roughness;\n"
                  "    let phi = 2 * pi * u.y + "
                + n
                + ".5;\n"
                  "    let z = sqrt(max(0, 1 - r * r));\n"
                  "    let h = normalize(vec3(r * cos(phi), r * sin(phi), z));\n"
                  "    let wi = 2 * dot(wo, h) * h - wo;\n"
                  "    return if wi.z > 0 { wi } else { -wi };\n"
                  "}\n";
    }
    return text;
}

void BM_CheckModule10kLines(benchmark::State& state) {
    const std::string text = MakeModule();
    for (auto _ : state) {
        aether::frontend::SourceManager sources;
        aether::frontend::DiagnosticEngine diags;
        const auto program = aether::sema::LoadSource("bench.aeth", text, sources, diags);
        aether::sema::CheckProgram(program, diags);
        if (diags.ErrorCount() != 0) {
            state.SkipWithError("the generated module does not check");
        }
        benchmark::DoNotOptimize(program.modules.size());
    }
    state.SetBytesProcessed(int64_t(state.iterations() * text.size()));
}

void BM_ScanBytes10kLines(benchmark::State& state) {
    const std::string text = MakeModule();
    for (auto _ : state) {
        benchmark::DoNotOptimize(std::count(text.begin(), text.end(), '\n'));
    }
    state.SetBytesProcessed(int64_t(state.iterations() * text.size()));
}

} // namespace

BENCHMARK(BM_CheckModule10kLines)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ScanBytes10kLines)->Unit(benchmark::kMillisecond);
