// Small fixed-size vectors shared by the runtime and by code that aethc generates.
// Deliberately free of heavy includes: generated translation units include it too.
#pragma once

#include <cmath>

namespace aether::rt {

struct Vec3f {
    float x = 0, y = 0, z = 0;

    constexpr Vec3f() = default;
    constexpr Vec3f(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}

    constexpr Vec3f operator+(Vec3f b) const { return {x + b.x, y + b.y, z + b.z}; }
    constexpr Vec3f operator-(Vec3f b) const { return {x - b.x, y - b.y, z - b.z}; }
    constexpr Vec3f operator-() const { return {-x, -y, -z}; }
    constexpr Vec3f operator*(float s) const { return {x * s, y * s, z * s}; }
    constexpr bool operator==(const Vec3f&) const = default;
};

constexpr Vec3f operator*(float s, Vec3f v) {
    return v * s;
}
constexpr float Dot(Vec3f a, Vec3f b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3f Cross(Vec3f a, Vec3f b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline float Length(Vec3f v) {
    return std::sqrt(Dot(v, v));
}
inline Vec3f Normalize(Vec3f v) {
    return v * (1.0f / Length(v));
}

} // namespace aether::rt
