// Versions of the libraries the runtime was built against, for `--version` output and bug reports.
#pragma once

#include <string>

namespace aether::rt {

// For example "Embree 3.13.5, OpenImageIO 2.4.7, oneTBB 2021.8.0".
std::string RuntimeLibraryVersions();

} // namespace aether::rt
