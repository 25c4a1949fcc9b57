// The light sources of a scene, built from its EmitterDesc entries: a closed set of Mitsuba 3's
// emitters. Radiance is in linear RGB; directions are in world space.
#pragma once

#include "emitter/area.h"
#include "emitter/constant.h"
#include "emitter/envmap.h"
#include "emitter/point.h"
#include "scene/scene_description.h"

#include <variant>
#include <vector>

namespace aether::rt {

using Emitter = std::variant<AreaEmitter, PointEmitter, ConstantEmitter, EnvmapEmitter>;

// scene.emitters in order; environment maps are read here (errors are SceneErrors).
std::vector<Emitter> BuildEmitters(const SceneDescription& scene);

// Radiance arriving along a ray that leaves the scene in direction `dir`: the sum over the
// environment emitters (constant and envmap), 0 without any.
Rgb EnvironmentLe(const std::vector<Emitter>& emitters, Vec3f dir);

} // namespace aether::rt
