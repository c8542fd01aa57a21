#include "render/shapes.h"

#include <cassert>
#include <cmath>
#include <cstdint>

#include <glm/geometric.hpp>

namespace ps::render {

namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kPi = 3.14159265358979323846f;

// A (cols + 1) x (rows + 1) grid of vertices from surface(u, v), with the two
// triangles of each cell counter-clockwise in (u, v). A triangle with two
// corners at one place (a pole) is left out.
template <class Surface>
void addGrid(MeshData& mesh, int cols, int rows, Surface surface) {
  const auto base = std::uint32_t(mesh.vertices.size());
  for (int j = 0; j <= rows; ++j)
    for (int i = 0; i <= cols; ++i) mesh.vertices.push_back(surface(float(i) / float(cols), float(j) / float(rows)));
  const auto side = std::uint32_t(cols + 1);
  const auto same = [&](std::uint32_t a, std::uint32_t b) {
    return mesh.vertices[a].position == mesh.vertices[b].position;
  };
  for (int j = 0; j < rows; ++j) {
    for (int i = 0; i < cols; ++i) {
      const std::uint32_t a = base + std::uint32_t(j) * side + std::uint32_t(i);
      const std::uint32_t b = a + 1, c = a + 1 + side, d = a + side;
      if (!same(a, b)) mesh.indices.insert(mesh.indices.end(), {a, b, c});
      if (!same(c, d)) mesh.indices.insert(mesh.indices.end(), {a, c, d});
    }
  }
}

// The direction of growing longitude u at angle phi: d/dphi of
// (cos phi, 0, -sin phi).
glm::vec3 alongLongitude(float phi) { return {-std::sin(phi), 0.0f, -std::cos(phi)}; }

}  // namespace

MeshData makeQuad() {
  MeshData mesh;
  addGrid(mesh, 1, 1, [](float u, float v) {
    Vertex vertex;
    vertex.position = {2.0f * u - 1.0f, 2.0f * v - 1.0f, 0.0f};
    vertex.normal = {0.0f, 0.0f, 1.0f};
    vertex.uv = {u, v};
    vertex.tangent = {1.0f, 0.0f, 0.0f, 1.0f};
    return vertex;
  });
  return mesh;
}

MeshData makeSphere(int longitudeSegments, int latitudeSegments) {
  assert(longitudeSegments >= 3 && latitudeSegments >= 2);
  MeshData mesh;
  addGrid(mesh, longitudeSegments, latitudeSegments, [](float u, float v) {
    const float phi = kTwoPi * u, theta = kPi * v;
    // At the poles sin(theta) is not exactly 0 in floats; the pole's corners
    // must coincide for their triangles to be recognised as degenerate.
    const float ring = (v == 0.0f || v == 1.0f) ? 0.0f : std::sin(theta);
    const float y = v == 0.0f ? -1.0f : v == 1.0f ? 1.0f : -std::cos(theta);
    const glm::vec3 n{ring * std::cos(phi), y, -ring * std::sin(phi)};
    Vertex vertex;
    vertex.normal = glm::normalize(n);
    vertex.position = vertex.normal * kPlaneHalfSize;
    vertex.uv = {u, v};
    vertex.tangent = glm::vec4(alongLongitude(phi), 1.0f);
    return vertex;
  });
  return mesh;
}

MeshData makeCube(int segments) {
  assert(segments >= 1);
  struct Face {
    glm::vec3 normal, tangent;
  };
  // tangent is +u; cross(normal, tangent) is +v: +y on the sides.
  const Face faces[] = {{{1, 0, 0}, {0, 0, -1}}, {{-1, 0, 0}, {0, 0, 1}}, {{0, 0, 1}, {1, 0, 0}},
                        {{0, 0, -1}, {-1, 0, 0}}, {{0, 1, 0}, {1, 0, 0}},  {{0, -1, 0}, {1, 0, 0}}};
  MeshData mesh;
  for (const Face& f : faces) {
    const glm::vec3 b = glm::cross(f.normal, f.tangent);
    addGrid(mesh, segments, segments, [&](float u, float v) {
      Vertex vertex;
      vertex.position = (f.normal + (2.0f * u - 1.0f) * f.tangent + (2.0f * v - 1.0f) * b) * kPlaneHalfSize;
      vertex.normal = f.normal;
      vertex.uv = {u, v};
      vertex.tangent = glm::vec4(f.tangent, 1.0f);
      return vertex;
    });
  }
  return mesh;
}

MeshData makeTorus(int ringSegments, int tubeSegments) {
  assert(ringSegments >= 3 && tubeSegments >= 3);
  constexpr float kRing = 0.7f * kPlaneHalfSize, kTube = 0.3f * kPlaneHalfSize;
  MeshData mesh;
  addGrid(mesh, ringSegments, tubeSegments, [](float u, float v) {
    const float phi = kTwoPi * u, psi = kTwoPi * v;
    const glm::vec3 outward{std::cos(phi), 0.0f, -std::sin(phi)};
    Vertex vertex;
    vertex.normal = glm::normalize(std::cos(psi) * outward + glm::vec3(0.0f, std::sin(psi), 0.0f));
    vertex.position = kRing * outward + kTube * vertex.normal;
    vertex.uv = {u, v};
    vertex.tangent = glm::vec4(alongLongitude(phi), 1.0f);
    return vertex;
  });
  return mesh;
}

}  // namespace ps::render
