// Evaluates the BSDFs of a Mitsuba XML file for queries read from a text file, one per line:
//   <bsdf id> eval  wo.x wo.y wo.z  wi.x wi.y wi.z   f(wo, wi), no cosine factor
//   <bsdf id> specr wo.x wo.y wo.z                    weight of the Dirac reflection lobe
//   <bsdf id> spect wo.x wo.y wo.z                    weight of the Dirac transmission lobe
// and writes one line "r g b" per query (radiance transport). compare_mitsuba.py drives it.
#include "bsdf/bsdf.h"
#include "scene/scene_error.h"
#include "scene/scene_loader.h"

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <string>

using namespace aether::rt;

namespace {

Rgb DiracWeight(const Bsdf& bsdf, const std::string& kind, Vec3f wo) {
    const Bsdf::Variant& m = bsdf.Material();
    if (const auto* c = std::get_if<ConductorBsdf>(&m)) {
        return kind == "specr" ? c->SpecularWeight(wo) : Rgb(0);
    }
    if (const auto* p = std::get_if<PlasticBsdf>(&m)) {
        return kind == "specr" ? p->SpecularWeight(wo) : Rgb(0);
    }
    if (const auto* d = std::get_if<DielectricBsdf>(&m)) {
        const DielectricLobes lobes = d->SpecularWeights(wo, TransportMode::Radiance);
        return kind == "specr" ? lobes.reflection : lobes.transmission;
    }
    throw std::runtime_error("query '" + kind + "' needs a smooth material");
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 4) {
        std::cerr << "usage: bsdf-eval SCENE.xml QUERIES.txt OUT.txt\n";
        return 2;
    }
    try {
        const SceneDescription scene = LoadSceneDescription(argv[1]);
        std::map<std::string, Bsdf> byId;
        for (std::size_t i = 0; i < scene.bsdfs.size(); ++i) {
            if (!scene.bsdfs[i].id.empty()) {
                byId.emplace(scene.bsdfs[i].id, BuildBsdf(scene, static_cast<int>(i)));
            }
        }
        std::ifstream in(argv[2]);
        std::ofstream out(argv[3]);
        std::string id, kind;
        while (in >> id >> kind) {
            const Bsdf& bsdf = byId.at(id);
            Vec3f wo, wi;
            in >> wo.x >> wo.y >> wo.z;
            Rgb f;
            if (kind == "eval") {
                in >> wi.x >> wi.y >> wi.z;
                f = bsdf.Eval(wo, wi);
            } else {
                f = DiracWeight(bsdf, kind, wo);
            }
            char line[128];
            std::snprintf(line, sizeof line, "%.9g %.9g %.9g\n", f.r, f.g, f.b);
            out << line;
        }
        return out ? 0 : 1;
    } catch (const std::exception& e) {
        std::cerr << "bsdf-eval: " << e.what() << "\n";
        return 1;
    }
}
