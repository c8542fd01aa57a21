#include "render/mesh_frames.h"

#include <cmath>

#include <glm/geometric.hpp>

namespace ps::render {

namespace {

// The angle of the triangle at corner a (between a->b and a->c).
float cornerAngle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  const glm::vec3 e1 = b - a, e2 = c - a;
  const float l1 = glm::length(e1), l2 = glm::length(e2);
  if (!(l1 > 0.0f && l2 > 0.0f)) return 0.0f;
  return std::acos(glm::clamp(glm::dot(e1, e2) / (l1 * l2), -1.0f, 1.0f));
}

}  // namespace

void setSmoothNormals(MeshData& mesh, const std::vector<std::size_t>& positionOf,
                      const std::vector<bool>& needsNormal) {
  std::size_t positions = 0;
  for (std::size_t p : positionOf) positions = std::max(positions, p + 1);
  std::vector<glm::dvec3> sum(positions, glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const glm::dvec3 a(mesh.vertices[i[0]].position), b(mesh.vertices[i[1]].position),
        c(mesh.vertices[i[2]].position);
    const glm::dvec3 face = glm::cross(b - a, c - a);
    for (std::uint32_t k : i) sum[positionOf[k]] += face;
  }
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v) {
    if (!needsNormal[v]) continue;
    const glm::dvec3 n = sum[positionOf[v]];
    const double length = glm::length(n);
    mesh.vertices[v].normal = length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f, 1.0f, 0.0f);
  }
}

glm::vec4 fallbackTangent(const glm::vec3& n) {
  const glm::vec3 axis = std::abs(n.x) < 0.9f ? glm::vec3(1.0f, 0.0f, 0.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
  return glm::vec4(glm::normalize(axis - n * glm::dot(n, axis)), 1.0f);
}

void setUvTangents(MeshData& mesh) {
  std::vector<glm::dvec3> du(mesh.vertices.size(), glm::dvec3(0.0)), dv(mesh.vertices.size(), glm::dvec3(0.0));
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i[3] = {mesh.indices[t], mesh.indices[t + 1], mesh.indices[t + 2]};
    const Vertex &a = mesh.vertices[i[0]], &b = mesh.vertices[i[1]], &c = mesh.vertices[i[2]];
    const glm::dvec3 e1(b.position - a.position), e2(c.position - a.position);
    const glm::dvec2 t1(b.uv - a.uv), t2(c.uv - a.uv);
    const double det = t1.x * t2.y - t2.x * t1.y;
    if (std::abs(det) < 1e-20) continue;
    // Scaled by the sign of det only: the weight is the corner angle, not the
    // triangle's uv area.
    glm::dvec3 sdir = (e1 * t2.y - e2 * t1.y) / det, tdir = (e2 * t1.x - e1 * t2.x) / det;
    if (glm::length(sdir) > 0.0) sdir = glm::normalize(sdir);
    if (glm::length(tdir) > 0.0) tdir = glm::normalize(tdir);
    const Vertex* v[3] = {&a, &b, &c};
    for (int k = 0; k < 3; ++k) {
      const double angle = cornerAngle(v[k]->position, v[(k + 1) % 3]->position, v[(k + 2) % 3]->position);
      du[i[k]] += angle * sdir;
      dv[i[k]] += angle * tdir;
    }
  }
  for (std::size_t k = 0; k < mesh.vertices.size(); ++k) {
    Vertex& vertex = mesh.vertices[k];
    const glm::dvec3 n(vertex.normal);
    const glm::dvec3 t = du[k] - n * glm::dot(n, du[k]);
    const double length = glm::length(t);
    if (!(length > 1e-12)) {
      vertex.tangent = fallbackTangent(vertex.normal);
      continue;
    }
    const float w = glm::dot(glm::cross(n, t), dv[k]) < 0.0 ? -1.0f : 1.0f;
    vertex.tangent = glm::vec4(glm::vec3(t / length), w);
  }
}

}  // namespace ps::render
