// A loaded scene as compiled integrators use it: the geometry in Embree, the materials, the
// emitters with the table that picks one in proportion to its power, and the camera. Built
// once per render by the host and shared, read-only, by every thread.
#pragma once

#include "bsdf/material.h"
#include "emitter/emitter.h"
#include "integrator/emitter_table.h"
#include "integrator/environment_sampling.h"
#include "raycast/scene_raycaster.h"
#include "scene/scene_description.h"
#include "sensor/thin_lens.h"
#include "texture/texture.h"

#include <memory>
#include <optional>
#include <vector>

namespace aether::rt {

struct RenderScene {
    SceneDescription description;
    SceneRaycaster raycaster;
    std::vector<Texture> textures;
    std::vector<Material> materials; // indexed like description.bsdfs
    std::vector<Emitter> emitters;   // indexed like description.emitters
    // Per emitter: how direct sampling picks directions towards it (environments only).
    std::vector<std::optional<EnvironmentDistribution>> environments;
    EmitterTable emitterTable; // the emissive primitives, by power
    // Both Mitsuba sensors: a perspective camera is a thin lens of aperture 0.
    ThinLensCamera camera;
    int width = 0, height = 0; // the film, in pixels

    explicit RenderScene(SceneDescription scene, Traversal traversal = Traversal::Robust);
};

// Throws SceneError (with the file and line) for what the scene's files cannot give: a missing
// or malformed mesh, texture or environment map, or a scene without a sensor.
std::unique_ptr<RenderScene> BuildRenderScene(SceneDescription scene,
                                              Traversal traversal = Traversal::Robust);

} // namespace aether::rt
