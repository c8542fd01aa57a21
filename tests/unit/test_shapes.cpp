// The built-in sphere, cube, torus and quad: sized like the plane, with the
// frames every shader relies on (mesh_checks.h), and each one's own shape.
#include "render/shapes.h"

#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "mesh_checks.h"

namespace {

using ps::render::kPlaneHalfSize;
using ps::render::MeshData;

void expectPlaneSized(const MeshData& mesh, const char* name) {
  const auto e = ps::test::extentOf(mesh);
  const glm::vec3 size = e.hi - e.lo;
  EXPECT_NEAR(std::max({size.x, size.y, size.z}), 2.0f * kPlaneHalfSize, 1e-5f) << name;
  EXPECT_NEAR(glm::length(e.hi + e.lo), 0.0f, 1e-5f) << name << " is not centred";
}

TEST(Shapes, EachHasShaderFramesAndThePlanesSize) {
  ps::test::expectShaderFrames(ps::render::makeSphere(), "sphere");
  ps::test::expectShaderFrames(ps::render::makeCube(), "cube", 0.9999f);
  ps::test::expectShaderFrames(ps::render::makeTorus(), "torus");
  ps::test::expectShaderFrames(ps::render::makeQuad(), "quad", 0.9999f);
  expectPlaneSized(ps::render::makeSphere(), "sphere");
  expectPlaneSized(ps::render::makeCube(), "cube");
  expectPlaneSized(ps::render::makeTorus(), "torus");
  for (const auto& v : ps::render::makeQuad().vertices) {
    EXPECT_EQ(std::abs(v.position.x), 1.0f);
    EXPECT_EQ(std::abs(v.position.y), 1.0f);
    EXPECT_EQ(v.position.z, 0.0f);
    EXPECT_EQ(v.uv, (glm::vec2(v.position) + 1.0f) * 0.5f);
  }
}

TEST(Shapes, SphereNormalsAreRadialAndUnit) {
  const MeshData sphere = ps::render::makeSphere(24, 12);
  for (const auto& v : sphere.vertices) {
    EXPECT_NEAR(glm::length(v.position), kPlaneHalfSize, 1e-5f);
    EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-6f);
    EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position)), 1.0f - 1e-6f);
  }
  // The poles' fans leave out their degenerate triangles: 24 fewer at each.
  EXPECT_EQ(sphere.indices.size(), std::size_t(3) * (2 * 24 * 12 - 2 * 24));
}

TEST(Shapes, CubeFacesAreFlat) {
  const MeshData cube = ps::render::makeCube(3);
  EXPECT_EQ(cube.indices.size(), std::size_t(6 * 3 * 3 * 6));
  for (std::size_t t = 0; t < cube.indices.size(); t += 3) {
    const auto& a = cube.vertices[cube.indices[t]];
    for (std::size_t k = 0; k < 3; ++k) {
      const auto& v = cube.vertices[cube.indices[t + k]];
      EXPECT_EQ(v.normal, a.normal) << "a triangle of the cube bends";
      // Every corner lies in its face's plane, one half size out.
      EXPECT_NEAR(glm::dot(v.position, a.normal), kPlaneHalfSize, 1e-6f);
    }
  }
}

TEST(Shapes, TorusNormalsPointAwayFromTheRing) {
  for (const auto& v : ps::render::makeTorus(16, 8).vertices) {
    const glm::vec3 ring = 0.7f * kPlaneHalfSize * glm::normalize(glm::vec3(v.position.x, 0.0f, v.position.z));
    EXPECT_NEAR(glm::length(v.position - ring), 0.3f * kPlaneHalfSize, 1e-5f);
    EXPECT_GT(glm::dot(v.normal, glm::normalize(v.position - ring)), 1.0f - 1e-5f);
  }
}

}  // namespace
