#include "emitter/emitter.h"

namespace aether::rt {

std::vector<Emitter> BuildEmitters(const SceneDescription& scene) {
    std::vector<Emitter> emitters;
    emitters.reserve(scene.emitters.size());
    for (const EmitterDesc& e : scene.emitters) {
        switch (e.type) {
        case EmitterDesc::Type::Area:
            emitters.emplace_back(AreaEmitter(e.radiance, e.shape));
            break;
        case EmitterDesc::Type::Point:
            emitters.emplace_back(PointEmitter(e.position, e.intensity));
            break;
        case EmitterDesc::Type::Constant:
            emitters.emplace_back(ConstantEmitter(e.radiance));
            break;
        case EmitterDesc::Type::Envmap:
            emitters.emplace_back(EnvmapEmitter(e.filename, e.scale, e.toWorld));
            break;
        }
    }
    return emitters;
}

Rgb EnvironmentLe(const std::vector<Emitter>& emitters, Vec3f dir) {
    Rgb sum(0);
    for (const Emitter& e : emitters) {
        if (const auto* c = std::get_if<ConstantEmitter>(&e)) {
            sum += c->Le(dir);
        } else if (const auto* m = std::get_if<EnvmapEmitter>(&e)) {
            sum += m->Le(dir);
        }
    }
    return sum;
}

} // namespace aether::rt
