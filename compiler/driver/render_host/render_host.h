// The renderer behind `aethc render`, built as a module of its own (aether_render.so) that aethc
// loads only for that command: it links the whole runtime, with OpenImageIO and everything
// that library loads, which would otherwise slow the start of every aethc command. The module
// exports every runtime function, so the compiled integrator it loads in turn resolves its
// calls of them against it. aethc parses the command line and checks the program; the module
// loads the scene, compiles and loads the integrator, renders and writes the images.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace aether::driver {

struct RenderRequest {
    // The integrator's plugin source (C++), asked for once the scene has loaded; nullopt when
    // the integrator cannot be translated, which the function has reported.
    std::function<std::optional<std::string>()> pluginSource;
    std::string scene;
    std::vector<std::string> outputs; // images, format by extension
    // Unset: the scene's settings.
    std::optional<int> spp;
    std::optional<int> maxDepth;
    std::optional<uint64_t> seed;
    int width = 0, height = 0; // 0: the film's
    int threads = 0;           // 0: all cores
    // On SIGINT, write the image rendered so far rather than nothing.
    bool savePartial = false;
    // Embree's fast traversal instead of the robust one (rt::Traversal).
    bool fastTraversal = false;
    // Images of each pixel's standard error (of its mean over its samples), if any.
    std::vector<std::string> stderrOutputs;
    std::vector<std::string> compiler; // the C++ compiler's command; empty: $CXX, else c++
    std::string runtimeIncludeDir;     // the headers the plugin includes
    std::filesystem::path cacheDir;    // empty: DefaultIntegratorCacheDir()
};

// Renders and returns aethc's exit code (ExitCode, or 130 after SIGINT); errors in the input
// are reported on `err`, bugs thrown.
int RunRender(const RenderRequest& request, std::ostream& err);

} // namespace aether::driver

extern "C" {
// What aether_render.so exports: RunRender.
using AetherRenderFunction = int (*)(const aether::driver::RenderRequest& request,
                                     std::ostream& err);
inline constexpr const char* kAetherRenderSymbol = "aether_render";
}
