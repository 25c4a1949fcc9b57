// Mitsuba's named material presets: indices of refraction of dielectrics ("bk7", "water", ...)
// and complex indices of refraction of conductors ("Au", "Cu", ...), as RGB.
#pragma once

#include "math/rgb.h"

#include <optional>
#include <string>
#include <string_view>

namespace aether::rt {

std::optional<float> DielectricIor(std::string_view name);

struct ConductorIor {
    Rgb eta, k;
};
// "none" is Mitsuba's ideal mirror (eta 0, k 1).
std::optional<ConductorIor> ConductorPreset(std::string_view name);

// Comma-separated preset names, for error messages.
std::string DielectricIorNames();
std::string ConductorPresetNames();

} // namespace aether::rt
