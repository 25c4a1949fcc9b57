// render-plugin: `aethc render` with a hand-written integrator plugin (C++) in place of one
// generated from the language, through the same renderer module aethc loads. It tests the
// renderer's side of `aethc render` on its own.
// Usage: render-plugin PLUGIN.cpp --scene SCENE.xml -o IMAGE... [--spp N] [--max-depth D]
//                      [--threads T] [--resolution WxH] [--save-partial]
#include "driver/internal_error.h"
#include "driver/render_module.h"

#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace {

int Usage() {
    std::cerr << "usage: render-plugin PLUGIN.cpp --scene SCENE.xml -o IMAGE... [--spp N] "
                 "[--max-depth D] [--threads T] [--resolution WxH] [--save-partial]\n";
    return 2;
}

int Run(int argc, char** argv) {
    using namespace aether::driver;
    if (argc < 2) {
        return Usage();
    }
    std::ifstream in(argv[1], std::ios::binary);
    const std::string source{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (!in || source.empty()) {
        std::cerr << "render-plugin: cannot read " << argv[1] << "\n";
        return 2;
    }
    RenderRequest request;
    request.pluginSource = [&] { return std::optional<std::string>(source); };
    request.runtimeIncludeDir = RuntimeIncludeDir();
    for (int i = 2; i < argc; ++i) {
        const std::string flag = argv[i];
        if (flag == "--save-partial") {
            request.savePartial = true;
            continue;
        }
        if (i + 1 == argc) {
            return Usage();
        }
        const std::string value = argv[++i];
        if (flag == "--scene") {
            request.scene = value;
        } else if (flag == "-o") {
            request.outputs.push_back(value);
        } else if (flag == "--spp") {
            request.spp = std::stoi(value);
        } else if (flag == "--max-depth") {
            request.maxDepth = std::stoi(value);
        } else if (flag == "--threads") {
            request.threads = std::stoi(value);
        } else if (flag == "--resolution") {
            request.width = std::stoi(value);
            request.height = std::stoi(value.substr(value.find('x') + 1));
        } else {
            return Usage();
        }
    }
    if (request.scene.empty() || request.outputs.empty()) {
        return Usage();
    }
    return LoadRenderModule()(request, std::cerr);
}

} // namespace

int main(int argc, char** argv) {
    return aether::driver::RunGuarded([&] { return Run(argc, argv); }, std::cerr);
}
