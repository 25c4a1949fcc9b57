// Evaluates the emitters and the camera of a Mitsuba XML file for queries read from a text
// file, one per line, and writes one line of three numbers per query:
//   env    d.x d.y d.z   radiance of the environment emitters along the world direction d
//   raster p.x p.y p.z   raster position of the world point p, and 1 if it is on the film
//                        (0 0 0 if not)
//   ray    x y           world direction of the camera ray through raster position (x, y)
//   we     d.x d.y d.z   importance of the world direction d (in all three columns)
// compare_mitsuba.py drives it.
#include "emitter/emitter.h"
#include "scene/scene_loader.h"
#include "sensor/perspective.h"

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
        const PerspectiveCamera camera(scene.sensors.at(0));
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
