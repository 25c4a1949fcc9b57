// The smallest use of the runtime: one triangle in an Embree scene, one ray cast at it.
// Prints the libraries in use and the hit; exits non-zero if the ray misses.
#include "raycast/embree_raycaster.h"
#include "support/library_versions.h"

#include <array>
#include <cstdio>
#include <exception>

int main() {
    using namespace aether::rt;
    try {
        std::printf("runtime: %s\n", RuntimeLibraryVersions().c_str());

        const std::array<Vec3f, 3> positions = {Vec3f{-1, -1, 0}, Vec3f{1, -1, 0}, Vec3f{0, 1, 0}};
        const std::array<Triangle, 1> triangles = {Triangle{0, 1, 2}};
        EmbreeRaycaster raycaster;
        raycaster.AddTriangleMesh(positions, triangles);
        raycaster.Commit();

        const Ray ray{{0, 0, 3}, {0, 0, -1}};
        const auto hit = raycaster.Intersect(ray);
        if (!hit) {
            std::printf("ray from (0, 0, 3) along -z: miss\n");
            return 1;
        }
        // Adding +0 turns a -0 component into 0 for printing.
        const Vec3f n = Normalize(hit->ng) + Vec3f{0, 0, 0};
        std::printf("ray from (0, 0, 3) along -z: hit triangle %u at t = %g, "
                    "barycentrics (%g, %g), normal (%g, %g, %g)\n",
                    hit->primitiveId, hit->t, hit->b1, hit->b2, n.x, n.y, n.z);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "raycast-smoke: %s\n", e.what());
        return 1;
    }
}
