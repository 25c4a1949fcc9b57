#include "driver/module_search_path.h"

#include "driver/install_layout.h"

namespace aether::driver {

std::vector<std::string> ModuleSearchPath(const std::vector<std::string>& includeDirs) {
    std::vector<std::string> path = includeDirs;
    // An installed aethc finds the standard library it was installed with; one in a build tree
    // finds the source tree's (configured by CMake), so `import stdlib.sampling.disk` finds
    // stdlib/sampling/disk.aeth.
    const auto prefix = InstallPrefix();
    path.push_back(prefix ? (*prefix / "share" / "aether").string()
                          : std::string(AETHER_STDLIB_PARENT_DIR));
    return path;
}

} // namespace aether::driver
