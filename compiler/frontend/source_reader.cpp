#include "frontend/source_reader.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>

namespace aether::frontend {

const SourceFile* ReadSourceFile(const std::string& path, SourceManager& sources,
                                 DiagnosticEngine& diags) {
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        diags.ReportGlobal(DiagnosticKind::CannotReadFile,
                           "cannot read '" + path + "': it is a directory");
        return nullptr;
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        diags.ReportGlobal(DiagnosticKind::CannotReadFile,
                           "cannot read '" + path + "': " + std::strerror(errno));
        return nullptr;
    }
    const auto size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxSourceFileBytes) {
        diags.ReportGlobal(DiagnosticKind::FileTooLarge,
                           "'" + path + "' is larger than the limit of "
                               + std::to_string(kMaxSourceFileBytes >> 20)
                               + " MiB for a source file");
        return nullptr;
    }
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (in.bad()) {
        diags.ReportGlobal(DiagnosticKind::CannotReadFile, "cannot read '" + path + "'");
        return nullptr;
    }
    return &sources.AddFile(path, std::move(text));
}

} // namespace aether::frontend
