#pragma once
// A first pass over a Wavefront OBJ text, before tinyobjloader parses it and
// before anything is allocated for the mesh: it counts what the file holds
// against the limits, and checks each line tinyobjloader would read
// leniently (it takes a malformed number as 0 and keeps an index that points
// past the end), so that a bad file is refused with its line.
#include <cstddef>
#include <string>
#include <string_view>

#include "base/result.h"

namespace ps::render {

struct ObjLimits {
  std::size_t maxElements = 8u << 20;   // of each: positions (v), uvs (vt), normals (vn)
  std::size_t maxTriangles = 8u << 20;  // after triangulation: a face of n corners is n - 2
  std::size_t maxFaceCorners = 256;     // ear clipping a polygon costs the cube of its corners
};

struct ObjCounts {
  std::size_t positions = 0, uvs = 0, normals = 0;
  std::size_t faces = 0, triangles = 0;
  std::size_t cornersWithoutUv = 0, cornersWithoutNormal = 0;
};

// Fails with "NAME:LINE: what" on a number that is not one (or not finite),
// a v with fewer than 3 numbers, a face with fewer than 3 or more than
// maxFaceCorners corners, an index of 0 or one that names no element, or a
// count over the limits; "NAME: no faces" when there is nothing to draw.
// Lines other than v, vt, vn and f (groups, materials, comments, l and p)
// are not checked: they draw nothing.
Result<ObjCounts> scanObj(std::string_view text, const std::string& name, const ObjLimits& limits = {});

}  // namespace ps::render
