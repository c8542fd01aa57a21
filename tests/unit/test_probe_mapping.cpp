#include "base/probe_mapping.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace {

using ps::directionToEquirectUv;
using ps::directionToProbeUv;
using ps::equirectUvToDirection;
using ps::probeUvToDirection;

// A deterministic spread of unit directions over the whole sphere (a
// Fibonacci lattice), plus the axes, which are the easiest to get wrong.
std::vector<glm::vec3> sphereDirections() {
  std::vector<glm::vec3> dirs = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  const int n = 2000;
  const float golden = 2.39996323f;
  for (int i = 0; i < n; ++i) {
    const float y = 1.0f - 2.0f * (float(i) + 0.5f) / float(n);
    const float r = std::sqrt(1.0f - y * y);
    dirs.emplace_back(r * std::cos(golden * float(i)), y, r * std::sin(golden * float(i)));
  }
  return dirs;
}

void expectNear(glm::vec3 a, glm::vec3 b, float tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

TEST(ProbeMapping, CameraDirectionIsTheCentre) {
  const glm::vec2 uv = directionToProbeUv({0, 0, 1});
  EXPECT_NEAR(uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(uv.y, 0.5f, 1e-6f);
  expectNear(*probeUvToDirection({0.5f, 0.5f}), {0, 0, 1}, 1e-6f);
}

TEST(ProbeMapping, UpLandsInTheUpperDisc) {
  const float h = 1.0f / std::sqrt(2.0f);
  const glm::vec2 uv = directionToProbeUv({0, 1, 0});
  EXPECT_NEAR(uv.x, 0.5f, 1e-6f);
  EXPECT_NEAR(uv.y, h * 0.5f + 0.5f, 1e-6f);
  EXPECT_GT(uv.y, 0.5f);  // v up: the upper part of the image
  expectNear(*probeUvToDirection(uv), {0, 1, 0}, 1e-5f);
  // +x lands on the right, so the probe is a view of the ball, not a mirror image.
  EXPECT_NEAR(directionToProbeUv({1, 0, 0}).x, h * 0.5f + 0.5f, 1e-6f);
}

TEST(ProbeMapping, RoundTripFromDirections) {
  for (const glm::vec3& d : sphereDirections()) {
    if (d.z < -0.9999f) continue;  // the rim point: covered below
    const auto back = probeUvToDirection(directionToProbeUv(d));
    ASSERT_TRUE(back.has_value());
    expectNear(*back, d, 2e-3f);
  }
}

TEST(ProbeMapping, RoundTripFromImageCoordinates) {
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / 64.0f, (float(y) + 0.5f) / 64.0f);
      const auto d = probeUvToDirection(uv);
      if (glm::length(uv * 2.0f - 1.0f) > 0.995f) continue;  // rim: ill-conditioned
      ASSERT_TRUE(d.has_value()) << x << "," << y;
      EXPECT_NEAR(glm::length(*d), 1.0f, 1e-5f);
      const glm::vec2 back = directionToProbeUv(*d);
      EXPECT_NEAR(back.x, uv.x, 1e-4f);
      EXPECT_NEAR(back.y, uv.y, 1e-4f);
    }
}

TEST(ProbeMapping, OutsideTheDiscIsNothing) {
  EXPECT_FALSE(probeUvToDirection({0.0f, 0.0f}).has_value());
  EXPECT_FALSE(probeUvToDirection({1.0f, 1.0f}).has_value());
  EXPECT_FALSE(probeUvToDirection({0.5f, 1.01f}).has_value());
  EXPECT_FALSE(probeUvToDirection({0.86f, 0.86f}).has_value());
  EXPECT_TRUE(probeUvToDirection({0.5f, 1.0f}).has_value());
}

TEST(ProbeMapping, BehindTheBallIsTheRimWithoutNaN) {
  const glm::vec2 uv = directionToProbeUv({0, 0, -1});
  ASSERT_TRUE(std::isfinite(uv.x) && std::isfinite(uv.y));
  EXPECT_NEAR(glm::length(uv * 2.0f - 1.0f), 1.0f, 1e-6f);
  expectNear(*probeUvToDirection(uv), {0, 0, -1}, 1e-6f);
  // Almost behind: still finite, and on the rim side of the disc.
  const glm::vec2 near = directionToProbeUv(glm::normalize(glm::vec3(1e-7f, 0, -1)));
  EXPECT_NEAR(glm::length(near * 2.0f - 1.0f), 1.0f, 1e-6f);
  EXPECT_GT(near.x, 0.99f);
  const glm::vec2 zero = directionToProbeUv({0, 0, 0});
  EXPECT_TRUE(std::isfinite(zero.x) && std::isfinite(zero.y));
}

TEST(ProbeMapping, EquirectRoundTrip) {
  for (const glm::vec3& d : sphereDirections()) {
    const glm::vec2 uv = directionToEquirectUv(d);
    EXPECT_GE(uv.x, 0.0f);
    EXPECT_LT(uv.x, 1.0f);
    EXPECT_GE(uv.y, 0.0f);
    EXPECT_LE(uv.y, 1.0f);
    expectNear(equirectUvToDirection(uv), d, 1e-5f);
  }
  for (int y = 1; y < 32; ++y)
    for (int x = 0; x < 64; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / 64.0f, float(y) / 32.0f);
      const glm::vec2 back = directionToEquirectUv(equirectUvToDirection(uv));
      EXPECT_NEAR(back.x, uv.x, 1e-5f);
      EXPECT_NEAR(back.y, uv.y, 1e-5f);
    }
}

TEST(ProbeMapping, EquirectConvention) {
  // The image centre is where the probe camera looks.
  expectNear(equirectUvToDirection({0.5f, 0.5f}), {0, 0, -1}, 1e-6f);
  const glm::vec2 centre = directionToEquirectUv({0, 0, -1});
  EXPECT_NEAR(centre.x, 0.5f, 1e-6f);
  EXPECT_NEAR(centre.y, 0.5f, 1e-6f);
  expectNear(equirectUvToDirection({0.75f, 0.5f}), {1, 0, 0}, 1e-6f);
  expectNear(equirectUvToDirection({0.25f, 0.5f}), {-1, 0, 0}, 1e-6f);
  expectNear(equirectUvToDirection({0.0f, 0.5f}), {0, 0, 1}, 1e-6f);
  expectNear(equirectUvToDirection({0.3f, 1.0f}), {0, 1, 0}, 1e-6f);  // top row: up
  expectNear(equirectUvToDirection({0.3f, 0.0f}), {0, -1, 0}, 1e-6f);
  EXPECT_NEAR(directionToEquirectUv({0, 1, 0}).y, 1.0f, 1e-6f);
  // Wrapping: u and u + 1 are the same longitude.
  expectNear(equirectUvToDirection({1.2f, 0.4f}), equirectUvToDirection({0.2f, 0.4f}), 1e-5f);
}

}  // namespace
