#include "lower/runtime_strategies.h"

#include <array>
#include <utility>

namespace aether::lower {

namespace {

constexpr std::array<std::pair<const char*, const char*>, 4> kStrategies = {{
    {"sensor_position", "SensorPosition"},
    {"sensor_direction", "SensorDirection"},
    {"bsdf_bounce", "BsdfBounce"},
    {"emitter_direct", "EmitterDirect"},
}};

} // namespace

std::optional<RuntimeStrategy> FindRuntimeStrategy(const std::string& name) {
    for (size_t i = 0; i < kStrategies.size(); ++i) {
        if (name == kStrategies[i].first) {
            return static_cast<RuntimeStrategy>(i);
        }
    }
    return std::nullopt;
}

const char* RuntimeStrategyName(RuntimeStrategy s) {
    return kStrategies[static_cast<size_t>(s)].first;
}

const char* RuntimeStrategyIdentifier(RuntimeStrategy s) {
    return kStrategies[static_cast<size_t>(s)].second;
}

} // namespace aether::lower
