// Generated strategies (aethc compile of the standard library, f32) against the same closed
// forms written by hand (hand_written_sampling.cpp): one Sample and one PDF at the sampled
// point per iteration, over a fixed table of uniform samples. Report "generated / hand-written"
// time per pair for each strategy. The generated PDF is 0 wherever the strategy cannot
// produce the point; PDFOnSupport has the contract the hand-written densities have (the caller
// vouches for the point), so each strategy is measured with both.
#include "environment.h"
#include "hand_written_sampling.h"
#include "hemisphere.h"
#include "microfacet.h"
#include "triangle.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

namespace {

using aether::rt::Vec2f;
using aether::rt::Vec3f;
namespace gen = aeth::generated;
namespace hand = aether::bench;

const std::vector<Vec2f>& Uniforms() {
    static const std::vector<Vec2f> u = [] {
        std::mt19937 rng(5);
        std::uniform_real_distribution<float> d(0, 1);
        std::vector<Vec2f> v(4096);
        for (Vec2f& x : v) {
            x = {d(rng), d(rng)};
        }
        return v;
    }();
    return u;
}

const Vec3f kP0{0.3f, -1.2f, 2}, kP1{2.5f, 0.4f, 1.1f}, kP2{-0.7f, 1.9f, 3.3f};
constexpr float kAlpha = 0.3f;

template <class Pair>
void Run(benchmark::State& state, Pair pair) {
    const std::vector<Vec2f>& u = Uniforms();
    float sum = 0;
    for (auto _ : state) {
        for (const Vec2f& v : u) {
            sum += pair(v);
        }
        benchmark::DoNotOptimize(sum);
    }
    state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(u.size()));
}

void BM_CosineHemisphere_Generated(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleCosineHemisphere(u);
        return r.pdf + gen::CosineHemispherePDF(r.x);
    });
}
void BM_CosineHemisphere_GeneratedOnSupport(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleCosineHemisphere(u);
        return r.pdf + gen::CosineHemispherePDFOnSupport(r.x);
    });
}
void BM_CosineHemisphere_HandWritten(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = hand::SampleCosineHemisphere(u);
        return r.pdf + hand::CosineHemispherePDF(r.x);
    });
}
void BM_UniformTriangle_Generated(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleUniformTriangle(u, kP0, kP1, kP2);
        return r.pdf + gen::UniformTrianglePDF(r.x, kP0, kP1, kP2);
    });
}
void BM_UniformTriangle_GeneratedOnSupport(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleUniformTriangle(u, kP0, kP1, kP2);
        return r.pdf + gen::UniformTrianglePDFOnSupport(r.x, kP0, kP1, kP2);
    });
}
void BM_UniformTriangle_HandWritten(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = hand::SampleUniformTriangle(u, kP0, kP1, kP2);
        return r.pdf + hand::UniformTrianglePDF(r.x, kP0, kP1, kP2);
    });
}
void BM_UniformTriangle_HandWrittenChecked(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = hand::SampleUniformTriangle(u, kP0, kP1, kP2);
        return r.pdf + hand::UniformTrianglePDFChecked(r.x, kP0, kP1, kP2);
    });
}
void BM_BeckmannNormal_Generated(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleBeckmannNormal(u, kAlpha);
        return r.pdf + gen::BeckmannNormalPDF(r.x, kAlpha);
    });
}
void BM_BeckmannNormal_GeneratedOnSupport(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleBeckmannNormal(u, kAlpha);
        return r.pdf + gen::BeckmannNormalPDFOnSupport(r.x, kAlpha);
    });
}
void BM_BeckmannNormal_HandWritten(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = hand::SampleBeckmannNormal(u, kAlpha);
        return r.pdf + hand::BeckmannNormalPDF(r.x, kAlpha);
    });
}
void BM_GGXNormal_Generated(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleGgxNormal(u, kAlpha);
        return r.pdf + gen::GgxNormalPDF(r.x, kAlpha);
    });
}
void BM_GGXNormal_GeneratedOnSupport(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = gen::SampleGgxNormal(u, kAlpha);
        return r.pdf + gen::GgxNormalPDFOnSupport(r.x, kAlpha);
    });
}
void BM_GGXNormal_HandWritten(benchmark::State& s) {
    Run(s, [](Vec2f u) {
        const auto r = hand::SampleGGXNormal(u, kAlpha);
        return r.pdf + hand::GGXNormalPDF(r.x, kAlpha);
    });
}

// A 256 x 128 map: a sky gradient and a sun, times sin(theta), as a renderer builds it.
const aether::kernel::PiecewiseConstant2D<float>& Environment() {
    static const aether::kernel::PiecewiseConstant2D<float> table = [] {
        constexpr int nu = 256, nv = 128;
        std::vector<float> w;
        for (int j = 0; j < nv; ++j) {
            for (int i = 0; i < nu; ++i) {
                const float u = (float(i) + 0.5f) / nu, v = (float(j) + 0.5f) / nv;
                const float d2 = (u - 0.3f) * (u - 0.3f) + (v - 0.3f) * (v - 0.3f);
                w.push_back((1 + v + 50 * std::exp(-d2 / 0.001f)) * std::sin(3.14159265f * v));
            }
        }
        return aether::kernel::PiecewiseConstant2D<float>(w, nu, nv);
    }();
    return table;
}

void BM_Environment_Generated(benchmark::State& s) {
    const auto& table = Environment();
    Run(s, [&](Vec2f u) {
        const auto r = gen::SampleEnvironmentDirection(u, table);
        return r.pdf + gen::EnvironmentDirectionPDF(r.x, table);
    });
}
void BM_Environment_GeneratedOnSupport(benchmark::State& s) {
    const auto& table = Environment();
    Run(s, [&](Vec2f u) {
        const auto r = gen::SampleEnvironmentDirection(u, table);
        return r.pdf + gen::EnvironmentDirectionPDFOnSupport(r.x, table);
    });
}
void BM_Environment_HandWritten(benchmark::State& s) {
    const auto& table = Environment();
    Run(s, [&](Vec2f u) {
        const auto r = hand::SampleEnvironment(u, table);
        return r.pdf + hand::EnvironmentPDF(r.x, table);
    });
}

} // namespace

BENCHMARK(BM_CosineHemisphere_Generated);
BENCHMARK(BM_CosineHemisphere_GeneratedOnSupport);
BENCHMARK(BM_CosineHemisphere_HandWritten);
BENCHMARK(BM_UniformTriangle_Generated);
BENCHMARK(BM_UniformTriangle_GeneratedOnSupport);
BENCHMARK(BM_UniformTriangle_HandWritten);
BENCHMARK(BM_UniformTriangle_HandWrittenChecked);
BENCHMARK(BM_BeckmannNormal_Generated);
BENCHMARK(BM_BeckmannNormal_GeneratedOnSupport);
BENCHMARK(BM_BeckmannNormal_HandWritten);
BENCHMARK(BM_GGXNormal_Generated);
BENCHMARK(BM_GGXNormal_GeneratedOnSupport);
BENCHMARK(BM_GGXNormal_HandWritten);
BENCHMARK(BM_Environment_Generated);
BENCHMARK(BM_Environment_GeneratedOnSupport);
BENCHMARK(BM_Environment_HandWritten);
