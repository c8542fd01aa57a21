#include "io/image_io.h"
#include "io/normal_map_gen.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

namespace {

namespace fs = std::filesystem;
using ps::io::NormalMapSettings;
using ps::Image;

glm::vec3 decode(const Image& img, int x, int y) {
  const float* p = img.at(x, y);
  return glm::vec3(p[0], p[1], p[2]) * 2.0f - 1.0f;
}

TEST(NormalMapGen, UnitNormalsPointingUp) {
  const Image img = ps::io::makeRippleNormalMap({.size = 128});
  ASSERT_EQ(img.width, 128);
  ASSERT_EQ(img.height, 128);
  ASSERT_EQ(img.channels, 3);
  float minZ = 1.0f;
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x) {
      const glm::vec3 n = decode(img, x, y);
      EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
      EXPECT_GT(n.z, std::abs(n.x));  // blue dominant
      EXPECT_GT(n.z, std::abs(n.y));
      minZ = std::min(minZ, n.z);
    }
  EXPECT_LT(minZ, 0.95f);  // and not flat: there are ripples
}

TEST(NormalMapGen, DecodedNormalMatchesTheGradient) {
  const NormalMapSettings s{.size = 64};
  const Image img = ps::io::makeRippleNormalMap(s);
  for (int y = 0; y < 64; y += 7)
    for (int x = 0; x < 64; x += 5) {
      const glm::vec2 uv((float(x) + 0.5f) / 64.0f, 1.0f - (float(y) + 0.5f) / 64.0f);
      const glm::vec2 g = ps::io::rippleGradient(s, uv);
      const glm::vec3 n = decode(img, x, y);
      EXPECT_NEAR(-n.x / n.z, g.x, 1e-4f);
      EXPECT_NEAR(-n.y / n.z, g.y, 1e-4f);
    }
}

TEST(NormalMapGen, GradientIsTheHeightsDerivative) {
  // The analytic derivative against central differences of the height.
  const NormalMapSettings s{};
  const float h = 1e-3f;
  for (float u = 0.013f; u < 1.0f; u += 0.093f)
    for (float v = 0.007f; v < 1.0f; v += 0.087f) {
      const glm::vec2 g = ps::io::rippleGradient(s, {u, v});
      const float du = (ps::io::rippleHeight(s, {u + h, v}) - ps::io::rippleHeight(s, {u - h, v})) / (2 * h);
      const float dv = (ps::io::rippleHeight(s, {u, v + h}) - ps::io::rippleHeight(s, {u, v - h})) / (2 * h);
      EXPECT_NEAR(g.x, du, 0.01f + 0.02f * std::abs(du)) << u << "," << v;
      EXPECT_NEAR(g.y, dv, 0.01f + 0.02f * std::abs(dv)) << u << "," << v;
    }
  const glm::vec2 centre = ps::io::rippleGradient({.sources = 1}, {0.5f, 0.5f});
  EXPECT_NEAR(glm::length(centre), 0.0f, 1e-6f);  // the drop's centre is a smooth peak
}

TEST(NormalMapGen, GreenPointsUpTheImage) {
  // One drop, height peaking at its centre: just below the centre the
  // surface slopes down towards the bottom of the image, so its normal leans
  // down the image (-v): green below one half. Just above, above one half.
  const NormalMapSettings s{.size = 255, .rings = 4, .sources = 1};  // odd: pixel 127 is the centre
  const Image img = ps::io::makeRippleNormalMap(s);
  EXPECT_GT(ps::io::rippleHeight(s, {0.5f, 0.5f}), ps::io::rippleHeight(s, {0.5f, 0.48f}));
  EXPECT_LT(img.at(127, 132)[1], 0.5f - 0.05f);  // row 132 is below the centre
  EXPECT_GT(img.at(127, 122)[1], 0.5f + 0.05f);
  EXPECT_GT(img.at(132, 127)[0], 0.5f + 0.05f);  // red: right of the peak leans +u
  EXPECT_NEAR(img.at(127, 132)[0], 0.5f, 1e-4f);
}

TEST(NormalMapGen, TilesSeamlessly) {
  const NormalMapSettings s{};
  for (float t = 0.0f; t < 1.0f; t += 0.0371f) {
    EXPECT_NEAR(ps::io::rippleHeight(s, {0.0f, t}), ps::io::rippleHeight(s, {1.0f, t}), 1e-5f);
    EXPECT_NEAR(ps::io::rippleHeight(s, {t, 0.0f}), ps::io::rippleHeight(s, {t, 1.0f}), 1e-5f);
    const glm::vec2 a = ps::io::rippleGradient(s, {0.0f, t}), b = ps::io::rippleGradient(s, {1.0f, t});
    EXPECT_NEAR(a.x, b.x, 1e-3f);
    EXPECT_NEAR(a.y, b.y, 1e-3f);
  }
  // In the image: the step across the wrap (last column to first) is no
  // larger than a step between neighbouring columns inside the image.
  const Image img = ps::io::makeRippleNormalMap({.size = 128});
  float inside = 0.0f, across = 0.0f;
  for (int y = 0; y < 128; ++y) {
    across = std::max(across, glm::length(decode(img, 0, y) - decode(img, 127, y)));
    across = std::max(across, glm::length(decode(img, y, 0) - decode(img, y, 127)));
    for (int x = 1; x < 128; ++x) {
      inside = std::max(inside, glm::length(decode(img, x, y) - decode(img, x - 1, y)));
      inside = std::max(inside, glm::length(decode(img, y, x) - decode(img, y, x - 1)));
    }
  }
  EXPECT_LE(across, inside * 1.05f);
}

TEST(NormalMapGen, GradientIsContinuousIncludingTheTileEdges) {
  // Periodicity alone would also hold for a field cut at the tile edge (or
  // halfway between drops) and wrapped; continuity is what makes it seamless.
  // Between samples h apart the slope changes by at most |H''| h, and |H''| is
  // about strength * 2 pi * crests per tile (0.5 * 2 pi * 20) for the defaults.
  const NormalMapSettings s{};
  const float h = 2.5e-4f, bound = 2.0f * h * 0.5f * 6.2832f * 20.0f;
  float worst = 0.0f;
  for (float v = 0.031f; v < 1.0f; v += 0.125f) {
    glm::vec2 prevU = ps::io::rippleGradient(s, {-h, v}), prevV = ps::io::rippleGradient(s, {v, -h});
    for (float u = 0.0f; u <= 1.0f + h; u += h) {
      const glm::vec2 gu = ps::io::rippleGradient(s, {u, v}), gv = ps::io::rippleGradient(s, {v, u});
      worst = std::max({worst, glm::length(gu - prevU), glm::length(gv - prevV)});
      prevU = gu, prevV = gv;
    }
  }
  EXPECT_LT(worst, bound);
}

TEST(NormalMapGen, WritesAPng) {
  const fs::path file = fs::temp_directory_path() / ("ps_normalmap_" + std::to_string(::getpid()) + ".png");
  ASSERT_TRUE(ps::io::writeNormalMapFile(file, {.size = 32}).ok());
  auto img = ps::io::loadImage(file);
  fs::remove(file);
  ASSERT_TRUE(img.ok()) << img.error();
  EXPECT_EQ(img->width, 32);
  EXPECT_NEAR(glm::length(decode(*img, 5, 9)), 1.0f, 0.02f);  // 8-bit quantisation
  const ps::Status bad = ps::io::writeNormalMapFile(file, {.size = 0});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find(file.string()), std::string::npos) << bad.error();
}

}  // namespace
