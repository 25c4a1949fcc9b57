// Mitsuba's .serialized meshes: a sequence of zlib-compressed meshes (magic 0x041C, format
// version 3 or 4) followed by a table of their offsets, so that one mesh is read by index.
#pragma once

#include "shapes/triangle_mesh.h"

#include <string>

namespace aether::rt {

// Reads mesh `shapeIndex`; throws SceneError on a bad file or an index beyond its meshes.
TriangleMesh ReadSerialized(const std::string& path, int shapeIndex);

} // namespace aether::rt
