#include "cli/mesh_argument.h"

#include <cctype>

#include "base/mesh_kind.h"

namespace ps::cli {

namespace {

std::string lowerCase(std::string text) {
  for (char& c : text) c = char(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

Result<MeshArgument> parseMeshArgument(const std::string& given) {
  const std::string lower = lowerCase(given);
  if (const auto kind = meshNamed(lower); kind && *kind != MeshKind::Obj) return MeshArgument{*kind, {}};
  if (lower.size() > 4 && lower.ends_with(".obj")) return MeshArgument{MeshKind::Obj, given};
  return fail("unknown mesh '" + given + "' (" + builtInMeshList() + ", or a FILE.obj)");
}

}  // namespace ps::cli
