// Mitsuba's `perspective` sensor (a pinhole) for light tracing: which pixel a world-space
// point or direction lands on, the direction through a raster position, and the importance
// We. Camera space as in Mitsuba: +z forward, +x left, +y up; raster (0, 0) is the top-left
// corner of the film and (width, height) the bottom-right.
#pragma once

#include "math/transform.h"
#include "math/vector.h"
#include "scene/scene_description.h"

#include <optional>

namespace aether::rt {

class PerspectiveCamera {
public:
    explicit PerspectiveCamera(const SensorDesc& sensor);

    Vec3f Position() const { return position_; }
    // Horizontal field of view in degrees after Mitsuba's fov_axis conversion.
    float FovX() const { return fovX_; }

    // Raster position of the world point p, or none if p lies behind the camera or outside
    // the film (the near clip is not applied: splats need no clipping).
    std::optional<Vec2f> RasterPosition(Vec3f p) const;
    // Raster position hit by light arriving along the world direction `dir` (camera to scene).
    std::optional<Vec2f> RasterForDirection(Vec3f dir) const;
    // Unit world direction of the ray through a raster position.
    Vec3f DirectionForRaster(Vec2f raster) const;
    // The same direction in camera space, scaled to z = 1 (the point it reaches on the plane at
    // distance 1).
    Vec3f CameraDirectionForRaster(Vec2f raster) const;

    // Importance We(dir) = 1 / (A cos³θ) inside the frustum, 0 outside, where A is the film's
    // area on the plane at distance 1: with it ∫ We dω over the frustum is 1, so a light
    // tracing splat of weight f · We / p lands in pixel units that match a camera ray's.
    float Importance(Vec3f dir) const;
    // A: the film's area on the plane at distance 1.
    float FilmArea() const { return 4 * tanHalfX_ * tanHalfY_; }

private:
    Transform cameraToWorld_, worldToCamera_;
    Vec3f position_;
    float fovX_;
    int width_, height_;
    float tanHalfX_, tanHalfY_; // half extents of the film on the plane z = 1
};

} // namespace aether::rt
