// Where `import` looks for modules: the -I directories in order, then the directory that
// holds the standard library's `stdlib/` folder.
#pragma once

#include <string>
#include <vector>

namespace aether::driver {

std::vector<std::string> ModuleSearchPath(const std::vector<std::string>& includeDirs);

} // namespace aether::driver
