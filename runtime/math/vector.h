// Small fixed-size vectors shared by the runtime and by code that aethc generates.
// Deliberately free of heavy includes: generated translation units include it too.
// Points, directions and normals are all Vec3f; the operation (Transform::ApplyPoint,
// ApplyVector, ApplyNormal) says which one a value is.
#pragma once

#include <cmath>

namespace aether::rt {

struct Vec2f {
    float x = 0, y = 0;

    constexpr Vec2f() = default;
    constexpr Vec2f(float x_, float y_) : x(x_), y(y_) {}

    constexpr float operator[](int i) const { return i == 0 ? x : y; }
    constexpr float& operator[](int i) { return i == 0 ? x : y; }
    constexpr Vec2f operator+(Vec2f b) const { return {x + b.x, y + b.y}; }
    constexpr Vec2f operator-(Vec2f b) const { return {x - b.x, y - b.y}; }
    constexpr Vec2f operator*(float s) const { return {x * s, y * s}; }
    constexpr bool operator==(const Vec2f&) const = default;
};

constexpr Vec2f operator*(float s, Vec2f v) {
    return v * s;
}

struct Vec3f {
    float x = 0, y = 0, z = 0;

    constexpr Vec3f() = default;
    constexpr Vec3f(float x_, float y_, float z_) : x(x_), y(y_), z(z_) {}

    constexpr float operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr float& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }
    constexpr Vec3f operator+(Vec3f b) const { return {x + b.x, y + b.y, z + b.z}; }
    constexpr Vec3f operator-(Vec3f b) const { return {x - b.x, y - b.y, z - b.z}; }
    constexpr Vec3f operator-() const { return {-x, -y, -z}; }
    constexpr Vec3f operator*(float s) const { return {x * s, y * s, z * s}; }
    constexpr Vec3f operator/(float s) const { return *this * (1.0f / s); }
    constexpr Vec3f& operator+=(Vec3f b) { return *this = *this + b; }
    constexpr Vec3f& operator-=(Vec3f b) { return *this = *this - b; }
    constexpr Vec3f& operator*=(float s) { return *this = *this * s; }
    constexpr bool operator==(const Vec3f&) const = default;
};

constexpr Vec3f operator*(float s, Vec3f v) {
    return v * s;
}
// Component-wise product, e.g. for scale factors.
constexpr Vec3f Mul(Vec3f a, Vec3f b) {
    return {a.x * b.x, a.y * b.y, a.z * b.z};
}
constexpr float Dot(Vec3f a, Vec3f b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline float AbsDot(Vec3f a, Vec3f b) {
    return std::abs(Dot(a, b));
}
constexpr Vec3f Cross(Vec3f a, Vec3f b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
constexpr float LengthSquared(Vec3f v) {
    return Dot(v, v);
}
inline float Length(Vec3f v) {
    return std::sqrt(Dot(v, v));
}
inline Vec3f Normalize(Vec3f v) {
    return v * (1.0f / Length(v));
}
inline float Distance(Vec3f a, Vec3f b) {
    return Length(a - b);
}
// Ternaries rather than std::min/max keep <algorithm> out of generated code.
constexpr float Min(float a, float b) {
    return b < a ? b : a;
}
constexpr float Max(float a, float b) {
    return a < b ? b : a;
}
constexpr Vec3f Min(Vec3f a, Vec3f b) {
    return {Min(a.x, b.x), Min(a.y, b.y), Min(a.z, b.z)};
}
constexpr Vec3f Max(Vec3f a, Vec3f b) {
    return {Max(a.x, b.x), Max(a.y, b.y), Max(a.z, b.z)};
}
inline Vec3f Abs(Vec3f v) {
    return {std::abs(v.x), std::abs(v.y), std::abs(v.z)};
}
constexpr float MaxComponent(Vec3f v) {
    return Max(v.x, Max(v.y, v.z));
}
// v flipped, if needed, into the hemisphere around `ref`.
constexpr Vec3f FaceForward(Vec3f v, Vec3f ref) {
    return Dot(v, ref) < 0 ? -v : v;
}

} // namespace aether::rt
