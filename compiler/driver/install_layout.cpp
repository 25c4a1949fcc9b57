#include "driver/install_layout.h"

#include <system_error>

namespace aether::driver {

std::optional<std::filesystem::path> InstallPrefix() {
    std::error_code ec;
    const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec) {
        return std::nullopt;
    }
    const std::filesystem::path prefix = exe.parent_path().parent_path();
    if (!std::filesystem::is_directory(prefix / "share" / "aether" / "stdlib", ec)) {
        return std::nullopt;
    }
    return prefix;
}

} // namespace aether::driver
