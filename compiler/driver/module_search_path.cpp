#include "driver/module_search_path.h"

#include <filesystem>
#include <system_error>

namespace aether::driver {

namespace {

// The installed layout: <prefix>/bin/aethc and <prefix>/share/aether/stdlib/.
std::string InstalledStdlibParent() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return {};
    }
    const std::filesystem::path parent = exe.parent_path().parent_path() / "share" / "aether";
    return std::filesystem::is_directory(parent / "stdlib", ec) ? parent.string() : std::string();
}

} // namespace

std::vector<std::string> ModuleSearchPath(const std::vector<std::string>& includeDirs) {
    std::vector<std::string> path = includeDirs;
    // An installed aethc finds the standard library it was installed with; one in a build tree
    // finds the source tree's (configured by CMake), so `import stdlib.sampling.disk` finds
    // stdlib/sampling/disk.aeth.
    const std::string installed = InstalledStdlibParent();
    path.push_back(installed.empty() ? std::string(AETHER_STDLIB_PARENT_DIR) : installed);
    return path;
}

} // namespace aether::driver
