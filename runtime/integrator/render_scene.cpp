#include "integrator/render_scene.h"

#include "scene/scene_error.h"

namespace aether::rt {

namespace {

const SensorDesc& FirstSensor(const SceneDescription& scene) {
    if (scene.sensors.empty()) {
        throw SceneError({scene.file, 0}, "the scene has no <sensor> to render from");
    }
    return scene.sensors.front();
}

std::vector<std::optional<EnvironmentDistribution>>
Environments(const std::vector<Emitter>& emitters) {
    std::vector<std::optional<EnvironmentDistribution>> environments(emitters.size());
    for (size_t i = 0; i < emitters.size(); ++i) {
        if (std::holds_alternative<ConstantEmitter>(emitters[i])
            || std::holds_alternative<EnvmapEmitter>(emitters[i])) {
            environments[i].emplace(emitters[i]);
        }
    }
    return environments;
}

} // namespace

RenderScene::RenderScene(SceneDescription scene, Traversal traversal)
    : description(std::move(scene)), raycaster(description, traversal),
      textures(BuildTextures(description)), materials(BuildMaterials(description, textures)),
      emitters(BuildEmitters(description)), environments(Environments(emitters)),
      emitterTable(description, raycaster, environments), camera(FirstSensor(description)),
      width(FirstSensor(description).film.width), height(FirstSensor(description).film.height) {}

std::unique_ptr<RenderScene> BuildRenderScene(SceneDescription scene, Traversal traversal) {
    FirstSensor(scene);
    return std::make_unique<RenderScene>(std::move(scene), traversal);
}

} // namespace aether::rt
