#include "driver/output_file.h"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace aether::driver {

std::optional<std::string> WriteFileAtomically(const std::string& path,
                                               const std::string& content) {
    // The process id keeps two concurrent writers (a parallel build) off each other's file.
    const std::string temporary = path + ".tmp" + std::to_string(::getpid());
    {
        std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
        if (!out) {
            return std::string(std::strerror(errno));
        }
        out << content;
        out.close();
        if (!out) {
            std::error_code ignored;
            std::filesystem::remove(temporary, ignored);
            return std::string("write failed");
        }
    }
    std::error_code ec;
    std::filesystem::rename(temporary, path, ec);
    if (ec) {
        const std::string reason = ec.message();
        std::filesystem::remove(temporary, ec);
        return reason;
    }
    return std::nullopt;
}

} // namespace aether::driver
