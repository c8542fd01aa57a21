// The water's maths on the CPU (render/water_waves.h), which a floating
// object reads: the normal is the cross product of the surface's own
// derivatives (checked against finite differences of the positions), each
// wave runs at deep water's speed, choppiness never folds the surface, and
// surfaceAbove finds the point above where it was asked.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "render/water_waves.h"

namespace {

using ps::render::WaterSettings;
using ps::render::waterAt;

constexpr WaterSettings kChoppy{0.06, 3.0, 1.7, 40.0, 0.9};

TEST(WaterWaves, TheNormalIsPerpendicularToTheSurfacesFiniteDifferences) {
  const double h = 1e-5;
  double worst = 0.0;
  for (double x = -1.0; x <= 1.0; x += 0.125)
    for (double z = -1.0; z <= 1.0; z += 0.125) {
      const glm::dvec3 dx = (waterAt(kChoppy, {x + h, z}).position - waterAt(kChoppy, {x - h, z}).position) / (2 * h);
      const glm::dvec3 dz = (waterAt(kChoppy, {x, z + h}).position - waterAt(kChoppy, {x, z - h}).position) / (2 * h);
      const glm::dvec3 expected = glm::normalize(glm::cross(dz, dx));
      const glm::dvec3 n = waterAt(kChoppy, {x, z}).normal;
      worst = std::max(worst, glm::length(n - expected));
      EXPECT_GT(n.y, 0.0) << "the normal points down at " << x << ", " << z;
    }
  EXPECT_LT(worst, 1e-6);
}

TEST(WaterWaves, FlatWaterIsThePlaneAndAmplitudeBoundsTheHeight) {
  WaterSettings flat = kChoppy;
  flat.amplitude = 0.0;
  const auto p = waterAt(flat, {0.3, -0.4});
  EXPECT_EQ(p.position, glm::dvec3(0.3, 0.0, -0.4));
  EXPECT_EQ(p.normal, glm::dvec3(0.0, 1.0, 0.0));
  for (double x = -1.0; x <= 1.0; x += 0.05)
    EXPECT_LE(std::abs(waterAt(kChoppy, {x, 0.2}).position.y), kChoppy.amplitude + 1e-12);
}

// One wave alone (the others weighted out by comparing two times): a crest
// moves at the deep-water phase speed omega / k = sqrt(g / k).
TEST(WaterWaves, TheLongestWaveRunsAtDeepWatersPhaseSpeed) {
  WaterSettings s{0.05, 4.0, 0.0, 0.0, 0.0};
  const double k = 6.28318530717958647692 / (2.0 / s.frequency);
  const double speed = std::sqrt(ps::render::kGravity / k);
  // With the heading along +x and no choppiness, h(x, t) is a sum of waves;
  // the longest's contribution is isolated by projecting onto its own sine
  // and cosine over 64 of its wavelengths (the others, of lengths no
  // multiple of it, average out), at two times.
  const auto phaseAt = [&](double t) {
    s.time = t;
    double sn = 0.0, cs = 0.0;
    const double length = 2.0 / s.frequency;
    const int n = 1 << 16;
    for (int i = 0; i < n; ++i) {
      const double x = 64.0 * length * i / n;
      const double y = waterAt(s, {x, 0.0}).position.y;
      sn += y * std::sin(k * x);
      cs += y * std::cos(k * x);
    }
    return std::atan2(cs, sn);
  };
  const double dt = 0.05;
  double shift = phaseAt(dt) - phaseAt(0.0);
  shift = std::remainder(shift, 6.28318530717958647692);
  // theta = k x - omega t: the phase at a fixed x falls by omega dt.
  EXPECT_NEAR(-shift / (k * dt), speed, speed * 0.02);
}

TEST(WaterWaves, ChoppinessNeverFoldsTheSurface) {
  WaterSettings steep{0.2, 16.0, 0.3, 10.0, 1.0};
  EXPECT_LT(ps::render::effectiveChoppiness(steep), 1.0) << "at the sliders' ends the limit must bite";
  // Along any line the moved points keep their order.
  double previous = -1e9;
  for (double x = -1.0; x <= 1.0; x += 1e-3) {
    const double moved = waterAt(steep, {x, 0.1}).position.x;
    EXPECT_GT(moved, previous - 1e-9) << "folded at x = " << x;
    previous = moved;
  }
}

TEST(WaterWaves, SurfaceAboveFindsThePointAboveTheAskedOne) {
  for (double x = -0.9; x <= 0.9; x += 0.3)
    for (double z = -0.9; z <= 0.9; z += 0.3) {
      const auto p = ps::render::surfaceAbove(kChoppy, {x, z});
      EXPECT_NEAR(p.position.x, x, 1e-9);
      EXPECT_NEAR(p.position.z, z, 1e-9);
    }
}

}  // namespace

