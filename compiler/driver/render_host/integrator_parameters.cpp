#include "driver/render_host/integrator_parameters.h"

#include "driver/render_host/host_error.h"
#include "scene/scene_loader.h"

#include <algorithm>
#include <string>
#include <string_view>

namespace aether::driver {

namespace {

using Info = rt::IntegratorParameterInfo;

constexpr std::string_view kMaxDepth = "max_depth";

double Read(const Info& info, rt::NodeReader* reader) {
    if (!reader) {
        return info.defaultValue;
    }
    if (info.name == kMaxDepth && info.type == Info::Type::Int) {
        return rt::ReadMaxDepth(*reader, static_cast<int>(info.defaultValue));
    }
    switch (info.type) {
    case Info::Type::Int:
        return static_cast<double>(
            reader->Integer(info.name, static_cast<int64_t>(info.defaultValue)));
    case Info::Type::Float:
        return reader->Float(info.name, static_cast<float>(info.defaultValue));
    case Info::Type::Bool:
        return reader->Boolean(info.name, info.defaultValue != 0) ? 1 : 0;
    }
    return info.defaultValue;
}

} // namespace

std::vector<double> ReadIntegratorParameters(const rt::IntegratorPlugin& plugin,
                                             const rt::IntegratorDesc& scene,
                                             std::optional<int> maxDepth,
                                             std::vector<std::string>& warnings) {
    const bool hasMaxDepth =
        std::any_of(plugin.parameters, plugin.parameters + plugin.parameterCount,
                    [](const Info& info) { return info.name == kMaxDepth; });
    if (maxDepth && !hasMaxDepth) {
        throw HostError("--max-depth: the integrator '" + std::string(plugin.name)
                        + "' has no max_depth parameter");
    }
    const rt::SceneNode* node = scene.node.get();
    // A scene written for another integrator says nothing about this one's parameters.
    if (node && node->type != plugin.name) {
        warnings.push_back(node->where.ToString() + ": warning: the scene's integrator is '"
                           + node->type + "', not '" + plugin.name
                           + "': its parameters are not used");
        node = nullptr;
    }
    std::optional<rt::NodeReader> reader;
    if (node) {
        reader.emplace(*node, warnings);
    }
    std::vector<double> values;
    for (int i = 0; i < plugin.parameterCount; ++i) {
        const Info& info = plugin.parameters[i];
        values.push_back(Read(info, reader ? &*reader : nullptr));
        if (info.name == kMaxDepth && maxDepth) {
            values.back() = *maxDepth;
        }
    }
    if (reader) {
        reader->Finish();
    }
    return values;
}

} // namespace aether::driver
