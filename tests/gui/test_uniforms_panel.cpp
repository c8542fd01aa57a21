// The Uniforms panel in the real window: with displacement.vert and
// phong.frag, the right column under the Shaders panel shows the panel's
// text and the materialDiffuse colour swatch.
//
// It also takes the README's screenshot of the IDE: with PS_SCREENSHOT_OUT
// set, the capture is written there as well:
//   PS_SCREENSHOT_OUT=images/ide_uniforms.png xvfb-run -a build/tests/gui/gui_tests --gtest_filter='UniformsPanel*'
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <thread>

#include "gui_test.h"
#include "ide_layout.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;

namespace {

// The Uniforms panel in the IDE's default layout (ide_layout.h): in the
// right column, under the Shaders panel.
struct Region {
  int x0, y0, x1, y1;
};

Region uniformsBody(const ps::Image& shot) {
  const ps::ui::PanelRect p = ps::test::ideLayout(shot.width, shot.height).uniforms;
  // Inside the panel, below its title bar and clear of its borders.
  return {int(p.x) + 8, int(p.y) + 26, int(p.x + p.width) - 8, int(p.y + p.height) - 6};
}

struct RegionStats {
  int pixels = 0;
  int bright = 0;    // text: ImGui draws it near white on a dark background
  int swatch = 0;    // pixels of materialDiffuse's default colour (0.1, 0.3, 0.8)
  float minLuma = 1.0f, maxLuma = 0.0f;
};

RegionStats stats(const ps::Image& shot, Region r) {
  RegionStats s;
  for (int y = std::max(r.y0, 0); y < std::min(r.y1, shot.height); ++y) {
    for (int x = std::max(r.x0, 0); x < std::min(r.x1, shot.width); ++x) {
      const float* p = shot.at(x, y);
      const float luma = 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2];
      ++s.pixels;
      s.bright += luma > 0.6f;
      s.swatch += std::abs(p[0] - 0.1f) < 0.03f && std::abs(p[1] - 0.3f) < 0.03f && std::abs(p[2] - 0.8f) < 0.03f;
      s.minLuma = std::min(s.minLuma, luma);
      s.maxLuma = std::max(s.maxLuma, luma);
    }
  }
  return s;
}

bool looksLikeThePanel(const RegionStats& s) {
  // Some text, but not a bright fill; and the colour picker's swatch.
  return s.pixels > 0 && s.maxLuma - s.minLuma > 0.5f && s.bright > s.pixels / 200 && s.bright < s.pixels / 3 &&
         s.swatch >= 40;
}

TEST(UniformsPanel, ShowsInTheIdeWithDisplacementAndPhong) {
  PS_REQUIRE_GUI();
  const fs::path dir = fs::temp_directory_path() / ("ps-uniforms-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  // Copies under shaders/, so the Shaders panel (and the screenshot) shows
  // the paths a user would type, and no preset beside the shipped shaders
  // loads by itself. The images come from the source tree by lookup.
  fs::create_directories(dir / "shaders");
  const fs::path src(PS_SOURCE_DIR);
  fs::copy_file(src / "shaders/displacement.vert", dir / "shaders/displacement.vert");
  fs::copy_file(src / "shaders/phong.frag", dir / "shaders/phong.frag");
  bool ok = false;
  {
    GuiSession app(dir, {"shaders/displacement.vert", "shaders/phong.frag"});
    ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
    // Keep the pointer off the panels, so no tooltip or hover colour shows.
    app.moveMouse(300, 250);

    // Start-up compiles the shaders and lays out the panels; look until the
    // panel shows (the first frames may still be empty).
    const fs::path png = dir / "ide.png";
    ps::Image shot;
    RegionStats s;
    for (int attempt = 0; attempt < 40; ++attempt) {
      ASSERT_TRUE(app.capture(png)) << "import could not capture the window";
      auto image = ps::io::loadImage(png);
      ASSERT_TRUE(image) << image.error();
      shot = std::move(*image);
      s = stats(shot, uniformsBody(shot));
      if (looksLikeThePanel(s)) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(250));
    }
    // Let the window settle; for the README's screenshot long enough that
    // the status bar's frame times are past start-up's slow first frames.
    const char* screenshotOut = std::getenv("PS_SCREENSHOT_OUT");
    const bool wantScreenshot = screenshotOut != nullptr && *screenshotOut != '\0';
    std::this_thread::sleep_for(std::chrono::milliseconds(wantScreenshot ? 3000 : 500));
    ASSERT_TRUE(app.capture(png));
    auto settled = ps::io::loadImage(png);
    ASSERT_TRUE(settled) << settled.error();
    s = stats(*settled, uniformsBody(*settled));
    const Region r = uniformsBody(*settled);
    EXPECT_TRUE(looksLikeThePanel(s)) << "the Uniforms panel's area (" << r.x0 << ", " << r.y0 << ")-(" << r.x1 << ", "
                                      << r.y1 << ") of " << png << ": luma " << s.minLuma << ".." << s.maxLuma << ", "
                                      << s.bright << " bright and " << s.swatch << " swatch pixels of " << s.pixels
                                      << "; program log:\n"
                                      << app.log();
    ok = !::testing::Test::HasFailure();

    if (wantScreenshot) {
      std::error_code ec;
      fs::copy_file(png, screenshotOut, fs::copy_options::overwrite_existing, ec);
      EXPECT_FALSE(ec) << "cannot write the screenshot to " << screenshotOut << ": " << ec.message();
    }
  }
  std::error_code ec;
  if (ok) fs::remove_all(dir, ec);
}

}  // namespace
