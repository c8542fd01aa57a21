#include "io/image_io.h"
#include "io/probe_convert.h"
#include "base/probe_mapping.h"

#include <glm/geometric.hpp>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <string>

namespace {

namespace fs = std::filesystem;
using ps::io::equirectToProbe;
using ps::io::ProbeSettings;
using ps::Image;

// An equirect whose texel colours are f(direction of the texel centre).
Image environment(int w, int h, const std::function<glm::vec3(glm::vec3)>& f) {
  Image img(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const glm::vec2 uv((float(x) + 0.5f) / float(w), 1.0f - (float(y) + 0.5f) / float(h));
      const glm::vec3 c = f(ps::equirectUvToDirection(uv));
      float* p = img.at(x, y);
      p[0] = c.r, p[1] = c.g, p[2] = c.b;
    }
  return img;
}

glm::vec3 smoothPattern(glm::vec3 d) { return d * 0.5f + 0.5f; }

glm::vec2 pixelUv(int x, int y, int size) {
  return {(float(x) + 0.5f) / float(size), 1.0f - (float(y) + 0.5f) / float(size)};
}

float discRadius(int x, int y, int size) { return glm::length(pixelUv(x, y, size) * 2.0f - 1.0f); }

Image convert(const Image& env, ProbeSettings s) {
  auto probe = equirectToProbe(env, s);
  EXPECT_TRUE(probe.ok()) << (probe.ok() ? "" : probe.error());
  return probe.ok() ? std::move(probe).value() : Image(1, 1, 3);
}

TEST(ProbeConvert, ProbeShowsTheEnvironmentInTheRightDirection) {
  const int size = 128;
  const Image probe = convert(environment(512, 256, smoothPattern), {.size = size});
  ASSERT_EQ(probe.width, size);
  ASSERT_EQ(probe.channels, 3);
  float worst = 0.0f;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      if (discRadius(x, y, size) > 0.9f) continue;  // the rim is blurred by design
      const glm::vec3 want = smoothPattern(*ps::probeUvToDirection(pixelUv(x, y, size)));
      const float* got = probe.at(x, y);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(got[c] - want[c]));
    }
  EXPECT_LT(worst, 0.02f);
}

TEST(ProbeConvert, ZenithIsNotSmearedAcrossThePole) {
  // Near the pole a footprint spans the whole equirect width but few rows; a
  // filter that picked one square mip level for it would return grey.
  const int size = 256;
  const Image probe =
      convert(environment(1024, 512, [](glm::vec3 d) { return glm::vec3(d.y > 0.95f ? 1.0f : 0.0f); }),
              {.size = size});
  const glm::vec2 uv = ps::directionToProbeUv({0, 1, 0});
  EXPECT_GT(probe.at(int(uv.x * size), int((1.0f - uv.y) * size))[0], 0.95f);
}

TEST(ProbeConvert, ConstantEnvironmentGivesAConstantDisc) {
  const int size = 96;
  const Image probe = convert(environment(256, 128, [](glm::vec3) { return glm::vec3(0.25f, 0.5f, 2.0f); }),
                              {.size = size, .exposure = 1.0f});
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float r = discRadius(x, y, size);
      const float* p = probe.at(x, y);
      if (r < 1.0f - 1.5f * 2.0f / size) {
        EXPECT_NEAR(p[0], 0.5f, 1e-5f);  // exposure 1 doubles
        EXPECT_NEAR(p[1], 1.0f, 1e-5f);
        EXPECT_NEAR(p[2], 4.0f, 1e-5f);
      } else if (r > 1.0f + 1.5f * 2.0f / size) {
        EXPECT_EQ(p[0] + p[1] + p[2], 0.0f) << x << "," << y;
      } else {
        EXPECT_LE(p[2], 4.0f + 1e-5f);  // partial cover: between black and the colour
      }
    }
}

TEST(ProbeConvert, RimOfACheckerIsGreyNotNoise) {
  // A one-texel checker averages to 0.5 over any footprint wider than a
  // couple of texels, as every rim pixel's is. Point sampling would give
  // 0s and 1s, plain supersampling noise of about 0.5/samplesPerAxis.
  const int w = 1024, h = 512, size = 256;
  Image env(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) env.at(x, y)[c] = float((x + y) % 2);
  const Image probe = convert(env, {.size = size});
  double sum = 0.0, sq = 0.0;
  int count = 0;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const float r = discRadius(x, y, size);
      if (r < 0.93f || r > 0.99f) continue;
      const double dev = probe.at(x, y)[1] - 0.5;
      sum += dev, sq += dev * dev, ++count;
    }
  ASSERT_GT(count, 500);
  EXPECT_LT(std::abs(sum / count), 0.01);
  EXPECT_LT(std::sqrt(sq / count), 0.02);
}

