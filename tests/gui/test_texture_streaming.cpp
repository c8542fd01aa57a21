// The window does not wait for its images (issue 14): they are decoded on a
// worker thread, the first frame of the scene draws with a placeholder (a
// flat normal map), and the image is uploaded and drawn after that frame is
// on screen. The normal map here is a 4096x4096 PNG (a second or more to
// decode and upload on llvmpipe); the first full scene frames are the
// placeholder's whatever the decode takes, as the window holds uploads
// until the scene is on screen, so the frame log's order is certain. The
// capture of the placeholder is taken while the window still says it is
// loading; on a machine fast enough to finish before the test looks, that
// capture is left unchecked and the test says so.
//
// With PS_CAPTURE_DIR set, the two captures (placeholder, then the normal
// map) are copied there, to look at.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "gui_test.h"
#include "ide_layout.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

constexpr int kWidth = 1280, kHeight = 800;

// Full-size scene frames in the frame log (ui/frame_log.h), and how many of
// them drew while an image was still being read.
struct SceneFrames {
  int whileLoading = 0;
  int loaded = 0;
  bool loadedAfterLoading = false;  // a loaded frame follows a loading one
};

SceneFrames sceneFrames(const fs::path& log) {
  SceneFrames out;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double frame = 0, uiMs = 0, frames = 0, lastFull = 0;
    int drawn = 0, divisor = 0, loading = -1;
    if (!(fields >> frame >> uiMs >> drawn >> frames >> divisor >> lastFull >> loading)) continue;
    if (drawn != 1 || divisor != 1) continue;
    if (loading == 1) ++out.whileLoading;
    if (loading == 0) {
      ++out.loaded;
      out.loadedAfterLoading = out.loadedAfterLoading || out.whileLoading > 0;
    }
  }
  return out;
}

// Ripples in every direction: a normal map that no lighting can mistake for a
// flat one. 4096 on a side: slow to decode and upload.
fs::path ripplePng(const fs::path& dir) {
  ps::Image image(4096, 4096, 3);
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float nx = 0.6f * std::sin(float(x) * 0.02f), ny = 0.6f * std::sin(float(y) * 0.027f);
      const float nz = std::sqrt(std::max(0.0f, 1.0f - nx * nx - ny * ny));
      float* p = image.at(x, y);
      p[0] = nx * 0.5f + 0.5f;
      p[1] = ny * 0.5f + 0.5f;
      p[2] = nz * 0.5f + 0.5f;
    }
  const fs::path file = dir / "ripples.png";
  if (!ps::io::writeImage(file, image)) return {};
  return file;
}

// The viewport's pixels in a capture: their mean, and the mean difference
// between horizontal neighbours (what a normal map's detail adds).
struct ViewportLook {
  double mean = -1, detail = -1;
  double blue = -1;  // the share of pixels that are the plane's blue (phong.frag's diffuse)
};

ViewportLook look(const fs::path& png) {
  ViewportLook out;
  auto image = ps::io::loadImage(png);
  if (!image) return out;
  const auto r = ps::test::ideLayout(kWidth, kHeight).viewport;
  double sum = 0, diff = 0;
  long n = 0, blue = 0;
  // The middle half of the panel: no tab bar, no banner, the plane itself.
  for (int y = int(r.y + r.height * 0.25f); y < int(r.y + r.height * 0.75f); ++y)
    for (int x = int(r.x + r.width * 0.25f); x < int(r.x + r.width * 0.75f); ++x) {
      const float* p = image->at(x, y);
      const float* q = image->at(x + 1, y);
      for (int c = 0; c < 3; ++c) {
        sum += p[c];
        diff += std::abs(p[c] - q[c]);
      }
      blue += p[2] > p[0] + 0.15f;
      ++n;
    }
  if (n == 0) return out;
  return {sum / (3.0 * n), diff / (3.0 * n), double(blue) / double(n)};
}

