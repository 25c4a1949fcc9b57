// Derivation speed of the symbolic engine: the density, inverse and guarded pdf of every
// strategy of the catalogue (22 maps: hemisphere, disk, triangle, sphere, cosine, Phong,
// Blinn-Phong, cone, Beckmann and GGX normals, reflection and refraction, mixtures), each
// iteration in a fresh Context so that nothing is reused from hash-consing. Baseline: building
// the same forward maps without deriving. Report: derive time and derive / build.
#include "symbolic/catalog/strategies.h"
#include "symbolic/density.h"
#include "symbolic/ops.h"
#include "symbolic/pdf.h"

#include <benchmark/benchmark.h>

#include <stdexcept>

namespace {

using namespace aether::symbolic;

void BM_BuildStrategies(benchmark::State& state) {
    for (auto _ : state) {
        Context ctx;
        benchmark::DoNotOptimize(catalog::AllStrategies(ctx));
    }
}
BENCHMARK(BM_BuildStrategies)->Unit(benchmark::kMillisecond);

void BM_DeriveAllPdfs(benchmark::State& state) {
    for (auto _ : state) {
        Context ctx;
        for (const catalog::Strategy& s : catalog::AllStrategies(ctx)) {
            Result<PdfForm> pdf = DerivePdf(s.output, ctx.Parameter("x", s.output->shape()));
            if (!pdf) {
                state.SkipWithError(s.name.c_str());
                return;
            }
            benchmark::DoNotOptimize(pdf->pdf);
        }
    }
}
BENCHMARK(BM_DeriveAllPdfs)->Unit(benchmark::kMillisecond);

// The density alone (DeriveDensity), the part the refraction pattern shortens.
void BM_DeriveAllDensities(benchmark::State& state) {
    for (auto _ : state) {
        Context ctx;
        for (const catalog::Strategy& s : catalog::AllStrategies(ctx)) {
            Result<Density> d = DeriveDensity(s.output, ctx.Parameter("x", s.output->shape()));
            if (!d) {
                state.SkipWithError(s.name.c_str());
                return;
            }
            benchmark::DoNotOptimize(d->factor);
        }
    }
}
BENCHMARK(BM_DeriveAllDensities)->Unit(benchmark::kMillisecond);

} // namespace
