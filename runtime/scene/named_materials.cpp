#include "scene/named_materials.h"

#include <array>
#include <utility>

namespace aether::rt {

namespace {

// Mitsuba's table (src/core/properties.h in 0.5, ior.h in 3.x): values at 20 degrees C, 589 nm.
constexpr std::array<std::pair<std::string_view, float>, 23> kDielectrics = {{
    {"vacuum", 1.0f},      {"helium", 1.00004f},         {"hydrogen", 1.00013f},
    {"air", 1.000277f},    {"carbon dioxide", 1.00045f}, {"water", 1.3330f},
    {"acetone", 1.36f},    {"ethanol", 1.361f},          {"carbon tetrachloride", 1.461f},
    {"glycerol", 1.4729f}, {"benzene", 1.501f},          {"silicone oil", 1.52045f},
    {"bromine", 1.661f},   {"water ice", 1.31f},         {"fused quartz", 1.458f},
    {"pyrex", 1.470f},     {"acrylic glass", 1.49f},     {"polypropylene", 1.49f},
    {"bk7", 1.5046f},      {"sodium chloride", 1.544f},  {"amber", 1.55f},
    {"pet", 1.5750f},      {"diamond", 2.419f},
}};

// Measured spectral data reduced to linear sRGB, for the conductors scenes use most.
struct NamedConductor {
    std::string_view name;
    ConductorIor ior;
};
constexpr std::array<NamedConductor, 5> kConductors = {{
    {"none", {Rgb(0), Rgb(1)}},
    {"Ag", {{0.155265f, 0.116723f, 0.138342f}, {4.82835f, 3.12225f, 2.14696f}}},
    {"Al", {{1.65746f, 0.880369f, 0.521229f}, {9.22387f, 6.26952f, 4.837f}}},
    {"Au", {{0.143119f, 0.374957f, 1.44248f}, {3.98316f, 2.38572f, 1.60322f}}},
    {"Cu", {{0.200438f, 0.924033f, 1.10221f}, {3.91295f, 2.45285f, 2.14219f}}},
}};

template <typename Table, typename Name>
std::string JoinNames(const Table& table, Name name) {
    std::string s;
    for (const auto& entry : table) {
        s += (s.empty() ? "" : ", ") + std::string(name(entry));
    }
    return s;
}

} // namespace

std::optional<float> DielectricIor(std::string_view name) {
    for (const auto& [key, ior] : kDielectrics) {
        if (key == name) {
            return ior;
        }
    }
    return std::nullopt;
}

std::optional<ConductorIor> ConductorPreset(std::string_view name) {
    for (const NamedConductor& c : kConductors) {
        if (c.name == name) {
            return c.ior;
        }
    }
    return std::nullopt;
}

std::string DielectricIorNames() {
    return JoinNames(kDielectrics, [](const auto& e) { return e.first; });
}

std::string ConductorPresetNames() {
    return JoinNames(kConductors, [](const NamedConductor& c) { return c.name; });
}

} // namespace aether::rt
