#include "sensor/thin_lens.h"

#include "math/sampling.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

ThinLensCamera::ThinLensCamera(const SensorDesc& sensor)
    : pinhole_(sensor), cameraToWorld_(sensor.toWorld), worldToCamera_(sensor.toWorld.Inverse()),
      forward_(Normalize(sensor.toWorld.ApplyVector({0, 0, 1}))),
      lensFrame_(Frame::FromZ(forward_)), lensCenter_(cameraToWorld_.ApplyPoint({0, 0, 0})),
      apertureRadius_(sensor.apertureRadius), focusDistance_(sensor.focusDistance),
      nearClip_(sensor.nearClip), farClip_(sensor.farClip) {}

Vec3f ThinLensCamera::SampleLens(Vec2f u) const {
    if (apertureRadius_ == 0) {
        return lensCenter_; // what the transform gives for the disk's centre, kept
    }
    const Vec2f disk = apertureRadius_ * SampleUniformDiskConcentric(u);
    return cameraToWorld_.ApplyPoint({disk.x, disk.y, 0});
}

CameraRay ThinLensCamera::GenerateRay(Vec2f raster, Vec2f uLens) const {
    // The pinhole direction has z = 1 in camera space, so scaling it by the focus distance
    // lands on the focal plane; a pinhole's ray leaves the lens centre along it.
    const Vec3f pinhole = pinhole_.CameraDirectionForRaster(raster);
    if (apertureRadius_ == 0) {
        const Vec3f d = Normalize(pinhole);
        return {lensCenter_, Normalize(cameraToWorld_.ApplyVector(d)), nearClip_ / d.z,
                farClip_ / d.z};
    }
    const Vec2f disk = apertureRadius_ * SampleUniformDiskConcentric(uLens);
    const Vec3f lens{disk.x, disk.y, 0};
    const Vec3f d = Normalize(pinhole * focusDistance_ - lens);
    return {cameraToWorld_.ApplyPoint(lens), Normalize(cameraToWorld_.ApplyVector(d)),
            nearClip_ / d.z, farClip_ / d.z};
}

std::optional<Vec2f> ThinLensCamera::RasterPosition(Vec3f p, Vec3f pLens) const {
    const Vec3f pc = worldToCamera_.ApplyPoint(p), lens = worldToCamera_.ApplyPoint(pLens);
    if (!(pc.z > 0)) {
        return std::nullopt;
    }
    // Where the line from the lens point through p meets the focal plane; the pinhole ray
    // through the centre to that point gives the raster position.
    const Vec3f focus = lens + (pc - lens) * ((focusDistance_ - lens.z) / (pc.z - lens.z));
    return pinhole_.RasterForDirection(cameraToWorld_.ApplyVector(focus));
}

float ThinLensCamera::Importance(Vec3f pLens, Vec3f dir) const {
    const Vec3f d = Normalize(worldToCamera_.ApplyVector(dir));
    if (!(d.z > 0) || !RasterPosition(pLens + dir, pLens)) {
        return 0;
    }
    const float lensArea = std::numbers::pi_v<float> * apertureRadius_ * apertureRadius_;
    return 1 / (pinhole_.FilmArea() * lensArea * d.z * d.z * d.z);
}

} // namespace aether::rt
