// Linear-sRGB (Rec. 709 primaries) colour triples: reflectances, radiances, film values.
#pragma once

#include "math/vector.h"

namespace aether::rt {

struct Rgb {
    float r = 0, g = 0, b = 0;

    constexpr Rgb() = default;
    constexpr explicit Rgb(float v) : r(v), g(v), b(v) {}
    constexpr Rgb(float r_, float g_, float b_) : r(r_), g(g_), b(b_) {}

    constexpr float operator[](int i) const { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr float& operator[](int i) { return i == 0 ? r : (i == 1 ? g : b); }
    constexpr Rgb operator+(Rgb o) const { return {r + o.r, g + o.g, b + o.b}; }
    constexpr Rgb operator-(Rgb o) const { return {r - o.r, g - o.g, b - o.b}; }
    constexpr Rgb operator*(Rgb o) const { return {r * o.r, g * o.g, b * o.b}; }
    constexpr Rgb operator*(float s) const { return {r * s, g * s, b * s}; }
    constexpr Rgb operator/(float s) const { return *this * (1.0f / s); }
    constexpr Rgb& operator+=(Rgb o) { return *this = *this + o; }
    constexpr Rgb& operator*=(Rgb o) { return *this = *this * o; }
    constexpr Rgb& operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const Rgb&) const = default;

    constexpr bool IsBlack() const { return r == 0 && g == 0 && b == 0; }
    constexpr float MaxComponent() const { return Max(r, Max(g, b)); }
    // Rec. 709 relative luminance, the Y of CIE XYZ.
    constexpr float Luminance() const { return 0.212671f * r + 0.715160f * g + 0.072169f * b; }
};

constexpr Rgb operator*(float s, Rgb c) {
    return c * s;
}

} // namespace aether::rt
