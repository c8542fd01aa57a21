// The IDE drawn offscreen, as bench frames draws it (ide_bench/ide_frames.h):
// ui::IdeApp in a platform::OffscreenWindow with ImGui's offscreen platform
// backend. Its frame holds the panels and, in the Viewport, the very picture
// a draw of the scene alone makes; it leaves the user's settings folder as
// it found it; and the offscreen window wakes and closes as a window does.
#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/scene_session.h"
#include "platform/offscreen_window.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"
#include "render/window_frame.h"
#include "ui/ide_app.h"
#include "ui/imgui_platform.h"
#include "watch/file_watcher.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using Clock = std::chrono::steady_clock;

class OffscreenWindowTest : public test::GlTest {};

TEST_F(OffscreenWindowTest, WakesFromAnotherThreadAndClosesOnRequest) {
  auto window = platform::OffscreenWindow::create(*test::testEglContext(), 64, 32);
  ASSERT_TRUE(window.ok()) << window.error();
  int w = 0, h = 0;
  window->framebufferSize(w, h);
  EXPECT_EQ(w, 64);
  EXPECT_EQ(h, 32);
  EXPECT_NE(window->framebuffer(), 0u) << "offscreen, the UI draws into a framebuffer object";

  const auto start = Clock::now();
  window->waitEvents(0.05);
  EXPECT_GE(Clock::now() - start, std::chrono::milliseconds(45)) << "nothing posted: it waits out its timeout";

  std::thread poster([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    window->postEmptyEvent();
  });
  const auto before = Clock::now();
  window->waitEvents(0.0);  // would wait for ever without the post
  EXPECT_GE(Clock::now() - before, std::chrono::milliseconds(45));
  poster.join();

  EXPECT_FALSE(window->shouldClose());
  window->requestClose();
  EXPECT_TRUE(window->shouldClose());
  window->cancelClose();
  EXPECT_FALSE(window->shouldClose());

  EXPECT_FALSE(platform::OffscreenWindow::create(*test::testEglContext(), 0, 10).ok());
}

// The Viewport window's 1-pixel border is drawn over the picture's edge:
// only the pixels this far inside it are compared.
constexpr int kEdge = 2;

// Where `part` lies in `whole` pixel for pixel (within `tolerance` in every
// channel of every pixel but the edge's), searched over every offset;
// nullopt when nowhere.
std::optional<std::pair<int, int>> findPicture(const Image& whole, const Image& part, double tolerance,
                                               double* worst) {
  const auto at = [](const Image& im, int x, int y, int c) { return im.pixels[(std::size_t(y) * im.width + x) * 4 + c]; };
  const auto matches = [&](int ox, int oy, int step) {
    double most = 0.0;
    for (int y = kEdge; y < part.height - kEdge; y += step)
      for (int x = kEdge; x < part.width - kEdge; x += step)
        for (int c = 0; c < 3; ++c) {
          most = std::max(most, double(std::abs(at(whole, ox + x, oy + y, c) - at(part, x, y, c))));
          if (most > tolerance) return most;
        }
    return most;
  };
  for (int oy = 0; oy + part.height <= whole.height; ++oy)
    for (int ox = 0; ox + part.width <= whole.width; ++ox)
      if (matches(ox, oy, 17) <= tolerance) {
        *worst = matches(ox, oy, 1);
        if (*worst <= tolerance) return std::pair{ox, oy};
      }
  return std::nullopt;
}

// For a failure's message: the offset where the part differs least on
// average, with its largest difference and how many pixels differ.
std::string nearest(const Image& whole, const Image& part) {
  const auto at = [](const Image& im, int x, int y, int c) { return im.pixels[(std::size_t(y) * im.width + x) * 4 + c]; };
  double best = 1e9;
  int bx = 0, by = 0;
  for (int oy = 0; oy + part.height <= whole.height; oy += 1)
    for (int ox = 0; ox + part.width <= whole.width; ox += 1) {
      double sum = 0.0;
      for (int y = 0; y < part.height; y += 9)
        for (int x = 0; x < part.width; x += 9) sum += std::abs(at(whole, ox + x, oy + y, 2) - at(part, x, y, 2));
      if (sum < best) best = sum, bx = ox, by = oy;
    }
  double worst = 0.0;
  int differ = 0, wx = 0, wy = 0;
  for (int y = kEdge; y < part.height - kEdge; ++y)
    for (int x = kEdge; x < part.width - kEdge; ++x)
      for (int c = 0; c < 3; ++c) {
        const double d = std::abs(at(whole, bx + x, by + y, c) - at(part, x, y, c));
        if (d > 1.5 / 255.0) ++differ;
        if (d > worst) worst = d, wx = x, wy = y;
      }
  return "at (" + std::to_string(bx) + ", " + std::to_string(by) + "), largest difference " +
         std::to_string(worst * 255.0) + "/255 at (" + std::to_string(wx) + ", " + std::to_string(wy) + "), " +
         std::to_string(differ) + " channels over 1.5/255";
}

