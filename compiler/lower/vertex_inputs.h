// What a vertex strategy reads of the runtime, as the strategy passes hand it on: the fields of
// the path's last vertex and the ray cast whose record gives its vertex. Symbolic expressions
// only, for lowering and back ends alike.
#pragma once

#include "symbolic/expr.h"

#include <string>
#include <vector>

namespace aether::lower {

// A locally constant value a vertex strategy reads from the runtime (runtime_interface.def):
// a field of the path's last vertex or of a ray cast's record. The engine sees a parameter.
struct RecordField {
    std::string field;        // the interface's name ("ng", "frame"); "point" for a record's
                              // point on its tangent plane
    symbolic::Expr parameter; // the engine's parameter standing for it
};

// `constant scene.intersect(origin, direction)`: a ray cast whose record (the surface's tangent
// plane, normal and frame) is locally constant. At a sample the record is the cast's; at a query
// vertex, the vertex's own.
struct ConstantCall {
    std::string name;                 // the record's name in the parameters' ("hit")
    symbolic::Expr origin, direction; // in the uniforms and the strategy's parameters
    // 0 < t at the record's plane: the ray reaches the vertex going forward (null until the
    // record's point_from_ray is lowered).
    symbolic::Expr forward;
    std::vector<RecordField> fields; // what the strategy reads of the record
};

// What a vertex strategy (one returning a Vertex, with Path and Scene parameters) reads of the
// path it extends: fields of the path's last vertex, which are parameters of its map.
struct VertexInputs {
    std::string path, scene; // the parameters' names ("" where the strategy has none)
    std::vector<RecordField> back;
    // What it reads of the path itself: "size" (its number of vertices) and the interface's
    // Path methods ("throughput").
    std::vector<RecordField> pathFields;
};

} // namespace aether::lower
