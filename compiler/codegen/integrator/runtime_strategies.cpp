#include "codegen/integrator/runtime_strategies.h"

#include <array>
#include <utility>

namespace aether::codegen {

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

std::string RuntimeStrategyEnumerator(RuntimeStrategy s) {
    return std::string("aether::rt::StrategyId::") + kStrategies[static_cast<size_t>(s)].second;
}

} // namespace aether::codegen
