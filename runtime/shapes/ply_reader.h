// Stanford PLY meshes, ASCII and binary (either byte order): vertex x/y/z with optional
// nx/ny/nz and u/v (or s/t, texture_u/texture_v); faces as index lists, polygons triangulated
// as fans. Other elements and properties are skipped.
#pragma once

#include "shapes/triangle_mesh.h"

#include <string>

namespace aether::rt {

// Throws SceneError with the file (and header line where one applies) on malformed input.
TriangleMesh ReadPly(const std::string& path, bool flipTexCoords);

} // namespace aether::rt
