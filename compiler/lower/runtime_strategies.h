// The strategies the runtime implements (runtime/integrator/path.h, StrategyId), by the names
// stdlib/path/strategies.aeth declares them under.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

namespace aether::lower {

enum class RuntimeStrategy { SensorPosition, SensorDirection, BsdfBounce, EmitterDirect };

std::optional<RuntimeStrategy> FindRuntimeStrategy(const std::string& name);

// A slot's strategy: one the runtime implements, or the integrator's vertex strategy number
// `generated` written in the language (ir::Integrator::vertexStrategies), compiled with it.
struct SlotStrategy {
    SlotStrategy(RuntimeStrategy r = RuntimeStrategy::SensorPosition) : runtime(r) {}
    static SlotStrategy Generated(int k) {
        SlotStrategy s;
        s.generated = k;
        return s;
    }
    bool IsGenerated() const { return generated >= 0; }
    bool operator==(const SlotStrategy&) const = default;

    RuntimeStrategy runtime;
    int generated = -1;
};

// The most candidate paths one combine<h>(...) takes (runtime/integrator/combine.h,
// kMaxCombineCandidates; a plugin with more does not compile).
inline constexpr size_t kMaxCombineCandidates = 64;
// The language's name ("bsdf_bounce") and the runtime's StrategyId enumerator ("BsdfBounce").
const char* RuntimeStrategyName(RuntimeStrategy s);
const char* RuntimeStrategyIdentifier(RuntimeStrategy s);

} // namespace aether::lower
