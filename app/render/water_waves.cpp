#include "render/water_waves.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace ps::render {

namespace {

constexpr double kTau = 6.28318530717958647692;
constexpr double kDegrees = kTau / 360.0;

struct WaveTerms {
  glm::dvec2 direction;
  double k;          // wavenumber, radians per world unit
  double amplitude;  // world units
  double omega;      // radians per second
  double phase;
};

WaveTerms terms(const WaterSettings& s, const WaterWave& w) {
  const double heading = (s.windDegrees + w.headingDegrees) * kDegrees;
  const double longest = 2.0 / s.frequency;
  const double k = kTau / (longest * w.length);
  return {{std::cos(heading), -std::sin(heading)}, k, s.amplitude * w.weight, std::sqrt(kGravity * k), w.phase};
}

}  // namespace

double effectiveChoppiness(const WaterSettings& s) {
  double steepness = 0.0;
  for (const WaterWave& w : kWaterWaves) {
    const WaveTerms t = terms(s, w);
    steepness += t.k * t.amplitude;
  }
  const double chop = std::clamp(s.choppiness, 0.0, 1.0);
  return steepness > 0.0 ? std::min(chop, 1.0 / steepness) : chop;
}

WaterPoint waterAt(const WaterSettings& s, glm::dvec2 rest) {
  const double q = effectiveChoppiness(s);
  glm::dvec3 p(rest.x, 0.0, rest.y);
  // d position / d rest x and d rest z.
  glm::dvec3 dx(1.0, 0.0, 0.0), dz(0.0, 0.0, 1.0);
  for (const WaterWave& w : kWaterWaves) {
    const WaveTerms t = terms(s, w);
    const double theta = t.k * glm::dot(t.direction, rest) - t.omega * s.time + t.phase;
    const double c = std::cos(theta), sn = std::sin(theta);
    const double side = q * t.amplitude;
    p += glm::dvec3(side * t.direction.x * c, t.amplitude * sn, side * t.direction.y * c);
    // d theta / d rest = k * direction.
    const double ka = t.k * t.amplitude, ks = t.k * side;
    dx += glm::dvec3(-ks * t.direction.x * t.direction.x * sn, ka * t.direction.x * c,
                     -ks * t.direction.y * t.direction.x * sn);
    dz += glm::dvec3(-ks * t.direction.x * t.direction.y * sn, ka * t.direction.y * c,
                     -ks * t.direction.y * t.direction.y * sn);
  }
  return {p, glm::normalize(glm::cross(dz, dx))};
}

WaterPoint surfaceAbove(const WaterSettings& s, glm::dvec2 xz) {
  // rest + sideways(rest) = xz: a fixed point, and a contraction while the
  // surface does not fold over (effectiveChoppiness keeps it so).
  glm::dvec2 rest = xz;
  WaterPoint at = waterAt(s, rest);
  for (int i = 0; i < 32; ++i) {
    const glm::dvec2 miss = glm::dvec2(at.position.x, at.position.z) - xz;
    if (glm::length(miss) < 1e-12) break;
    rest -= miss;
    at = waterAt(s, rest);
  }
  return at;
}

}  // namespace ps::render