TEST(ProbeConvert, RejectsBadSettings) {
  const Image env = environment(8, 4, smoothPattern);
  EXPECT_FALSE(equirectToProbe(env, {.size = 0}).ok());
  EXPECT_FALSE(equirectToProbe(env, {.samplesPerAxis = 0}).ok());
  EXPECT_FALSE(equirectToProbe(env, {.exposure = NAN}).ok());
  EXPECT_FALSE(equirectToProbe(Image(), {}).ok());
  EXPECT_TRUE(equirectToProbe(Image(1, 1, 1), {.size = 4}).ok());  // tiny and grey still work
}

TEST(ProbeConvert, ToneMapIsDisplayRange) {
  Image hdr(5, 1, 4);
  hdr.pixels = {0, 0.18f, 1, 0.5f, 4, 100, 1e6f, 2, -1, NAN, 0.5f, 1, 0, 0, 0, 0, 1, 1, 1, 1};
  const Image ldr = ps::io::toneMapToDisplay(hdr);
  for (float v : ldr.pixels) {
    EXPECT_GE(v, 0.0f);
    EXPECT_LE(v, 1.0f);
  }
  EXPECT_EQ(ldr.pixels[0], 0.0f);           // black stays black
  EXPECT_GT(ldr.pixels[5], 0.99f);          // very bright goes to white
  EXPECT_LT(ldr.pixels[1], ldr.pixels[2]);  // monotonic
  EXPECT_LT(ldr.pixels[2], ldr.pixels[4]);
  EXPECT_EQ(ldr.pixels[3], 0.5f);            // alpha untouched
  EXPECT_EQ(ldr.pixels[7], 1.0f);            // alpha clamped
  EXPECT_NEAR(ldr.pixels[1], 0.55f, 0.03f);  // mid grey lands mid-range after sRGB
}

class ProbeFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ps_probe_convert_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const fs::path courtyard_ = fs::path(PS_SOURCE_DIR) / "assets" / "hdri" / "courtyard.exr";
};

TEST_F(ProbeFiles, CourtyardConvertsWithoutNaN) {
  auto env = ps::io::loadImage(courtyard_);
  ASSERT_TRUE(env.ok()) << env.error();
  const Image probe = convert(*env, {.size = 512});
  for (float v : probe.pixels) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f);
}

TEST_F(ProbeFiles, ConvertFileWritesFloatsOrDisplayValues) {
  const ProbeSettings s{.size = 64};
  ASSERT_TRUE(ps::io::convertProbeFile(courtyard_, dir_ / "p.exr", s).ok());
  ASSERT_TRUE(ps::io::convertProbeFile(courtyard_, dir_ / "p.jpg", s).ok());
  auto exr = ps::io::loadImage(dir_ / "p.exr");
  auto jpg = ps::io::loadImage(dir_ / "p.jpg");
  ASSERT_TRUE(exr.ok() && jpg.ok());
  float maxExr = 0.0f, maxJpg = 0.0f;
  for (float v : exr->pixels) maxExr = std::max(maxExr, v);
  for (float v : jpg->pixels) maxJpg = std::max(maxJpg, v);
  EXPECT_GT(maxExr, 1.0f);  // linear HDR kept
  EXPECT_LE(maxJpg, 1.0f);
  EXPECT_GT(maxJpg, 0.9f);
}

TEST_F(ProbeFiles, ConvertErrorsNameTheFile) {
  const ps::Status missing = ps::io::convertProbeFile(dir_ / "none.exr", dir_ / "p.jpg", {});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("none.exr"), std::string::npos) << missing.error();
  const ps::Status badOut = ps::io::convertProbeFile(courtyard_, dir_ / "nodir" / "p.jpg", {.size = 16});
  ASSERT_FALSE(badOut.ok());
  EXPECT_NE(badOut.error().find("p.jpg"), std::string::npos) << badOut.error();
}

}  // namespace
