#include "base/probe_mapping.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ps {

namespace {

constexpr float kPi = std::numbers::pi_v<float>;

}  // namespace

glm::vec2 directionToProbeUv(glm::vec3 d) {
  const float len = glm::length(d);
  if (len > 0.0f) d /= len;
  const float planar = std::hypot(d.x, d.y);
  glm::vec2 n;
  if (len > 0.0f && d.z >= 0.0f) {
    // n = (d + c) / |d + c| with |d + c| = sqrt(2(1 + d.z)), which is
    // well conditioned on the camera-facing side.
    n = glm::vec2(d.x, d.y) / std::sqrt(2.0f * (1.0f + d.z));
  } else if (planar > 0.0f) {
    // Behind the ball 1 + d.z cancels, so take |n.xy| = sqrt((1 - d.z)/2)
    // (exact for a unit d) and the azimuth from d.xy instead.
    n = glm::vec2(d.x, d.y) / planar * std::sqrt(0.5f * (1.0f - d.z));
  } else {
    // d = -c (or no direction at all): every rim point reflects it; pick the
    // top of the rim.
    n = glm::vec2(0.0f, 1.0f);
  }
  return n * 0.5f + 0.5f;
}

std::optional<glm::vec3> probeUvToDirection(glm::vec2 uv) {
  const float x = 2.0f * uv.x - 1.0f;
  const float y = 2.0f * uv.y - 1.0f;
  const float r2 = x * x + y * y;
  if (r2 > 1.0f) return std::nullopt;
  const float nz = std::sqrt(1.0f - r2);
  // d = reflect(-c, n) = 2 (n.c) n - c, a unit vector up to rounding.
  return glm::normalize(glm::vec3(2.0f * nz * x, 2.0f * nz * y, 2.0f * nz * nz - 1.0f));
}

glm::vec2 directionToEquirectUv(glm::vec3 d) {
  // Both angles from atan2, which needs no normalised d and, unlike asin,
  // stays accurate near the poles. Longitude is measured from -z towards +x.
  const float lon = std::atan2(d.x, -d.z);  // [-pi, pi]
  const float lat = std::atan2(d.y, std::hypot(d.x, d.z));
  float u = lon / (2.0f * kPi) + 0.5f;
  if (u >= 1.0f) u -= 1.0f;  // lon = pi, and rounding just below it
  return glm::vec2(u, lat / kPi + 0.5f);
}

glm::vec3 equirectUvToDirection(glm::vec2 uv) {
  const float lon = (uv.x - 0.5f) * 2.0f * kPi;
  const float lat = (std::clamp(uv.y, 0.0f, 1.0f) - 0.5f) * kPi;
  const float cl = std::cos(lat);
  return glm::vec3(std::sin(lon) * cl, std::sin(lat), -std::cos(lon) * cl);
}

}  // namespace ps