class TextureStreaming : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-texture-streaming-gui-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  void keepCapture(const fs::path& png, const std::string& name) const {
    const char* out = std::getenv("PS_CAPTURE_DIR");
    if (out == nullptr || *out == '\0') return;
    std::error_code ec;
    fs::copy_file(png, fs::path(out) / name, fs::copy_options::overwrite_existing, ec);
  }
  fs::path dir_;
};

TEST_F(TextureStreaming, TheFirstFrameDrawsBeforeALargeNormalMapAndALaterOneShowsIt) {
  const fs::path normals = ripplePng(dir_);
  ASSERT_FALSE(normals.empty());
  const fs::path log = dir_ / "frames.txt";
  const fs::path src(PS_SOURCE_DIR);
  GuiSession app(dir_, {"--window-size", std::to_string(kWidth) + "x" + std::to_string(kHeight), "--frame-log",
                        log.string(), (src / "shaders/default.vert").string(), (src / "shaders/phong.frag").string(),
                        (src / "images/lightprobe.jpg").string(), normals.string()});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  const auto textures = [&] { return app.state("textures").value_or(""); };

  // The first full scene frames drew while the normal map was being read.
  // The window holds the upload until the scene is on screen at the
  // Viewport's size with the panels around it (uploads=open), and that frame
  // stays on screen until the next one, which uploads.
  ASSERT_TRUE(waitFor([&] { return textures().find("uploads=open") != std::string::npos; }, std::chrono::seconds(60)))
      << "the window never showed its scene: " << textures() << "\nprogram log:\n" << app.log();
  // The frame that opened the uploads may be the first scene frame itself;
  // its frame-log line is written after its buffer swap, a moment after the
  // item map says uploads=open.
  ASSERT_TRUE(waitFor([&] { return sceneFrames(log).whileLoading + sceneFrames(log).loaded > 0; },
                      std::chrono::seconds(30)))
      << "no full scene frame in the frame log";
  const SceneFrames first = sceneFrames(log);
  EXPECT_GE(first.whileLoading, 1) << "the first scene frame waited for the normal map";
  const bool loadingBefore = textures().find("normalMap=loading") == 0;
  const fs::path before = dir_ / "placeholder.png";
  ASSERT_TRUE(app.capture(before));
  // The map is written before the frame that uploads is swapped: "loading"
  // after the capture means the capture shows the placeholder.
  const bool placeholderCaptured = loadingBefore && textures().find("normalMap=loading") == 0;
  keepCapture(before, "texture_placeholder.png");

  ASSERT_TRUE(waitFor([&] { return textures().find("normalMap=loaded") == 0; }, std::chrono::seconds(90)))
      << "the normal map never arrived: " << textures() << "\nprogram log:\n" << app.log();
  EXPECT_NE(textures().find("lightProbe=unused"), std::string::npos) << "phong.frag samples no probe: " << textures();
  ASSERT_TRUE(waitFor([&] { return sceneFrames(log).loadedAfterLoading; }, std::chrono::seconds(60)))
      << "no full scene frame after the normal map arrived; program log:\n" << app.log();
  // A few UI frames for the new scene image to reach the screen.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const fs::path after = dir_ / "loaded.png";
  ASSERT_TRUE(app.capture(after));
  keepCapture(after, "texture_loaded.png");

  const ViewportLook rippled = look(after);
  ASSERT_GE(rippled.mean, 0.0);
  EXPECT_GT(rippled.blue, 0.2) << "the plane is not in the middle of the viewport";
  EXPECT_EQ(app.log().find("cannot read"), std::string::npos) << app.log();
  if (!placeholderCaptured) {
    std::cout << "the normal map was in before the placeholder could be captured; that capture is not checked\n";
    return;
  }
  const ViewportLook flat = look(before);
  std::cout << "viewport detail: placeholder " << flat.detail << ", normal map " << rippled.detail
            << "; plane's share: " << flat.blue << ", " << rippled.blue << "\n";
  EXPECT_GT(flat.blue, 0.2) << "the placeholder frame shows no plane: was the scene on screen?";
  EXPECT_GT(rippled.detail, 2.0 * flat.detail + 0.002) << "the ripples do not show after the normal map arrived";
}

}  // namespace
