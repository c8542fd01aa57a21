#include "base/mesh_kind.h"

#include <array>

namespace ps {

namespace {

constexpr std::array kBuiltIn = {MeshKind::Plane, MeshKind::Teapot, MeshKind::Quad,
                                 MeshKind::Sphere, MeshKind::Cube,   MeshKind::Torus};

}  // namespace

std::span<const MeshKind> builtInMeshes() { return kBuiltIn; }

std::string_view meshName(MeshKind kind) {
  switch (kind) {
    case MeshKind::Plane: return "plane";
    case MeshKind::Teapot: return "teapot";
    case MeshKind::Quad: return "quad";
    case MeshKind::Sphere: return "sphere";
    case MeshKind::Cube: return "cube";
    case MeshKind::Torus: return "torus";
    case MeshKind::Obj: return "obj";
  }
  return "plane";
}

std::optional<MeshKind> meshNamed(std::string_view name) {
  for (MeshKind kind : kBuiltIn)
    if (meshName(kind) == name) return kind;
  if (name == meshName(MeshKind::Obj)) return MeshKind::Obj;
  return std::nullopt;
}

std::string builtInMeshList() {
  std::string out;
  for (MeshKind kind : kBuiltIn) out += (out.empty() ? "" : ", ") + std::string(meshName(kind));
  return out;
}

}  // namespace ps
