#include "render/teapot.h"

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/common.hpp>

#include "render/bpt.h"
#include "render/mesh_fit.h"
#include "render/teapot_bpt_text.h"

namespace ps::render {
namespace {

// A proper rotation (determinant +1), so it carries normals, tangents and
// triangle winding over unchanged in meaning.
glm::vec3 zUpToYUp(const glm::vec3& p) { return {p.x, p.z, -p.y}; }

void appendPatchVertices(const BezierPatch& patch, int segments, std::vector<Vertex>& out) {
  for (int j = 0; j <= segments; ++j) {
    for (int i = 0; i <= segments; ++i) {
      const float u = float(i) / float(segments);
      const float v = float(j) / float(segments);
      const PatchFrame frame = patchFrame(patch, u, v);
      Vertex vertex;
      vertex.position = zUpToYUp(frame.position);
      vertex.normal = zUpToYUp(frame.normal);
      vertex.uv = {u, v};
      vertex.tangent = glm::vec4(zUpToYUp(glm::vec3(frame.tangent)), frame.tangent.w);
      out.push_back(vertex);
    }
  }
}

// Counter-clockwise in (u, v) is counter-clockwise seen from the side
// cross(dP/du, dP/dv) points to, the front. evaluatePatch puts every sample
// of a collapsed edge on exactly the same point, so comparing positions for
// equality finds the triangles that lost their area there.
void appendPatchIndices(const std::vector<Vertex>& vertices, std::uint32_t first, int segments,
                        std::vector<std::uint32_t>& out) {
  const auto side = std::uint32_t(segments + 1);
  auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const glm::vec3& pa = vertices[a].position;
    const glm::vec3& pb = vertices[b].position;
    const glm::vec3& pc = vertices[c].position;
    if (pa == pb || pb == pc || pc == pa) return;
    out.insert(out.end(), {a, b, c});
  };
  for (std::uint32_t j = 0; j < std::uint32_t(segments); ++j) {
    for (std::uint32_t i = 0; i < std::uint32_t(segments); ++i) {
      const std::uint32_t a = first + j * side + i;
      const std::uint32_t b = a + 1;
      const std::uint32_t c = a + 1 + side;
      const std::uint32_t d = a + side;
      emit(a, b, c);
      emit(a, c, d);
    }
  }
}

}  // namespace

MeshData tessellateTeapot(const std::vector<BezierPatch>& patches, int segmentsPerPatch) {
  assert(segmentsPerPatch >= 1);
  assert(!patches.empty());
  const int s = segmentsPerPatch;
  const std::size_t perPatch = std::size_t(s + 1) * std::size_t(s + 1);

  MeshData mesh;
  mesh.vertices.reserve(patches.size() * perPatch);
  mesh.indices.reserve(patches.size() * std::size_t(6) * std::size_t(s) * std::size_t(s));
  for (const BezierPatch& patch : patches) {
    const auto first = std::uint32_t(mesh.vertices.size());
    appendPatchVertices(patch, s, mesh.vertices);
    appendPatchIndices(mesh.vertices, first, s, mesh.indices);
  }
  [[maybe_unused]] const bool fitted = fitToPlane(mesh.vertices);
  assert(fitted);
  return mesh;
}

Result<MeshData> makeTeapot(int segmentsPerPatch) {
  auto patches = parseBpt(teapotBptText(), "teapot.bpt");
  if (!patches) return fail(patches.error());
  return tessellateTeapot(*patches, segmentsPerPatch);
}

}  // namespace ps::render
