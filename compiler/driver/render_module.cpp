#include "driver/render_module.h"

#include "driver/install_layout.h"

#include <dlfcn.h>

#include <stdexcept>

namespace aether::driver {

AetherRenderFunction LoadRenderModule() {
    const auto prefix = InstallPrefix();
    const std::string path = prefix ? (*prefix / AETHER_INSTALLED_RENDER_MODULE).string()
                                    : std::string(AETHER_BUILD_RENDER_MODULE);
    // RTLD_GLOBAL: the integrator loaded next resolves its calls of runtime functions here.
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_GLOBAL);
    if (!handle) {
        throw std::runtime_error("cannot load the renderer: " + std::string(dlerror()));
    }
    const auto render = reinterpret_cast<AetherRenderFunction>(dlsym(handle, kAetherRenderSymbol));
    if (!render) {
        throw std::runtime_error("the renderer " + path + " does not define "
                                 + kAetherRenderSymbol);
    }
    return render;
}

std::string RuntimeIncludeDir() {
    const auto prefix = InstallPrefix();
    return prefix ? (*prefix / AETHER_INSTALLED_RUNTIME_HEADERS).string()
                  : std::string(AETHER_BUILD_RUNTIME_HEADERS);
}

} // namespace aether::driver