class HeadlessIdeTest : public test::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    config_ = fs::temp_directory_path() / ("ps-headless-ide-" + std::to_string(::getpid()));
    fs::create_directories(config_);
    configHome_.emplace("XDG_CONFIG_HOME", config_.string());
  }
  void TearDown() override {
    configHome_.reset();
    std::error_code ec;
    if (!config_.empty()) fs::remove_all(config_, ec);
  }
  fs::path config_;
  std::optional<test::ScopedEnv> configHome_;
};

TEST_F(HeadlessIdeTest, DrawsThePanelsAroundTheScenePictureAndLeavesTheUsersSettingsAlone) {
  live::SceneFiles files{test::sourcePath("shaders/default.vert"), test::sourcePath("shaders/phong.frag"),
                         test::sourcePath("images/lightprobe.jpg"), test::sourcePath("images/normalmap.png")};
  auto session = live::SceneSession::load({files, 16}, io::loadImage);
  ASSERT_TRUE(session.ok()) << session.error();
  session->finishTextures();
  auto window = platform::OffscreenWindow::create(*test::testEglContext(), 1280, 800);
  ASSERT_TRUE(window.ok()) << window.error();
  live::FileWatcher watcher(live::WatcherOptions{});

  Image shown, alone;
  {
    ui::FrameOptions frames;
    frames.viewportQuality = cli::ViewportQualityChoice::Fast;
    frames.buildThread = false;
    ui::IdeApp app({*window, std::make_unique<ui::OffscreenImGuiPlatform>(*window), false}, *session, watcher, 4,
                   std::move(frames));
    app.addWarning("a warning for the Log");
    for (int i = 0; i < 12; ++i) app.runFrame();
    const auto [sw, sh] = app.sceneSize();
    ASSERT_GT(sw, 100);
    ASSERT_GT(sh, 100);
    ASSERT_LT(sw, 1280) << "the Viewport is one panel of several";

    auto picture = render::readWindowPixels(window->framebuffer(), 1280, 800);
    ASSERT_TRUE(picture.ok()) << picture.error();
    shown = std::move(*picture);

    // The scene alone, as the IDE draws it: its camera, parameters and
    // uniform values at their defaults, into RGBA8 (the fast viewport).
    auto target = render::RenderTarget::create(sw, sh, 0, render::TargetColour::Unorm8);
    ASSERT_TRUE(target.ok()) << target.error();
    const render::OrbitCamera camera;
    const render::SceneParams params = render::defaultSceneParams();
    render::drawFrame({session->shaders().program(), session->mesh(live::MeshKind::Plane), camera, params,
                       session->textures()},
                      *target, [&](const gl::Program& p) { session->shaders().uniforms().apply(p); });
    alone = target->readPixels();
  }

  // Both are 8-bit: the same picture matches to within a step of rounding.
  double worst = 1.0;
  const auto where = findPicture(shown, alone, 1.5 / 255.0, &worst);
  ASSERT_TRUE(where.has_value()) << "the scene picture (" << alone.width << "x" << alone.height
                                 << ") is nowhere in the IDE's frame; nearest: " << nearest(shown, alone);
  EXPECT_GT(where->first + where->second, 0) << "the Viewport sits among the panels, not at the corner";

  // Outside the Viewport: the panels' text and widgets, many shades of
  // ImGui's dark style, not one clear colour.
  std::set<int> shades;
  for (int y = 0; y < shown.height; ++y)
    for (int x = 0; x < shown.width; ++x) {
      if (x >= where->first && x < where->first + alone.width && y >= where->second && y < where->second + alone.height)
        continue;
      const float* p = &shown.pixels[(std::size_t(y) * shown.width + x) * 4];
      shades.insert(int(std::lround(p[0] * 255)) << 16 | int(std::lround(p[1] * 255)) << 8 | int(std::lround(p[2] * 255)));
    }
  EXPECT_GT(shades.size(), 50u) << "the panels around the Viewport look empty";

  // No layout.json, no ui_scale.json: the user's folder is as it was.
  for (const auto& e : fs::recursive_directory_iterator(config_)) ADD_FAILURE() << "written: " << e.path();
  EXPECT_TRUE(fs::is_empty(config_)) << "the headless IDE wrote into the user's settings folder";
}

}  // namespace
