#include "driver/module_search_path.h"

namespace aether::driver {

std::vector<std::string> ModuleSearchPath(const std::vector<std::string>& includeDirs) {
    std::vector<std::string> path = includeDirs;
    // Configured by CMake: the source tree for a build tree (`import stdlib.sampling.disk`
    // finds stdlib/sampling/disk.aeth there).
    path.emplace_back(AETHER_STDLIB_PARENT_DIR);
    return path;
}

} // namespace aether::driver
