#include "render/water_waves.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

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

glm::dmat4 floatingModel(const glm::dmat4& model, const glm::dmat4& waterModel, const WaterSettings& s,
                         double footprint) {
  const glm::dmat4 toWater = glm::inverse(waterModel);
  const glm::dvec3 origin(model[3]);
  const glm::dvec3 local(toWater * glm::dvec4(origin, 1.0));
  const auto surface = [&s](double x, double z) { return surfaceAbove(s, {x, z}); };
  const WaterPoint centre = surface(local.x, local.z);
  glm::dvec3 below = centre.position;  // the surface the object rides, water space
  glm::dvec3 localNormal = centre.normal;
  if (footprint > 0.0) {
    const double r = footprint;
    const double east = surface(local.x + r, local.z).position.y, west = surface(local.x - r, local.z).position.y;
    const double south = surface(local.x, local.z + r).position.y, north = surface(local.x, local.z - r).position.y;
    below = {local.x, (centre.position.y + east + west + south + north) / 5.0, local.z};
    localNormal = glm::normalize(glm::dvec3(-(east - west) / (2.0 * r), 1.0, -(south - north) / (2.0 * r)));
  }
  // The surface's rise above the resting plane at the object's place, and
  // its normal, in world space.
  const glm::dvec3 rest(waterModel * glm::dvec4(local.x, 0.0, local.z, 1.0));
  const glm::dvec3 risen(waterModel * glm::dvec4(local.x, below.y, local.z, 1.0));
  const glm::dvec3 up = glm::normalize(glm::dvec3(waterModel[1]));
  const glm::dvec3 normal = glm::normalize(glm::transpose(glm::inverse(glm::dmat3(waterModel))) * localNormal);
  // The shortest rotation taking up to the normal (Rodrigues' formula).
  const glm::dvec3 axis = glm::cross(up, normal);
  const double sine = glm::length(axis), cosine = glm::dot(up, normal);
  glm::dmat3 tilt(1.0);
  if (sine > 1e-12) {
    const glm::dvec3 k = axis / sine;
    const glm::dmat3 K(0.0, k.z, -k.y, -k.z, 0.0, k.x, k.y, -k.x, 0.0);
    tilt = glm::dmat3(1.0) + sine * K + (1.0 - cosine) * K * K;
  }
  glm::dmat4 out = glm::dmat4(tilt * glm::dmat3(model));
  out[3] = glm::dvec4(origin + (risen - rest), 1.0);
  return out;
}

}  // namespace ps::render
