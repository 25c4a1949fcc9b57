// 4x4 matrices and affine/projective transforms with their inverse kept alongside, so that
// normals and world-to-local queries cost no inversion at render time.
#pragma once

#include "math/bounds.h"
#include "math/vector.h"

#include <optional>

namespace aether::rt {

struct Mat4f {
    // Row-major: m[row][column], as Mitsuba's <matrix value="..."/> lists them.
    float m[4][4] = {{1, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 1, 0}, {0, 0, 0, 1}};

    constexpr bool operator==(const Mat4f&) const = default;
};

Mat4f operator*(const Mat4f& a, const Mat4f& b);
Mat4f Transpose(const Mat4f& a);
// Gauss-Jordan with partial pivoting; nullopt for a singular matrix.
std::optional<Mat4f> Inverse(const Mat4f& a);

class Transform {
public:
    Transform() = default;
    Transform(const Mat4f& m, const Mat4f& mInv) : m_(m), mInv_(mInv) {}
    // nullopt when `m` is singular.
    static std::optional<Transform> FromMatrix(const Mat4f& m);

    static Transform Translate(Vec3f delta);
    static Transform Scale(Vec3f s); // each factor must be non-zero
    // Counter-clockwise by `degrees` about `axis` (need not be normalized, must be non-zero).
    static Transform Rotate(Vec3f axis, float degrees);
    // Camera-to-world in Mitsuba's convention: local +z looks at `target`, +y is `up` made
    // orthogonal, +x = up x dir (to the left in the image). nullopt when degenerate.
    static std::optional<Transform> LookAt(Vec3f origin, Vec3f target, Vec3f up);

    const Mat4f& Matrix() const { return m_; }
    const Mat4f& InverseMatrix() const { return mInv_; }
    Transform Inverse() const { return {mInv_, m_}; }
    bool IsIdentity() const { return m_ == Mat4f{}; }
    // Whether the transform mirrors space (negative determinant of its linear part), which flips
    // the winding and so the orientation of transformed triangles.
    bool SwapsHandedness() const;

    Vec3f ApplyPoint(Vec3f p) const;
    Vec3f ApplyVector(Vec3f v) const;
    // Normals go through the inverse transpose; the result is not normalized.
    Vec3f ApplyNormal(Vec3f n) const;
    Bounds3f ApplyBounds(const Bounds3f& b) const;

    friend Transform operator*(const Transform& a, const Transform& b) {
        return {a.m_ * b.m_, b.mInv_ * a.mInv_};
    }
    bool operator==(const Transform& o) const { return m_ == o.m_; }

private:
    Mat4f m_, mInv_;
};

} // namespace aether::rt
