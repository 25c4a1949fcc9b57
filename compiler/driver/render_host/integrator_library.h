// A compiled integrator loaded into the process: the shared object opened with every symbol
// bound at once (a missing runtime function fails here, not in the middle of a render) and
// kept private to it, its plugin table found and its ABI version checked.
#pragma once

#include "integrator/plugin.h"

#include <filesystem>

namespace aether::driver {

class IntegratorLibrary {
public:
    // Throws std::runtime_error: the object was compiled by aethc moments ago or taken from
    // its cache, so one that does not load is aethc's bug.
    explicit IntegratorLibrary(const std::filesystem::path& path);
    ~IntegratorLibrary();
    IntegratorLibrary(const IntegratorLibrary&) = delete;
    IntegratorLibrary& operator=(const IntegratorLibrary&) = delete;

    const rt::IntegratorPlugin& Plugin() const { return *plugin_; }

private:
    void* handle_ = nullptr;
    const rt::IntegratorPlugin* plugin_ = nullptr;
};

} // namespace aether::driver
