#pragma once
// Checks every mesh the shaders see must pass (shaders/README.md's
// attributes): unit normals, unit tangents perpendicular to them with
// w = +-1, the tangent along the direction u grows on each triangle and
// B = cross(N, T) * w along v, triangles counter-clockwise seen from the
// side the normals face, and indices in range.
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <string>

#include <glm/geometric.hpp>

#include "render/mesh_data.h"

namespace ps::test {

struct Extent {
  glm::vec3 lo{1e30f}, hi{-1e30f};
};

inline Extent extentOf(const render::MeshData& mesh) {
  Extent e;
  for (const auto& v : mesh.vertices) {
    e.lo = glm::min(e.lo, v.position);
    e.hi = glm::max(e.hi, v.position);
  }
  return e;
}

// dP/du and dP/dv of one triangle from its positions and uvs; false when
// its uvs span no area.
inline bool triangleDerivatives(const render::Vertex& a, const render::Vertex& b, const render::Vertex& c,
                                glm::vec3& dPdu, glm::vec3& dPdv) {
  const glm::vec3 e1 = b.position - a.position, e2 = c.position - a.position;
  const glm::vec2 t1 = b.uv - a.uv, t2 = c.uv - a.uv;
  const float det = t1.x * t2.y - t2.x * t1.y;
  if (std::abs(det) < 1e-9f) return false;
  dPdu = (e1 * t2.y - e2 * t1.y) / det;
  dPdv = (e2 * t1.x - e1 * t2.x) / det;
  return true;
}

// minAlignment: the least cosine between a vertex's tangent (bitangent) and
// its triangle's dP/du (dP/dv); smooth meshes are curved within a triangle.
inline void expectShaderFrames(const render::MeshData& mesh, const std::string& name, float minAlignment = 0.9f) {
  ASSERT_FALSE(mesh.indices.empty()) << name;
  ASSERT_EQ(mesh.indices.size() % 3, 0u) << name;
  int failures = 0;
  const auto check = [&](bool ok, const std::string& what) {
    if (!ok && ++failures <= 5) ADD_FAILURE() << name << ": " << what;
  };
  for (const auto& v : mesh.vertices) {
    check(std::abs(glm::length(v.normal) - 1.0f) < 1e-4f, "a normal is not unit");
    check(std::abs(glm::length(glm::vec3(v.tangent)) - 1.0f) < 1e-4f, "a tangent is not unit");
    check(std::abs(glm::dot(v.normal, glm::vec3(v.tangent))) < 1e-4f, "a tangent is not perpendicular to its normal");
    check(v.tangent.w == 1.0f || v.tangent.w == -1.0f, "a tangent's w is not +-1");
  }
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const auto i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (i0 >= mesh.vertices.size() || i1 >= mesh.vertices.size() || i2 >= mesh.vertices.size()) {
      check(false, "an index is out of range");
      continue;
    }
    const auto &a = mesh.vertices[i0], &b = mesh.vertices[i1], &c = mesh.vertices[i2];
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::length(face) < 1e-12f) continue;
    check(glm::dot(face, a.normal + b.normal + c.normal) > 0.0f, "a triangle is clockwise seen from outside");
    glm::vec3 dPdu, dPdv;
    if (!triangleDerivatives(a, b, c, dPdu, dPdv)) continue;
    for (const auto* v : {&a, &b, &c}) {
      const glm::vec3 tangent(v->tangent);
      const glm::vec3 bitangent = glm::cross(v->normal, tangent) * v->tangent.w;
      const auto at = [&](float cosine) {
        return " (cosine " + std::to_string(cosine) + " at " + std::to_string(v->position.x) + ", " +
               std::to_string(v->position.y) + ", " + std::to_string(v->position.z) + ")";
      };
      const float alongU = glm::dot(glm::normalize(dPdu), tangent), alongV = glm::dot(glm::normalize(dPdv), bitangent);
      check(alongU > minAlignment, "a tangent does not point along +u" + at(alongU));
      check(alongV > minAlignment, "a bitangent does not point along +v" + at(alongV));
    }
  }
  EXPECT_EQ(failures, 0) << name << ": " << failures << " problems in all";
}

}  // namespace ps::test
