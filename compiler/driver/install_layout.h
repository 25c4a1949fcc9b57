// Where an installed aethc finds what was installed with it: <prefix>/bin/aethc beside
// share/aether/stdlib/ (the standard library), include/aether/ (the runtime headers compiled
// integrators include) and lib/aether/aether_render.so (the renderer). An aethc in a build
// tree finds none of these beside it and uses the source and build trees it was configured
// with instead.
#pragma once

#include <filesystem>
#include <optional>

namespace aether::driver {

// The installation prefix, or nullopt when aethc does not run from an installation.
std::optional<std::filesystem::path> InstallPrefix();

} // namespace aether::driver
