#pragma once
// What --mesh names: a built-in mesh (case ignored) or a Wavefront OBJ file.
#include <string>

#include "base/result.h"
#include "base/scene_state.h"

namespace ps::cli {

struct MeshArgument {
  MeshKind kind = MeshKind::Plane;
  std::string file;  // MeshKind::Obj: the path as given
};

// "Teapot" -> Teapot; "boat.obj" or "BOAT.OBJ" -> Obj with that file;
// anything else fails: "unknown mesh 'cone' (plane, teapot, quad, sphere,
// cube, torus, or a FILE.obj)".
Result<MeshArgument> parseMeshArgument(const std::string& given);

}  // namespace ps::cli
