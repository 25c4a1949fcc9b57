#include "driver/render_host/integrator_library.h"

#include <dlfcn.h>

#include <stdexcept>
#include <string>

namespace aether::driver {

IntegratorLibrary::IntegratorLibrary(const std::filesystem::path& path) {
    handle_ = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle_) {
        throw std::runtime_error("cannot load the compiled integrator: " + std::string(dlerror()));
    }
    try {
        const auto entry = reinterpret_cast<AetherIntegratorPluginFunction>(
            dlsym(handle_, kAetherIntegratorPluginSymbol));
        if (!entry) {
            throw std::runtime_error("the compiled integrator " + path.string()
                                     + " does not define " + kAetherIntegratorPluginSymbol);
        }
        plugin_ = entry();
        if (!plugin_) {
            throw std::runtime_error("the compiled integrator " + path.string()
                                     + " returned no plugin table");
        }
        if (plugin_->abiVersion != rt::kIntegratorAbiVersion) {
            throw std::runtime_error("the compiled integrator " + path.string()
                                     + " has ABI version " + std::to_string(plugin_->abiVersion)
                                     + ", this renderer expects "
                                     + std::to_string(rt::kIntegratorAbiVersion));
        }
    } catch (...) {
        dlclose(handle_);
        throw;
    }
}

IntegratorLibrary::~IntegratorLibrary() {
    dlclose(handle_);
}

} // namespace aether::driver
