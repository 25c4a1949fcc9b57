#include "sensor/perspective.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

namespace {

float Radians(float degrees) {
    return degrees * std::numbers::pi_v<float> / 180;
}
float Degrees(float radians) {
    return radians * 180 / std::numbers::pi_v<float>;
}

// Mitsuba's conversion of any fov_axis to the horizontal field of view.
float FovXDegrees(float fov, FovAxis axis, float aspect) {
    const auto fromY = [&] {
        return Degrees(2 * std::atan(std::tan(0.5f * Radians(fov)) * aspect));
    };
    switch (axis) {
    case FovAxis::X:
        return fov;
    case FovAxis::Y:
        return fromY();
    case FovAxis::Diagonal: {
        const float diagonal = 2 * std::tan(0.5f * Radians(fov));
        const float width = diagonal / std::sqrt(1 + 1 / (aspect * aspect));
        return Degrees(2 * std::atan(0.5f * width));
    }
    case FovAxis::Smaller:
        return aspect > 1 ? fromY() : fov;
    case FovAxis::Larger:
        return aspect > 1 ? fov : fromY();
    }
    return fov;
}

} // namespace

PerspectiveCamera::PerspectiveCamera(const SensorDesc& sensor)
    : cameraToWorld_(sensor.toWorld), worldToCamera_(sensor.toWorld.Inverse()),
      position_(sensor.toWorld.ApplyPoint({0, 0, 0})), width_(sensor.film.width),
      height_(sensor.film.height) {
    const float aspect = static_cast<float>(width_) / static_cast<float>(height_);
    fovX_ = FovXDegrees(sensor.fov, sensor.fovAxis, aspect);
    tanHalfX_ = std::tan(0.5f * Radians(fovX_));
    tanHalfY_ = tanHalfX_ / aspect;
}

std::optional<Vec2f> PerspectiveCamera::RasterForDirection(Vec3f dir) const {
    const Vec3f d = worldToCamera_.ApplyVector(dir);
    if (!(d.z > 0)) {
        return std::nullopt;
    }
    // Mitsuba's camera-to-sample map: +x (left) decreases the raster x, +y (up) the raster y.
    const float sx = 0.5f - 0.5f * d.x / (d.z * tanHalfX_);
    const float sy = 0.5f - 0.5f * d.y / (d.z * tanHalfY_);
    if (!(sx >= 0 && sx <= 1 && sy >= 0 && sy <= 1)) {
        return std::nullopt;
    }
    return Vec2f(sx * static_cast<float>(width_), sy * static_cast<float>(height_));
}

std::optional<Vec2f> PerspectiveCamera::RasterPosition(Vec3f p) const {
    return RasterForDirection(p - position_);
}

Vec3f PerspectiveCamera::CameraDirectionForRaster(Vec2f raster) const {
    const float sx = raster.x / static_cast<float>(width_);
    const float sy = raster.y / static_cast<float>(height_);
    return {(1 - 2 * sx) * tanHalfX_, (1 - 2 * sy) * tanHalfY_, 1};
}

Vec3f PerspectiveCamera::DirectionForRaster(Vec2f raster) const {
    return Normalize(cameraToWorld_.ApplyVector(CameraDirectionForRaster(raster)));
}

float PerspectiveCamera::Importance(Vec3f dir) const {
    const Vec3f d = Normalize(worldToCamera_.ApplyVector(dir));
    if (!(d.z > 0) || !RasterForDirection(dir)) {
        return 0;
    }
    return 1 / (FilmArea() * d.z * d.z * d.z);
}

} // namespace aether::rt
