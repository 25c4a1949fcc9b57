// Mitsuba's built-in shapes as triangle meshes, in their local frames (to_world places them).
#pragma once

#include "shapes/triangle_mesh.h"

namespace aether::rt {

// [-1, 1]^2 in the z = 0 plane, facing +z, uv (0,0) at (-1,-1) to (1,1) at (1,1).
TriangleMesh MakeRectangle();
// [-1, 1]^3 with outward faces, each face its own 4 vertices (flat normals).
TriangleMesh MakeCube();
// The unit disk in z = 0 facing +z as a fan of `segments` triangles. Its area is
// (segments / 2) sin(2 pi / segments), 0.04 % below pi at the default.
TriangleMesh MakeDisk(int segments = 128);

} // namespace aether::rt
