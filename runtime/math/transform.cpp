#include "math/transform.h"

#include <cmath>
#include <numbers>
#include <utility>

namespace aether::rt {

Mat4f operator*(const Mat4f& a, const Mat4f& b) {
    Mat4f r;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            r.m[i][j] = a.m[i][0] * b.m[0][j] + a.m[i][1] * b.m[1][j] + a.m[i][2] * b.m[2][j]
                        + a.m[i][3] * b.m[3][j];
        }
    }
    return r;
}

Mat4f Transpose(const Mat4f& a) {
    Mat4f r;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            r.m[i][j] = a.m[j][i];
        }
    }
    return r;
}

std::optional<Mat4f> Inverse(const Mat4f& a) {
    // Double precision: scene matrices (lookat with large coordinates) lose digits in float.
    double w[4][8];
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            w[i][j] = a.m[i][j];
            w[i][j + 4] = i == j ? 1.0 : 0.0;
        }
    }
    for (int col = 0; col < 4; ++col) {
        int pivot = col;
        for (int row = col + 1; row < 4; ++row) {
            if (std::abs(w[row][col]) > std::abs(w[pivot][col])) {
                pivot = row;
            }
        }
        if (std::abs(w[pivot][col]) < 1e-12) {
            return std::nullopt;
        }
        std::swap(w[col], w[pivot]);
        const double inv = 1.0 / w[col][col];
        for (double& x : w[col]) {
            x *= inv;
        }
        for (int row = 0; row < 4; ++row) {
            if (row != col) {
                const double f = w[row][col];
                for (int j = 0; j < 8; ++j) {
                    w[row][j] -= f * w[col][j];
                }
            }
        }
    }
    Mat4f r;
    for (int i = 0; i < 4; ++i) {
        for (int j = 0; j < 4; ++j) {
            r.m[i][j] = static_cast<float>(w[i][j + 4]);
        }
    }
    return r;
}

std::optional<Transform> Transform::FromMatrix(const Mat4f& m) {
    std::optional<Mat4f> inv = rt::Inverse(m);
    if (!inv) {
        return std::nullopt;
    }
    return Transform(m, *inv);
}

Transform Transform::Translate(Vec3f d) {
    const Mat4f m{{{1, 0, 0, d.x}, {0, 1, 0, d.y}, {0, 0, 1, d.z}, {0, 0, 0, 1}}};
    const Mat4f mInv{{{1, 0, 0, -d.x}, {0, 1, 0, -d.y}, {0, 0, 1, -d.z}, {0, 0, 0, 1}}};
    return {m, mInv};
}

Transform Transform::Scale(Vec3f s) {
    const Mat4f m{{{s.x, 0, 0, 0}, {0, s.y, 0, 0}, {0, 0, s.z, 0}, {0, 0, 0, 1}}};
    const Mat4f mInv{{{1 / s.x, 0, 0, 0}, {0, 1 / s.y, 0, 0}, {0, 0, 1 / s.z, 0}, {0, 0, 0, 1}}};
    return {m, mInv};
}

Transform Transform::Rotate(Vec3f axis, float degrees) {
    const Vec3f a = Normalize(axis);
    const double theta = double(degrees) * std::numbers::pi / 180.0;
    const float s = static_cast<float>(std::sin(theta)), c = static_cast<float>(std::cos(theta));
    Mat4f m;
    m.m[0][0] = a.x * a.x + (1 - a.x * a.x) * c;
    m.m[0][1] = a.x * a.y * (1 - c) - a.z * s;
    m.m[0][2] = a.x * a.z * (1 - c) + a.y * s;
    m.m[1][0] = a.x * a.y * (1 - c) + a.z * s;
    m.m[1][1] = a.y * a.y + (1 - a.y * a.y) * c;
    m.m[1][2] = a.y * a.z * (1 - c) - a.x * s;
    m.m[2][0] = a.x * a.z * (1 - c) - a.y * s;
    m.m[2][1] = a.y * a.z * (1 - c) + a.x * s;
    m.m[2][2] = a.z * a.z + (1 - a.z * a.z) * c;
    // A rotation's inverse is its transpose.
    return {m, Transpose(m)};
}

std::optional<Transform> Transform::LookAt(Vec3f origin, Vec3f target, Vec3f up) {
    const Vec3f forward = target - origin;
    if (LengthSquared(forward) == 0) {
        return std::nullopt;
    }
    const Vec3f dir = Normalize(forward);
    const Vec3f leftUnnormalized = Cross(up, dir);
    if (LengthSquared(leftUnnormalized) < 1e-12f * LengthSquared(up) || LengthSquared(up) == 0) {
        return std::nullopt;
    }
    const Vec3f left = Normalize(leftUnnormalized);
    const Vec3f newUp = Cross(dir, left);
    const Mat4f m{{{left.x, newUp.x, dir.x, origin.x},
                   {left.y, newUp.y, dir.y, origin.y},
                   {left.z, newUp.z, dir.z, origin.z},
                   {0, 0, 0, 1}}};
    return FromMatrix(m);
}

bool Transform::SwapsHandedness() const {
    const auto& a = m_.m;
    const float det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
                      - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
                      + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
    return det < 0;
}

Vec3f Transform::ApplyPoint(Vec3f p) const {
    const auto& a = m_.m;
    const float x = a[0][0] * p.x + a[0][1] * p.y + a[0][2] * p.z + a[0][3];
    const float y = a[1][0] * p.x + a[1][1] * p.y + a[1][2] * p.z + a[1][3];
    const float z = a[2][0] * p.x + a[2][1] * p.y + a[2][2] * p.z + a[2][3];
    const float w = a[3][0] * p.x + a[3][1] * p.y + a[3][2] * p.z + a[3][3];
    return w == 1 ? Vec3f{x, y, z} : Vec3f{x, y, z} / w;
}

Vec3f Transform::ApplyVector(Vec3f v) const {
    const auto& a = m_.m;
    return {a[0][0] * v.x + a[0][1] * v.y + a[0][2] * v.z,
            a[1][0] * v.x + a[1][1] * v.y + a[1][2] * v.z,
            a[2][0] * v.x + a[2][1] * v.y + a[2][2] * v.z};
}

Vec3f Transform::ApplyNormal(Vec3f n) const {
    const auto& a = mInv_.m;
    return {a[0][0] * n.x + a[1][0] * n.y + a[2][0] * n.z,
            a[0][1] * n.x + a[1][1] * n.y + a[2][1] * n.z,
            a[0][2] * n.x + a[1][2] * n.y + a[2][2] * n.z};
}

Bounds3f Transform::ApplyBounds(const Bounds3f& b) const {
    Bounds3f r;
    if (b.IsEmpty()) {
        return r;
    }
    for (int corner = 0; corner < 8; ++corner) {
        r.Extend(ApplyPoint({(corner & 1) ? b.max.x : b.min.x, (corner & 2) ? b.max.y : b.min.y,
                             (corner & 4) ? b.max.z : b.min.z}));
    }
    return r;
}

} // namespace aether::rt
