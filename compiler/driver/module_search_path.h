// Where `import` looks for modules: the -I directories in order, then the directory that
// holds the standard library's `stdlib/` folder (share/aether beside an installed aethc's bin/,
// else the source tree it was built from).
#pragma once

#include <string>
#include <vector>

namespace aether::driver {

std::vector<std::string> ModuleSearchPath(const std::vector<std::string>& includeDirs);

} // namespace aether::driver
