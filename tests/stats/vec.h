// Tiny double-precision vectors, so the harness depends on nothing but the standard library.
#pragma once

#include <cmath>

namespace aether::stats {

struct Vec2d {
    double x = 0, y = 0;
};

struct Vec3d {
    double x = 0, y = 0, z = 0;
};

inline Vec2d operator+(Vec2d a, Vec2d b) {
    return {a.x + b.x, a.y + b.y};
}
inline Vec2d operator-(Vec2d a, Vec2d b) {
    return {a.x - b.x, a.y - b.y};
}
inline Vec2d operator*(double s, Vec2d a) {
    return {s * a.x, s * a.y};
}

inline Vec3d operator+(Vec3d a, Vec3d b) {
    return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3d operator-(Vec3d a, Vec3d b) {
    return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3d operator-(Vec3d a) {
    return {-a.x, -a.y, -a.z};
}
inline Vec3d operator*(double s, Vec3d a) {
    return {s * a.x, s * a.y, s * a.z};
}

inline double Dot(Vec3d a, Vec3d b) {
    return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3d Cross(Vec3d a, Vec3d b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double Length(Vec3d a) {
    return std::sqrt(Dot(a, a));
}
inline Vec3d Normalize(Vec3d a) {
    return (1 / Length(a)) * a;
}

inline bool IsFinite(Vec2d a) {
    return std::isfinite(a.x) && std::isfinite(a.y);
}
inline bool IsFinite(Vec3d a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

} // namespace aether::stats
