// The interface between `aethc render` and a compiled integrator: aethc generates C++ from an
// integrator written in the language, compiles it into a shared object and loads it; the
// object exports one C function, aether_integrator_plugin(), returning the table below. The
// host (aethc) loads the scene and owns the render loop; the plugin computes the radiance of
// one film sample. Both sides are compiled from the same runtime headers; kIntegratorAbiVersion
// changes whenever this table or a type it passes changes layout.
#pragma once

#include "math/rgb.h"
#include "math/vector.h"
#include "sampler/sampler.h"

#include <string>

namespace aether::rt {

struct RenderScene;
struct RenderControl;

inline constexpr int kIntegratorAbiVersion = 3;

// One parameter the integrator declares, e.g. `max_depth: int = 6`. The host reads it from the
// scene's <integrator> node (its Mitsuba name is the same), the command line may override it.
struct IntegratorParameterInfo {
    enum class Type { Int, Float, Bool };
    const char* name;
    Type type;
    double defaultValue;
};

struct IntegratorPlugin {
    int abiVersion; // kIntegratorAbiVersion of the headers the plugin was compiled against
    const char* name;
    int parameterCount;
    const IntegratorParameterInfo* parameters;
    // Whether the integrator records contributions with film.record: the host then gives it a
    // film of its own (RenderControl::records, film/record_film.h) and adds it to the image.
    bool records;
    // The integrator's state for one render of `scene`; values[i] is parameters[i]'s value.
    // Returns null and sets *error for a scene the integrator cannot render.
    void* (*create)(const RenderScene* scene, const double* values, std::string* error);
    void (*destroy)(void* state);
    // Radiance arriving through film position pFilm (pixels from the top-left corner) of
    // pixel (x, y), drawing its uniforms from `sampler`. Called from many threads at once.
    // Throws IntegratorError (integrator/path.h) for an error of the integrator program, and
    // RenderInterrupted once control->interrupted is set (control may be null).
    Rgb (*radiance)(const void* state, int x, int y, Vec2f pFilm, Sampler* sampler,
                    const RenderControl* control);
};

} // namespace aether::rt

extern "C" {
using AetherIntegratorPluginFunction = const aether::rt::IntegratorPlugin* (*)();
// The symbol every compiled integrator defines.
inline constexpr const char* kAetherIntegratorPluginSymbol = "aether_integrator_plugin";
}
