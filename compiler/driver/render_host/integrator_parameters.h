// The values of a compiled integrator's parameters for one render. The scene's <integrator>
// gives them by name (the names are Mitsuba's, e.g. max_depth) when it names this integrator;
// `--max-depth` overrides max_depth; the integrator's defaults fill in the rest. A parameter
// of the right integrator that is misspelt or unknown is an error at its line.
#pragma once

#include "integrator/plugin.h"
#include "scene/scene_description.h"

#include <optional>
#include <string>
#include <vector>

namespace aether::driver {

// values[i] is plugin.parameters[i]'s. Throws SceneError for a bad or unknown parameter in
// the scene and HostError for a --max-depth the integrator has no use for; warnings (a scene
// written for another integrator) are appended to `warnings`.
std::vector<double> ReadIntegratorParameters(const rt::IntegratorPlugin& plugin,
                                             const rt::IntegratorDesc& scene,
                                             std::optional<int> maxDepth,
                                             std::vector<std::string>& warnings);

} // namespace aether::driver
