// Spectral values in a scene file, converted to linear sRGB the way Mitsuba's RGB modes do:
// the piecewise-linear spectrum (zero outside its wavelength range) is integrated against the
// CIE 1931 colour-matching functions over 360-830 nm, normalized so that a constant spectrum of 1
// has luminance Y = 1, and mapped from XYZ to linear sRGB. Reflectances are clamped to [0, 1],
// emission to >= 0. (Mitsuba 3.5 and later weight reflectance spectra by D65 instead; the
// values here are those of the Mitsuba versions that Yotsuba's and mi.cornell_box()'s colours
// come from.)
#pragma once

#include "math/rgb.h"

#include <span>

namespace aether::rt {

struct SpectrumToRgbResult {
    Rgb rgb;
    bool clamped = false; // the colour left the gamut (see above) and was clamped
};

// `wavelengths` (nm) strictly increasing, same length as `values`, at least two entries.
SpectrumToRgbResult SpectrumToRgb(std::span<const float> wavelengths, std::span<const float> values,
                                  bool bounded);

} // namespace aether::rt
