// The entry point of aether_render.so, which aethc finds with dlsym.
#include "driver/render_host/render_host.h"

extern "C" int aether_render(const aether::driver::RenderRequest& request, std::ostream& err) {
    return aether::driver::RunRender(request, err);
}
