// Mitsuba's `thinlens` sensor: the perspective camera with a disk-shaped aperture of radius r
// in the plane z = 0 of camera space, focused on the plane z = focus distance. A ray leaves a
// point on the lens towards the point on the focal plane that the pinhole ray through the
// same raster position reaches (Mitsuba 3's sample_ray), so the pixel a scene point maps to
// depends on the lens point it is seen from.
#pragma once

#include "math/frame.h"
#include "math/transform.h"
#include "math/vector.h"
#include "scene/scene_description.h"
#include "sensor/perspective.h"

#include <limits>
#include <optional>

namespace aether::rt {

struct CameraRay {
    Vec3f o, d; // d unit length
    // Mitsuba's clip planes as distances along d (they are planes, so tMin grows off-axis).
    float tMin = 0, tMax = std::numeric_limits<float>::infinity();
};

class ThinLensCamera {
public:
    explicit ThinLensCamera(const SensorDesc& sensor);

    float ApertureRadius() const { return apertureRadius_; }
    float FocusDistance() const { return focusDistance_; }
    // The lens's normal, the camera's forward axis, for geometry terms at the lens.
    Vec3f Forward() const { return forward_; }
    // A frame whose z axis is Forward() (Frame::FromZ of it, kept: every path starts there).
    const Frame& LensFrame() const { return lensFrame_; }

    // The world point on the lens for a uniform sample (concentric disk, as Mitsuba).
    Vec3f SampleLens(Vec2f u) const;
    // The ray through a raster position from the lens point SampleLens(uLens).
    CameraRay GenerateRay(Vec2f raster, Vec2f uLens) const;

    // Raster position at which light from the world point p arrives through the world lens
    // point pLens, or none when p is not in front of the lens or maps outside the film.
    std::optional<Vec2f> RasterPosition(Vec3f p, Vec3f pLens) const;

    // Importance of light arriving at pLens from along -dir (dir points from the lens into
    // the scene): the pinhole's 1 / (A cos^3 θ) divided by the lens area π r², so that its
    // integral over the lens area and the frustum's solid angle is 1 (the measure Mitsuba's
    // perspective importance and pbrt-v4's lens We use), and 0 where no pixel receives it.
    float Importance(Vec3f pLens, Vec3f dir) const;

private:
    PerspectiveCamera pinhole_; // the same camera with the aperture shrunk to its centre
    Transform cameraToWorld_, worldToCamera_;
    Vec3f forward_;
    Frame lensFrame_;
    Vec3f lensCenter_;
    float apertureRadius_, focusDistance_, nearClip_, farClip_;
};

} // namespace aether::rt
