// Evaluates the emitters and the camera of a Mitsuba XML file for queries read from a text
// file, one per line, and writes one line of three numbers per query:
//   env    d.x d.y d.z   radiance of the environment emitters along the world direction d
//   raster p.x p.y p.z   raster position of the world point p, and 1 if it is on the film
//                        (0 0 0 if not)
//   ray    x y           world direction of the camera ray through raster position (x, y)
//   we     d.x d.y d.z   importance of the world direction d (in all three columns)
// and, for a thinlens sensor, with (x, y) a raster position and (u, v) the lens sample:
//   lensorigin x y u v        where the camera ray starts (its near-clip point, as Mitsuba)
//   lensdir    x y u v        its unit world direction
//   lensraster p.x p.y p.z u v  raster position of the world point p seen from the lens point
//                             for (u, v), and 1 if it is on the film (0 0 0 if not)
// and, for the scene's textures in declaration order:
//   tex    i u v         the value of texture i at the surface uv (u, v)
//   bsdf   i u v wo wi   f(wo, wi) of the scene's BSDF i at uv (u, v), directions local (six
//                        numbers), textures evaluated there
// compare_mitsuba.py drives it.
#include "bsdf/material.h"
#include "emitter/emitter.h"
#include "scene/scene_loader.h"
#include "sensor/perspective.h"
#include "sensor/thin_lens.h"
#include "texture/texture.h"

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <string>

using namespace aether::rt;

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: endpoint-eval SCENE.xml QUERIES.txt OUT.txt\n";
        return 2;
    }
    try {
        const SceneDescription scene = LoadSceneDescription(argv[1]);
        const std::vector<Emitter> emitters = BuildEmitters(scene);
        const std::vector<Texture> textures = BuildTextures(scene);
        const std::vector<Material> materials = BuildMaterials(scene, textures);
        const PerspectiveCamera camera(scene.sensors.at(0));
        std::optional<ThinLensCamera> lens;
        if (scene.sensors[0].type == SensorDesc::Type::ThinLens) {
            lens.emplace(scene.sensors[0]);
        }
        std::ifstream in(argv[2]);
        std::ofstream out(argv[3]);
        std::string kind;
        while (in >> kind) {
            float v[3] = {0, 0, 0};
            if (kind == "env") {
                Vec3f d;
                in >> d.x >> d.y >> d.z;
                const Rgb le = EnvironmentLe(emitters, d);
                v[0] = le.r, v[1] = le.g, v[2] = le.b;
            } else if (kind == "raster") {
                Vec3f p;
                in >> p.x >> p.y >> p.z;
                if (const std::optional<Vec2f> r = camera.RasterPosition(p)) {
                    v[0] = r->x, v[1] = r->y, v[2] = 1;
                }
            } else if (kind == "ray") {
                Vec2f r;
                in >> r.x >> r.y;
                const Vec3f d = camera.DirectionForRaster(r);
                v[0] = d.x, v[1] = d.y, v[2] = d.z;
            } else if (kind == "we") {
                Vec3f d;
                in >> d.x >> d.y >> d.z;
                v[0] = v[1] = v[2] = camera.Importance(d);
            } else if (kind == "tex") {
                size_t i = 0;
                Vec2f uv;
                in >> i >> uv.x >> uv.y;
                const Rgb value = textures.at(i).Eval(uv);
                v[0] = value.r, v[1] = value.g, v[2] = value.b;
            } else if (kind == "bsdf") {
                size_t i = 0;
                Vec2f uv;
                Vec3f wo, wi;
                in >> i >> uv.x >> uv.y >> wo.x >> wo.y >> wo.z >> wi.x >> wi.y >> wi.z;
                const Rgb f = materials.at(i).Eval(wo, wi, uv);
                v[0] = f.r, v[1] = f.g, v[2] = f.b;
            } else if (kind.starts_with("lens")) {
                if (!lens) {
                    throw std::runtime_error("'" + kind + "' needs a thinlens sensor");
                }
                Vec3f p;
                in >> p.x >> p.y;
                if (kind == "lensraster") {
                    in >> p.z;
                }
                Vec2f u;
                in >> u.x >> u.y;
                if (kind == "lensraster") {
                    if (const std::optional<Vec2f> r =
                            lens->RasterPosition(p, lens->SampleLens(u))) {
                        v[0] = r->x, v[1] = r->y, v[2] = 1;
                    }
                } else {
                    const CameraRay ray = lens->GenerateRay({p.x, p.y}, u);
                    const Vec3f q = kind == "lensdir" ? ray.d : ray.o + ray.d * ray.tMin;
                    v[0] = q.x, v[1] = q.y, v[2] = q.z;
                }
            } else {
                throw std::runtime_error("unknown query '" + kind + "'");
            }
            char line[128];
            std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", v[0], v[1], v[2]);
            out << line;
        }
        return out ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "endpoint-eval: " << e.what() << "\n";
        return 1;
    }
}
