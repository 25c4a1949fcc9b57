// Finding and loading aether_render.so, the renderer `aethc render` runs (see
// render_host/render_host.h), and the runtime headers compiled integrators include.
#pragma once

#include "driver/render_host/render_host.h"

#include <string>

namespace aether::driver {

// Loads the renderer once; its symbols become visible to the integrators it loads. Throws
// std::runtime_error when it cannot be loaded (a broken installation).
AetherRenderFunction LoadRenderModule();

// The directory that holds integrator/plugin.h and the other runtime headers.
std::string RuntimeIncludeDir();

} // namespace aether::driver
