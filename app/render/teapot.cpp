#include "render/teapot.h"

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>
#include <vector>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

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

// The copies of one point on the patches' shared edges: within 1e-5 of
// each other, in the fitted teapot's units (two across).
using PointKey = std::tuple<long, long, long>;
PointKey keyOf(const glm::vec3& p) {
  const auto q = [](float v) { return long(std::lround(double(v) * 1e5)); };
  return {q(p.x), q(p.y), q(p.z)};
}

// Gives every copy of a shared point the mean of their normals. Along the
// seams the copies agree already (to under 0.05); at the handle's lower end
// six patches meet with normals up to 1.68 apart, and a shader that moves
// each copy along its own normal (displacement.vert) would open a hole
// there. Averaged, every copy moves the same way and the surface stays
// closed. The tangents are left: shaders take them perpendicular to the
// normal (shaders/README.md).
void weldSeamNormals(std::vector<Vertex>& vertices) {
  std::map<PointKey, std::vector<std::size_t>> copies;
  for (std::size_t i = 0; i < vertices.size(); ++i) copies[keyOf(vertices[i].position)].push_back(i);
  for (const auto& [key, indices] : copies) {
    if (indices.size() < 2) continue;
    glm::vec3 sum(0.0f);
    for (std::size_t i : indices) sum += vertices[i].normal;
    // Copies facing opposite ways (a sheet seen from both sides) have no
    // mean direction: they keep their own.
    if (glm::length(sum) < 1e-3f) continue;
    const glm::vec3 mean = glm::normalize(sum);
    for (std::size_t i : indices) vertices[i].normal = mean;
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
  weldSeamNormals(mesh.vertices);
  return mesh;
}

Result<MeshData> makeTeapot(int segmentsPerPatch) {
  auto patches = parseBpt(teapotBptText(), "teapot.bpt");
  if (!patches) return fail(patches.error());
  return tessellateTeapot(*patches, segmentsPerPatch);
}

}  // namespace ps::render
