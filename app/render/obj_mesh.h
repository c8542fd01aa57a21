#pragma once
// A Wavefront OBJ text as a mesh the shaders can draw, through Debian's
// tinyobjloader: positions, normals and uvs, every face triangulated
// (tinyobjloader's ear clipping for five corners and more), all groups and
// objects in one mesh. Materials (mtllib) are not read: no other file is
// opened. Missing normals are made smooth (area-weighted, mesh_frames.h);
// tangents come from the uvs (mesh_frames.h), or, without uvs, from a
// fallback frame, with a warning.
#include <string>
#include <string_view>
#include <vector>

#include "base/result.h"
#include "render/mesh_data.h"
#include "render/obj_scan.h"

namespace ps::render {

struct ObjOptions {
  // Centre and scale it to the plane's size (mesh_fit.h), as the teapot is;
  // false keeps the file's own units.
  bool fit = true;
  ObjLimits limits;
};

struct ObjMesh {
  MeshData mesh;
  std::vector<std::string> warnings;  // "NAME: no uvs (vt): ..."
};

// `name` is the file's, for messages: "boat.obj:12: ..." (obj_scan.h says
// which problems are refused).
Result<ObjMesh> parseObj(std::string_view text, const std::string& name, const ObjOptions& options = {});

}  // namespace ps::render
