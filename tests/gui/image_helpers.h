#pragma once
// What the GUI tests that compare pictures share: reading a screenshot or a
// reference render, their mean difference, and keeping a capture to look at.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "base/image.h"
#include "gui_session.h"
#include "io/image_io.h"

namespace ps::test {

// The image, or an empty one with a test failure recorded.
inline ps::Image loadPicture(const std::filesystem::path& p) {
  auto image = ps::io::loadImage(p);
  EXPECT_TRUE(image.ok()) << (image.ok() ? "" : image.error());
  return image.ok() ? std::move(*image) : ps::Image{};
}

// The mean difference over RGB, in [0, 1]; 1 for images of different sizes.
inline double meanDifference(const ps::Image& a, const ps::Image& b) {
  if (a.width != b.width || a.height != b.height || a.empty()) return 1.0;
  double sum = 0.0;
  for (int y = 0; y < a.height; ++y)
    for (int x = 0; x < a.width; ++x)
      for (int c = 0; c < 3; ++c) sum += std::abs(double(a.at(x, y)[c]) - double(b.at(x, y)[c]));
  return sum / (3.0 * a.width * a.height);
}

// Pixels of the fallback program's magenta stripes
// (shader/fallback_shaders.cpp), which no shipped or test shader draws.
inline int fallbackPixels(const ps::Image& image) {
  int count = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      count += p[0] > 0.9f && p[1] < 0.1f && p[2] > 0.9f;
    }
  return count;
}

// Grabs the window until it shows at least `least` fallback pixels, 20
// times at most; returns the last count. The last capture stays at png.
inline int waitForFallbackPixels(GuiSession& app, const std::filesystem::path& png, int least) {
  int count = 0;
  for (int attempt = 0; attempt < 20 && count < least; ++attempt) {
    if (!app.capture(png)) return 0;
    count = fallbackPixels(loadPicture(png));
  }
  return count;
}

// Copies a capture to PS_CAPTURE_DIR as prefix + its name, when that is set.
inline void keepCapture(const std::filesystem::path& png, const std::string& prefix) {
  const char* out = std::getenv("PS_CAPTURE_DIR");
  if (out == nullptr || *out == '\0') return;
  std::error_code ec;
  std::filesystem::copy_file(png, std::filesystem::path(out) / (prefix + png.filename().string()),
                             std::filesystem::copy_options::overwrite_existing, ec);
}

}  // namespace ps::test
