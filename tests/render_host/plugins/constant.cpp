// A hand-written integrator plugin for the tests of `aethc render`'s host, in place of one
// generated from the language: radiance (r, x, y) for a sample of pixel (x, y), r a parameter,
// so that an image shows which pixel each value was computed for. Its one call of a runtime
// function defined out of line (PointError) must be resolved, when the plugin is loaded,
// against the process that loads it. `delay_us` makes every sample take that long, for
// renders that are still running when they are interrupted; such a render says on stderr when
// its first sample is taken.
#include "integrator/plugin.h"
#include "integrator/render_scene.h"
#include "raycast/visibility.h"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <thread>

namespace {

using namespace aether::rt;

const IntegratorParameterInfo kParameters[] = {
    {"max_depth", IntegratorParameterInfo::Type::Int, 5},
    {"radiance", IntegratorParameterInfo::Type::Float, 0.5},
    {"delay_us", IntegratorParameterInfo::Type::Int, 0},
};

struct State {
    float radiance;
    int delayMicroseconds;
    mutable std::atomic<bool> started{false};
};

void* Create(const RenderScene* scene, const double* values, std::string* error) {
    if (values[1] < 0) {
        *error = "radiance must not be negative";
        return nullptr;
    }
    if (scene && scene->width <= 0) {
        *error = "the film is empty";
        return nullptr;
    }
    return new State{static_cast<float>(values[1]), static_cast<int>(values[2])};
}

void Destroy(void* state) {
    delete static_cast<State*>(state);
}

Rgb Radiance(const void* opaque, int x, int y, Vec2f, Sampler*, const RenderControl*) {
    const State& state = *static_cast<const State*>(opaque);
    if (state.delayMicroseconds > 0) {
        if (!state.started.exchange(true)) {
            std::fputs("constant: first sample\n", stderr);
            std::fflush(stderr);
        }
        std::this_thread::sleep_for(std::chrono::microseconds(state.delayMicroseconds));
    }
    // 2^-17 of the largest coordinate: exactly 1 here.
    const float one = PointError(Vec3f(131072.0f, 0.0f, 0.0f)).x;
    return {state.radiance * one, static_cast<float>(x), static_cast<float>(y)};
}

const IntegratorPlugin kPlugin = {
    kIntegratorAbiVersion, "constant", 3, kParameters, false, Create, Destroy, Radiance};

} // namespace

extern "C" const aether::rt::IntegratorPlugin* aether_integrator_plugin() {
    return &kPlugin;
}
