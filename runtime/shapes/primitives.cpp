#include "shapes/primitives.h"

#include <cmath>
#include <numbers>

namespace aether::rt {

TriangleMesh MakeRectangle() {
    TriangleMesh m;
    m.positions = {{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}};
    m.normals.assign(4, Vec3f{0, 0, 1});
    m.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.triangles = {{0, 1, 2}, {2, 3, 0}};
    return m;
}

TriangleMesh MakeCube() {
    TriangleMesh m;
    // Each face: its outward normal n and two in-plane axes with s x t = n.
    const Vec3f axes[6][3] = {
        {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
        {{0, 1, 0}, {0, 0, 1}, {1, 0, 0}}, {{0, 0, 1}, {0, 1, 0}, {-1, 0, 0}},
        {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}}, {{1, 0, 0}, {0, 0, 1}, {0, -1, 0}}};
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (const auto& [s, t, n] : axes) {
        const auto base = static_cast<uint32_t>(m.positions.size());
        for (const auto& c : corners) {
            m.positions.push_back(n + s * c[0] + t * c[1]);
            m.normals.push_back(n);
            m.uvs.push_back({(c[0] + 1) / 2, (c[1] + 1) / 2});
        }
        m.triangles.push_back({base, base + 1, base + 2});
        m.triangles.push_back({base + 2, base + 3, base});
    }
    return m;
}

TriangleMesh MakeDisk(int segments) {
    TriangleMesh m;
    // Mitsuba's disk parameterization is u the radius, v the angle / 2 pi. The rim repeats its
    // first vertex at v = 1 and every triangle has its own centre vertex at its mid-angle, so
    // that interpolated uvs never wrap around the seam or average angles across the centre.
    for (int i = 0; i <= segments; ++i) {
        const double phi = 2 * std::numbers::pi * i / segments;
        m.positions.push_back(
            {static_cast<float>(std::cos(phi)), static_cast<float>(std::sin(phi)), 0});
        m.uvs.push_back({1, static_cast<float>(i) / static_cast<float>(segments)});
    }
    for (int i = 0; i < segments; ++i) {
        const auto center = static_cast<uint32_t>(m.positions.size());
        m.positions.push_back({0, 0, 0});
        m.uvs.push_back({0, (static_cast<float>(i) + 0.5f) / static_cast<float>(segments)});
        m.triangles.push_back({center, static_cast<uint32_t>(i), static_cast<uint32_t>(i + 1)});
    }
    m.normals.assign(m.positions.size(), Vec3f{0, 0, 1});
    return m;
}

} // namespace aether::rt
