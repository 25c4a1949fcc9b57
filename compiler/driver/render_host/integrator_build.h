// Compiling the C++ that aethc generates for an integrator into a shared object with the
// system C++ compiler, cached by content hash. The key covers everything the object depends
// on: the source, the compiler command, what the compiler says its version is, the flags, the
// contents of the runtime headers the source includes and aethc's version; a cached object is
// used as it is, so a second render of the same integrator compiles nothing. Objects are
// compiled under a temporary name in the cache and renamed into place, which keeps concurrent
// aethc processes from ever loading half an object.
#pragma once

#include "driver/render_host/host_error.h"

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace aether::driver {

// Where compiled integrators are kept: $XDG_CACHE_HOME/aether/integrators, else
// $HOME/.cache/aether/integrators (the XDG base directory specification).
std::filesystem::path DefaultIntegratorCacheDir();

struct IntegratorToolchain {
    std::vector<std::string> compiler; // the command and any leading arguments
    std::string runtimeIncludeDir;     // holds integrator/plugin.h and the headers it includes
    std::filesystem::path cacheDir;

    // $CXX split at spaces (CXX="ccache g++" works), else c++.
    static std::vector<std::string> CompilerFromEnvironment();
};

struct BuiltIntegrator {
    std::filesystem::path library; // the shared object, in the cache
    bool fromCache = false;        // found there rather than compiled now
};

// `progress` (may be null) gets a line before the compiler runs. A compiler that cannot be run
// or a cache that cannot be written is a HostError; a source the compiler rejects is aethc's bug
// (generated code always compiles), thrown as std::runtime_error with the compiler's first lines
// and the name of the source, which is kept in the cache for inspection.
BuiltIntegrator BuildIntegrator(const std::string& source, const IntegratorToolchain& toolchain,
                                std::ostream* progress);

} // namespace aether::driver