namespace {

using ps::render::floatingModel;

glm::dmat4 translated(glm::dvec3 t, double scale) {
  glm::dmat4 m(scale);
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

TEST(FloatingModel, OnFlatWaterNothingMoves) {
  WaterSettings flat = kChoppy;
  flat.amplitude = 0.0;
  const glm::dmat4 model = translated({0.3, 0.1, -0.2}, 0.5);
  const glm::dmat4 out = floatingModel(model, glm::dmat4(1.0), flat);
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) EXPECT_NEAR(out[c][r], model[c][r], 1e-12);
}

// The object's origin rides the surface above it, keeping its height over
// the resting plane; its up axis turns to the surface's normal; its scale
// stays; and a moved, scaled water carries the object with it.
TEST(FloatingModel, TheOriginRidesTheSurfaceAndUpTurnsToItsNormal) {
  const glm::dvec3 at(0.3, 0.1, -0.2);
  for (const glm::dmat4& water : {glm::dmat4(1.0), translated({0.5, -0.25, 0.0}, 2.0)}) {
    const glm::dmat4 out = floatingModel(translated(at, 0.5), water, kChoppy);
    const glm::dvec3 local = glm::dvec3(glm::inverse(water) * glm::dvec4(at, 1.0));
    const auto surface = ps::render::surfaceAbove(kChoppy, {local.x, local.z});
    const double rise = (water * glm::dvec4(surface.position, 1.0)).y - (water * glm::dvec4(local.x, 0.0, local.z, 1.0)).y;
    EXPECT_NEAR(out[3].x, at.x, 1e-9);
    EXPECT_NEAR(out[3].z, at.z, 1e-9);
    EXPECT_NEAR(out[3].y, at.y + rise, 1e-9);
    EXPECT_GT(std::abs(rise), 1e-3) << "the test's point should be off the resting plane";
    const glm::dvec3 up = glm::normalize(glm::dvec3(out[1]));
    EXPECT_LT(glm::length(up - surface.normal), 1e-9) << "uniform scale keeps the normal's direction";
    EXPECT_NEAR(glm::length(glm::dvec3(out[0])), 0.5, 1e-9);
    EXPECT_NEAR(glm::dot(glm::dvec3(out[0]), glm::dvec3(out[1])), 0.0, 1e-9) << "the tilt must be a rotation";
  }
}

// With a footprint the height is the mean of five samples and the normal
// the four's slopes: smoother than under one point, still the same waves.
TEST(FloatingModel, AFootprintAveragesTheSurfaceUnderTheHull) {
  const glm::dvec3 at(0.3, 0.1, -0.2);
  const double r = 0.2;
  const glm::dmat4 out = floatingModel(translated(at, 0.5), glm::dmat4(1.0), kChoppy, r);
  const auto y = [](double x, double z) { return ps::render::surfaceAbove(kChoppy, {x, z}).position.y; };
  const double mean = (y(at.x, at.z) + y(at.x + r, at.z) + y(at.x - r, at.z) + y(at.x, at.z + r) + y(at.x, at.z - r)) / 5;
  EXPECT_NEAR(out[3].y, at.y + mean, 1e-9);
  const glm::dvec3 n = glm::normalize(
      glm::dvec3(-(y(at.x + r, at.z) - y(at.x - r, at.z)) / (2 * r), 1.0, -(y(at.x, at.z + r) - y(at.x, at.z - r)) / (2 * r)));
  EXPECT_LT(glm::length(glm::normalize(glm::dvec3(out[1])) - n), 1e-9);
}

}  // namespace
