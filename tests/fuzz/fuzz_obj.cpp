// The OBJ loader (render/obj_mesh.h) on any text: a mesh file is the user's
// or a stranger's, and its counts and indices must be checked before they
// drive an allocation or an index. Whatever it accepts is a mesh whose
// indices are in range and whose numbers are finite.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "render/obj_mesh.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  ps::render::ObjOptions options;
  // Small limits, so the fuzzer meets them.
  options.limits.maxElements = 4096;
  options.limits.maxTriangles = 8192;
  options.limits.maxFaceCorners = 32;
  auto mesh = ps::render::parseObj(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.obj", options);
  if (!mesh) return 0;
  const auto& m = mesh->mesh;
  for (std::uint32_t i : m.indices)
    if (i >= m.vertices.size()) __builtin_trap();
  const auto finite = [](const auto& vector) {
    for (int k = 0; k < vector.length(); ++k)
      if (!std::isfinite(vector[k])) return false;
    return true;
  };
  for (const auto& v : m.vertices)
    if (!finite(v.position) || !finite(v.normal) || !finite(v.tangent) || !finite(v.uv)) __builtin_trap();
  return 0;
}
