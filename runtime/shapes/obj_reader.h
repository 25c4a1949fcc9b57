// Wavefront OBJ meshes: v, vt, vn and polygonal f records (v, v/vt, v//vn, v/vt/vn, negative
// indices relative to the end); polygons are triangulated as fans, as Mitsuba does. Groups,
// materials and smoothing groups are ignored: the scene file assigns materials per shape.
#pragma once

#include "shapes/triangle_mesh.h"

#include <string>

namespace aether::rt {

// Throws SceneError with the OBJ file and line on malformed input or a file that cannot be read.
// flipTexCoords maps v to 1 - v (Mitsuba's default for OBJ).
TriangleMesh ReadObj(const std::string& path, bool flipTexCoords);

} // namespace aether::rt
