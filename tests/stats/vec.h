// Tiny double-precision vectors, so the harness depends on nothing but the standard library.
#pragma once

#include <array>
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

// Columns of an orthonormal frame whose third column is the unit vector n (Duff et al. 2017).
inline std::array<Vec3d, 3> FrameAbout(Vec3d n) {
    const double sign = std::copysign(1.0, n.z), a = -1 / (sign + n.z), b = n.x * n.y * a;
    return {Vec3d{1 + sign * n.x * n.x * a, sign * b, -sign * n.x},
            Vec3d{b, sign + n.y * n.y * a, -n.y}, n};
}

inline bool IsFinite(Vec2d a) {
    return std::isfinite(a.x) && std::isfinite(a.y);
}
inline bool IsFinite(Vec3d a) {
    return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

} // namespace aether::stats
