// What every material shares: the transport mode and the lobe flags.
#pragma once

#include <cstdint>

namespace aether::rt {

// Which quantity a path carries. Refraction scales radiance by the squared IOR ratio but not
// importance, so only transmissive materials look at it.
enum class TransportMode { Radiance, Importance };

// The lobes a material has. Specular lobes are Dirac deltas: Eval never reports them (it
// returns 0 in their direction), so a caller that sees Specular must sample them.
enum class BsdfFlags : std::uint8_t {
    None = 0,
    Reflection = 1 << 0,
    Transmission = 1 << 1,
    Diffuse = 1 << 2,
    Glossy = 1 << 3,
    Specular = 1 << 4,
};

constexpr BsdfFlags operator|(BsdfFlags a, BsdfFlags b) {
    return static_cast<BsdfFlags>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
constexpr bool HasFlag(BsdfFlags flags, BsdfFlags f) {
    return (static_cast<std::uint8_t>(flags) & static_cast<std::uint8_t>(f)) != 0;
}

} // namespace aether::rt
