#pragma once
// The names of the meshes, as the command line, the scene record and the
// IDE's Mesh menu spell them.
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "base/scene_state.h"

namespace ps {

// Every built-in mesh, in the order menus and help list them (Obj is not one).
std::span<const MeshKind> builtInMeshes();

// "plane", "teapot", "quad", "sphere", "cube", "torus"; "obj" for an OBJ file.
std::string_view meshName(MeshKind kind);

// The built-in mesh or "obj" of that name, in lower case; nullopt otherwise.
std::optional<MeshKind> meshNamed(std::string_view name);

// "plane, teapot, quad, sphere, cube, torus": for messages and help.
std::string builtInMeshList();

}  // namespace ps
