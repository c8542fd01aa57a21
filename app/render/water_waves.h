#pragma once
// The water of shaders/water.vert, on the CPU: a sum of Gerstner
// (trochoidal) waves on the plane. Each wave moves a point of the resting
// surface round a circle, up and down by its amplitude and back and forth
// along its direction by the choppiness times that, so crests sharpen and
// troughs flatten as on real water. Deep water's dispersion relation,
// omega^2 = g k, sets each wave's speed from its length: long waves run
// faster. A floating object asks where the surface is above a point
// (surfaceAbove); tests/gl/test_water.cpp holds the shader to these numbers
// through transform feedback, so the table below and the shader's stay one
// definition.
#include <array>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace ps::render {

struct WaterSettings {
  double amplitude = 0.05;   // heightAmplitude: the largest wave's share sums with the rest to this, world units
  double frequency = 4.0;    // heightFrequency: crests of the longest wave across the plane's 2 units
  double time = 0.0;         // seconds
  double windDegrees = 30.0;  // windAngle: the longest wave's heading, from +x towards -z (as uv's v grows)
  double choppiness = 0.5;   // 0: sines; 1: crests as sharp as they get without folding over
};

// One wave of the spectrum, relative to the settings.
struct WaterWave {
  double length;        // times the longest wave's length
  double weight;        // share of the amplitude; the weights sum to 1
  double headingDegrees;  // from the wind's heading
  double phase;         // radians
};

inline constexpr std::array<WaterWave, 4> kWaterWaves{{
    {1.00, 0.50, 0.0, 0.0},
    {0.61, 0.27, 23.0, 1.3},
    {0.37, 0.15, -31.0, 2.1},
    {0.22, 0.08, 57.0, 0.4},
}};

// The plane is 2 world units across; the water reads as a pool 20 m across,
// so gravity is 9.81 m/s^2 at 10 m a unit.
inline constexpr double kMetresPerUnit = 10.0;
inline constexpr double kGravity = 9.81 / kMetresPerUnit;  // world units / s^2

struct WaterPoint {
  glm::dvec3 position;  // world space, the plane at y = 0
  glm::dvec3 normal;    // unit
};

// Where the point of the resting surface at (x, z) is at the settings' time,
// and its normal (from the analytic derivatives).
WaterPoint waterAt(const WaterSettings& s, glm::dvec2 restXZ);

// The surface point whose position lies above (x, z): waterAt moves points
// sideways, so its rest point is found by iteration.
WaterPoint surfaceAbove(const WaterSettings& s, glm::dvec2 xz);

// The model matrix of an object floating on water whose own model matrix is
// `waterModel`: the object's origin rises and falls with the surface above
// it (keeping its height over the resting plane) and its up axis turns to
// the surface's normal; the rest of `model` (rotation, scale) rides along.
// A hull does not follow every ripple under one point: with a `footprint`
// (the water-space radius it spans) the height is the mean of the surface
// at the origin and at four points that far along x and z, and the normal
// is the plane through the four's slopes. A footprint of 0 takes the one
// point's height and normal.
glm::dmat4 floatingModel(const glm::dmat4& model, const glm::dmat4& waterModel, const WaterSettings& s,
                         double footprint = 0.0);

// The choppiness the shader uses: at most what keeps the surface from
// folding over (the sum of k A Q over the waves stays at most 1).
double effectiveChoppiness(const WaterSettings& s);

}  // namespace ps::render
