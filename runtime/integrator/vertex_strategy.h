// Vertex strategies written in the language, as a compiled integrator hands them to its paths:
// a table of the generated functions that sample a vertex after a path's last one and give the
// density of any vertex there, which the compiler derived from the strategy's code. A slot
// holding one has the StrategyId GeneratedStrategy(k), k its index in the table.
#pragma once

#include "integrator/vertex.h"
#include "math/rgb.h"

#include <cstdint>

namespace aether::rt {

struct PathContext;

// What a vertex strategy reads: the pixel sample's context (sampler, scene), the vertex it
// extends the path from, and of the path itself its number of vertices and its throughput.
struct VertexSampling {
    const PathContext* context;
    const Vertex* back;
    int size;
    Rgb throughput;
};

struct VertexStrategy {
    const char* name; // as the source spells it
    // Writes the vertex and its density (per unit area); false where the strategy produces
    // none (its ray left the scene).
    bool (*sample)(const VertexSampling& s, Vertex* v, float* pdf);
    // The density of vertex v as this strategy's sample after s.back (0 where it cannot be).
    float (*pdf)(const VertexSampling& s, const Vertex& v);
};

// Scene.intersect(o, d) (compiler/language/runtime_interface.def): the surface the ray from o
// in the unit direction d reaches first, written into `hit` as a surface vertex; false where it
// reaches none. A ray that leaves the vertex it extends the path from starts off its surface.
bool IntersectScene(const VertexSampling& s, Vec3f o, Vec3f d, Vertex* hit);
// Where a ray reaches no surface: the vertex at infinity in the unit direction d, where the
// scene has an environment emitter; false where it has none (the ray leaves the scene).
bool EnvironmentInDirection(const VertexSampling& s, Vec3f d, Vertex* v);

} // namespace aether::rt
