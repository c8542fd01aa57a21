// The window's first scene frame (issue 14): it is drawn once, at the size
// the layout gives the Viewport, not first at the size the window guessed
// and again at the panel's size (on llvmpipe each such frame costs a hundred
// milliseconds or more of every start); and it is drawn in the first UI
// frame, the first swap that shows the Viewport, so the panel never shows
// without its picture. The frame log (ui/frame_log.h) says which UI frames
// drew the scene and at what size.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <thread>
#include <string>
#include <utility>
#include <vector>

#include "gui_test.h"
#include "ide_layout.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

constexpr int kWidth = 1280, kHeight = 800;

struct SceneDraw {
  int uiFrame = 0;
  int width = 0, height = 0;
  bool texturesLoading = false;
};

// The UI frames that drew the scene at full size, in order.
std::vector<SceneDraw> sceneDraws(const fs::path& log) {
  std::vector<SceneDraw> out;
  std::ifstream in(log);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    double uiMs = 0, frames = 0, lastFull = 0;
    int frame = 0, drawn = 0, divisor = 0, loading = 0, width = 0, height = 0;
    if (!(fields >> frame >> uiMs >> drawn >> frames >> divisor >> lastFull >> loading >> width >> height)) continue;
    if (drawn == 1 && divisor == 1) out.push_back({frame, width, height, loading == 1});
  }
  return out;
}

class StartupFrames : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-startup-frames-gui-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  fs::path dir_;
};

TEST_F(StartupFrames, TheSceneIsDrawnOnceAtTheViewportsLaidOutSize) {
  const fs::path log = dir_ / "frames.txt";
  const fs::path src(PS_SOURCE_DIR);
  GuiSession app(dir_, {"--window-size", std::to_string(kWidth) + "x" + std::to_string(kHeight), "--frame-log",
                        log.string(), (src / "shaders/default.vert").string(), (src / "shaders/phong.frag").string(),
                        (src / "images/lightprobe.jpg").string(), (src / "images/normalmap.png").string()});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  // The normal map is 512x512: small enough to be uploaded in time for the
  // first scene frame if decoded by then, and certainly in by the next.
  ASSERT_TRUE(waitFor(
      [&] {
        const auto draws = sceneDraws(log);
        return !draws.empty() && !draws.back().texturesLoading;
      },
      std::chrono::seconds(60)))
      << "no full scene frame with its normal map; program log:\n" << app.log();
  // Nothing changes now: any later scene frame would be a redraw at start.
  std::this_thread::sleep_for(std::chrono::milliseconds(1500));
  const auto draws = sceneDraws(log);
  ASSERT_FALSE(draws.empty());
  const auto viewport = ps::test::ideLayout(kWidth, kHeight).viewport;
  int firstUiFrame = -1;
  {
    std::ifstream in(log);
    std::string line;
    while (firstUiFrame < 0 && std::getline(in, line))
      if (!line.empty() && line[0] != '#') firstUiFrame = std::stoi(line);
  }
  std::cout << "first scene frame: UI frame " << draws.front().uiFrame << " at " << draws.front().width << "x"
            << draws.front().height << (draws.front().texturesLoading ? ", normal map still loading" : ", with the normal map")
            << "; " << draws.size() << " full scene frame(s) at start\n";
  for (const auto& d : draws) {
    EXPECT_EQ(std::pair(d.width, d.height), std::pair(draws.front().width, draws.front().height))
        << "UI frame " << d.uiFrame << " drew the scene at another size than the first scene frame";
  }
  EXPECT_EQ(draws.front().uiFrame, firstUiFrame) << "the first frame showed the Viewport without its picture";
  // The panel's content: its area's whole width (no padding), its height
  // less the tab strip (one frame high: 19 pixels).
  EXPECT_EQ(draws.front().width, int(viewport.width)) << "not the Viewport's width";
  EXPECT_EQ(draws.front().height, int(viewport.height) - 19) << "not the Viewport's height";
  // One frame with the placeholder at most, then one with the image.
  EXPECT_LE(draws.size(), 2u) << "the scene was drawn again at start with nothing changed";
}

}  // namespace
