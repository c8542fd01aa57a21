#pragma once
// Bringing a mesh of any units to the plane's size.
#include <vector>

#include "render/mesh_data.h"

namespace ps::render {

// Centres the vertices on their bounding box and scales them uniformly so
// that the largest extent is 2 * kPlaneHalfSize, the plane's size. Normals
// and tangents keep their directions (the scale is uniform). False, and the
// vertices unchanged, when they span no extent (none, or all in one place).
bool fitToPlane(std::vector<Vertex>& vertices);

}  // namespace ps::render
