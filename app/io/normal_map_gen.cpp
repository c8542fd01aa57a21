#include "io/normal_map_gen.h"

#include "io/image_io.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cassert>
#include <cmath>
#include <numbers>
#include <string>

namespace ps::io {

namespace {

constexpr float kTwoPi = 2.0f * std::numbers::pi_v<float>;

struct Drop {
  glm::vec2 centre;
  float amplitude;   // relative to the main drop's
  float wavenumber;  // relative to the main drop's
};

// Placed off any symmetry so the interference looks like a pond, not a tile.
constexpr Drop kDrops[] = {
    {{0.5f, 0.5f}, 1.0f, 1.0f},
    {{0.17f, 0.23f}, 0.55f, 1.35f},
    {{0.81f, 0.72f}, 0.45f, 0.8f},
    {{0.76f, 0.16f}, 0.35f, 1.7f},
};

std::string checkSettings(const NormalMapSettings& s) {
  if (s.size < 1 || s.size > 16384)
    return "normal map size " + std::to_string(s.size) + " is outside 1..16384";
  if (s.rings < 1 || s.rings > 1000) return "ring count " + std::to_string(s.rings) + " is outside 1..1000";
  if (!(s.strength >= 0.0f && s.strength <= 10.0f)) return "ripple strength must lie in 0..10";
  if (s.sources < 1 || s.sources > 4) return "drop count " + std::to_string(s.sources) + " is outside 1..4";
  if (!(s.falloff >= 0.02f && s.falloff <= 1.0f)) return "ripple falloff must lie in 0.02..1";
  return {};
}

// Each drop is h(r) = A cos(2 pi k r) exp(-(r/falloff)^2), summed over its
// copies on the unit lattice so that H is periodic. The copies further than
// `reach` tiles away weigh below exp(-18) and are left out.
template <class Visit>
void forEachDropCopy(const NormalMapSettings& s, glm::vec2 uv, Visit visit) {
  const int reach = std::max(1, int(std::ceil(4.3f * s.falloff - 0.5f)));
  const float k0 = 2.0f * float(s.rings);  // crests per tile width
  for (int i = 0; i < s.sources; ++i) {
    const Drop& drop = kDrops[i];
    const float k = k0 * drop.wavenumber;
    // Peak slope of a ripple is about A * 2 pi k.
    const float amplitude = s.strength * drop.amplitude / (kTwoPi * k);
    glm::vec2 base = uv - drop.centre;
    base -= glm::floor(base + 0.5f);  // nearest copy first, in [-0.5, 0.5)
    for (int m = -reach; m <= reach; ++m)
      for (int n = -reach; n <= reach; ++n)
        visit(base + glm::vec2(float(m), float(n)), amplitude, kTwoPi * k);
  }
}

}  // namespace

float rippleHeight(const NormalMapSettings& s, glm::vec2 uv) {
  float h = 0.0f;
  forEachDropCopy(s, uv, [&](glm::vec2 offset, float a, float omega) {
    const float r = glm::length(offset);
    h += a * std::cos(omega * r) * std::exp(-(r * r) / (s.falloff * s.falloff));
  });
  return h;
}

glm::vec2 rippleGradient(const NormalMapSettings& s, glm::vec2 uv) {
  glm::vec2 g(0.0f);
  const float inv2 = 1.0f / (s.falloff * s.falloff);
  forEachDropCopy(s, uv, [&](glm::vec2 offset, float a, float omega) {
    const float r = glm::length(offset);
    // grad h = h'(r) offset / r; sin(omega r)/r tends to omega at the centre,
    // where the ripple is smooth.
    const float sinOverR = r > 1e-6f ? std::sin(omega * r) / r : omega;
    const float dhdrOverR =
        -a * std::exp(-r * r * inv2) * (omega * sinOverR + 2.0f * inv2 * std::cos(omega * r));
    g += dhdrOverR * offset;
  });
  return g;
}

ps::Image makeRippleNormalMap(const NormalMapSettings& settings) {
  assert(checkSettings(settings).empty());
  const int size = settings.size;
  ps::Image image(size, size, 3);
  for (int row = 0; row < size; ++row)
    for (int col = 0; col < size; ++col) {
      const glm::vec2 uv((float(col) + 0.5f) / float(size), 1.0f - (float(row) + 0.5f) / float(size));
      const glm::vec2 g = rippleGradient(settings, uv);
      const glm::vec3 n = glm::normalize(glm::vec3(-g.x, -g.y, 1.0f));
      float* px = image.at(col, row);
      for (int c = 0; c < 3; ++c) px[c] = n[c] * 0.5f + 0.5f;
    }
  return image;
}

Status writeNormalMapFile(const std::filesystem::path& out, const NormalMapSettings& settings) {
  if (std::string problem = checkSettings(settings); !problem.empty())
    return fail("cannot write " + out.string() + ": " + problem);
  return writeImage(out, makeRippleNormalMap(settings));
}

}  // namespace ps::io
