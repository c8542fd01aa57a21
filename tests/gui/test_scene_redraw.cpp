// The UI never waits for the scene: the window draws its scene only when
// something it shows changed. The program's --frame-log (ui/frame_log.h)
// says, for every UI frame, whether it drew the scene and how many scene
// frames it has drawn, so these tests count scene draws from outside:
// typing into the editor draws none, a camera drag and a saved edit do, and
// a drag over a slow scene draws previews at a reduced resolution and the
// full picture again once the button is released.
//
// With PS_CAPTURE_DIR set, the captures of the preview and of the refined
// picture are copied there, to look at.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "file_helpers.h"
#include "gui_test.h"
#include "ide_layout.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

struct LoggedFrame {
  double uiMs = 0.0;
  bool sceneDrawn = false;
  long sceneFrames = 0;
  int divisor = 1;
  double lastFullMs = -1.0;
};

std::vector<LoggedFrame> readFrameLog(const fs::path& file) {
  std::vector<LoggedFrame> frames;
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream fields(line);
    long index = 0;
    int drawn = 0;
    LoggedFrame f;
    if (fields >> index >> f.uiMs >> drawn >> f.sceneFrames >> f.divisor >> f.lastFullMs) {
      f.sceneDrawn = drawn != 0;
      frames.push_back(f);
    }
  }
  return frames;
}

// Near-white pixels (ImGui's text) in a rectangle of a capture; -1 when it
// cannot be read. slow.frag's colours never have all three channels high.
int whitePixels(const fs::path& png, const ps::ui::PanelRect& r) {
  auto image = ps::io::loadImage(png);
  if (!image) return -1;
  int count = 0;
  for (int y = int(r.y); y < std::min(int(r.y + r.height), image->height); ++y) {
    for (int x = int(r.x); x < std::min(int(r.x + r.width), image->width); ++x) {
      const float* p = image->at(x, y);
      count += p[0] > 0.8f && p[1] > 0.8f && p[2] > 0.8f;
    }
  }
  return count;
}

class SceneRedraw : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    dir_ = fs::temp_directory_path() / ("ps-redraw-" + test + "-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "shaders");
    const fs::path src(PS_SOURCE_DIR);
    // Neither reads time: nothing but input changes the picture.
    fs::copy_file(src / "shaders/default.vert", dir_ / "shaders/default.vert");
    fs::copy_file(src / "shaders/phong.frag", dir_ / "shaders/phong.frag");
    fs::copy_file(src / "bench/shaders/slow.frag", dir_ / "shaders/slow.frag");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  fs::path log() const { return dir_ / "frames.txt"; }
  std::vector<LoggedFrame> frames() const { return readFrameLog(log()); }
  long sceneFrames() const {
    const auto f = frames();
    return f.empty() ? 0 : f.back().sceneFrames;
  }
  // Until no frame has been drawn for 1.5 seconds: start-up and its shader
  // builds, or the frames after some input, are over.
  bool settle() const {
    std::size_t count = 0;
    auto changed = std::chrono::steady_clock::now();
    return waitFor(
        [&] {
          const std::size_t now = frames().size();
          const auto t = std::chrono::steady_clock::now();
          if (now != count) {
            count = now;
            changed = t;
          }
          return now > 0 && t - changed >= std::chrono::milliseconds(1500);
        },
        std::chrono::seconds(60));
  }
  void keepCapture(const fs::path& png, const std::string& name) const {
    const char* out = std::getenv("PS_CAPTURE_DIR");
    if (out == nullptr || *out == '\0') return;
    std::error_code ec;
    fs::copy_file(png, fs::path(out) / name, fs::copy_options::overwrite_existing, ec);
  }
  fs::path dir_;
};

TEST_F(SceneRedraw, TypingRedrawsOnlyTheUi) {
  const fs::path frag = dir_ / "shaders/phong.frag";
  GuiSession app(dir_, {"--window-size", "1600x1000", "--frame-log", log().string(), "shaders/default.vert",
                        "shaders/phong.frag"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  ASSERT_TRUE(settle()) << "the window never went idle; program log:\n" << app.log();
  ASSERT_GT(sceneFrames(), 0) << "the frame log shows no scene drawn at all";

  // Into the editor (it opens on the fragment shader), to the end of the text.
  const ps::ui::PanelRect editor = ps::test::ideLayout(1600, 1000).editor;
  const int x = int(editor.x + editor.width / 2), y = int(editor.y + editor.height * 0.6f);
  app.moveMouse(x, y);
  app.drag(1, x, y, x, y);
  app.key("ctrl+End");
  ASSERT_TRUE(settle());
  app.capture(dir_ / "before-typing.png");
  const std::size_t framesBefore = frames().size();
  const long scenesBefore = sceneFrames();

  // 50 characters, in a comment so that the shader still builds once saved.
  app.typeBurst({"@Return", "// fifty characters typed, none draws the scene.."}, 20);
  ASSERT_TRUE(settle());
  app.capture(dir_ / "after-typing.png");
  const std::size_t uiFrames = frames().size() - framesBefore;
  const long scenes = sceneFrames() - scenesBefore;
  std::cout << "typing 50 characters: " << uiFrames << " UI frames, " << scenes << " scene frames\n";
  EXPECT_GE(uiFrames, 5u) << "typing drew (almost) no UI frames, so the count below proves nothing";
  EXPECT_LT(scenes, 5) << "typing 50 characters drew the scene " << scenes << " times in " << uiFrames
                       << " UI frames";

  // The keys did reach the editor: the saved file holds them. Saving
  // rebuilds the program, which the scene shows, so it is drawn again.
  // The editor's Save button, found by its label in the item map.
  const std::string typed = "// fifty characters typed, none draws the scene..";
  auto fileHasIt = [&] {
    std::ifstream in(frag);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return text.find(typed) != std::string::npos;
  };
  const long scenesBeforeSave = sceneFrames();
  ASSERT_TRUE(app.clickItem("Save", "Editor")) << "no Save button in the item map; log:\n" << app.log();
  const bool saved = waitFor(fileHasIt, std::chrono::seconds(20));
  ASSERT_TRUE(saved) << "the typed text never reached the file; program log:\n" << app.log();
  EXPECT_TRUE(waitFor([&] { return sceneFrames() > scenesBeforeSave; }, std::chrono::seconds(30)))
      << "the rebuild after saving drew no scene frame; program log:\n"
      << app.log();
}

TEST_F(SceneRedraw, ACameraDragRedrawsAndASlowSceneIsPreviewedWhileDragging) {
  GuiSession app(dir_, {"--window-size", "1600x1000", "--samples", "4", "--frame-log", log().string(),
                        "shaders/default.vert", "shaders/slow.frag"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  ASSERT_TRUE(settle()) << "the window never went idle; program log:\n" << app.log();
  const auto start = frames();
  ASSERT_FALSE(start.empty());
  ASSERT_GT(start.back().lastFullMs, 30.0) << "slow.frag is not slow here: nothing to preview";
  const long scenesBefore = start.back().sceneFrames;

  // Hold the left button over the viewport and move in steps, slower than
  // the preview's frames; look at the window while the button is still down.
  const ps::ui::PanelRect viewport = ps::test::ideLayout(1600, 1000).viewport;
  const int cx = int(viewport.x + viewport.width / 2), cy = int(viewport.y + viewport.height / 2);
  app.moveMouse(cx, cy);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.mouseDown(1);
  for (int i = 1; i <= 8; ++i) {
    app.moveMouse(cx + 15 * i, cy + 4 * i);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  const fs::path during = dir_ / "during-drag.png";
  ASSERT_TRUE(app.capture(during));
  keepCapture(during, "scene-redraw-preview.png");
  const auto held = frames();
  app.mouseUp(1);
  ASSERT_TRUE(settle());
  const auto after = frames();

  ASSERT_FALSE(held.empty());
  EXPECT_GT(held.back().sceneFrames, scenesBefore) << "the camera drag drew no scene frame";
  EXPECT_GT(held.back().divisor, 1) << "while dragging a scene of " << start.back().lastFullMs
                                    << " ms the image on screen was full size";
  bool previewed = false;
  for (std::size_t i = start.size(); i < held.size(); ++i) previewed |= held[i].sceneDrawn && held[i].divisor > 1;
  EXPECT_TRUE(previewed) << "no preview frame was drawn during the drag";
  EXPECT_GT(after.back().sceneFrames, held.back().sceneFrames) << "the release did not draw the full picture";
  EXPECT_EQ(after.back().divisor, 1) << "the picture stayed a preview after the drag";
  const fs::path refined = dir_ / "after-drag.png";
  ASSERT_TRUE(app.capture(refined));
  keepCapture(refined, "scene-redraw-refined.png");
}

TEST_F(SceneRedraw, AUniformSliderDragPreviewsAndTheReleaseRefines) {
  GuiSession app(dir_, {"--window-size", "1600x1000", "--frame-log", log().string(), "shaders/default.vert",
                        "shaders/slow.frag"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  ASSERT_TRUE(settle()) << "the window never went idle; program log:\n" << app.log();
  const auto start = frames();
  ASSERT_GT(start.back().lastFullMs, 30.0) << "slow.frag is not slow here: nothing to preview";

  // slow.frag's uniforms are loops and hue, in that order, under "Other" at
  // the top of the Uniforms tab: hue's slider is the second row.
  const ps::ui::PanelRect uniforms = ps::test::ideLayout(1600, 1000).uniforms;
  const int y = int(uniforms.y + 96), x0 = int(uniforms.x + 40);
  app.moveMouse(x0, y);
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
  app.mouseDown(1);
  for (int i = 1; i <= 8; ++i) {
    app.moveMouse(x0 + 30 * i, y);
    std::this_thread::sleep_for(std::chrono::milliseconds(250));
  }
  const auto held = frames();
  app.mouseUp(1);
  ASSERT_TRUE(settle());
  const auto after = frames();

  bool previewed = false;
  for (std::size_t i = start.size(); i < held.size(); ++i) previewed |= held[i].sceneDrawn && held[i].divisor > 1;
  EXPECT_TRUE(previewed) << "dragging hue's slider drew no preview frame";
  EXPECT_GT(held.back().divisor, 1) << "the image on screen was full size while the slider was held";
  EXPECT_GT(after.back().sceneFrames, held.back().sceneFrames) << "the release did not draw the full picture";
  EXPECT_EQ(after.back().divisor, 1) << "the picture stayed a preview after the drag";
}

// A very slow picture (over 100 ms) is drawn in bands over several UI
// frames after a save, and they come by themselves: no input keeps the
// window drawing them (a band that waited for the next event would leave
// the old picture on screen until the pointer moved).
TEST_F(SceneRedraw, AVerySlowPictureComesInBandsWithoutAnyInput) {
  const fs::path frag = dir_ / "shaders/slow.frag";
  // The shaders before --set, which takes every value after it.
  GuiSession app(dir_, {"--window-size", "1600x1000", "--viewport-quality", "full", "--frame-log", log().string(),
                        "shaders/default.vert", "shaders/slow.frag", "--set", "loops=300"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  ASSERT_TRUE(settle()) << "the window never went idle; program log:\n" << app.log();
  const std::string text = ps::test::readFile(frag);
  // Each save changes the checkerboard's contrast: a new program, a new picture.
  const auto edited = [&](const char* contrast) {
    std::string t = text;
    const std::string from = "0.7 + 0.3 * check";
    t.replace(t.find(from), from.size(), std::string("0.7 + ") + contrast + " * check");
    return t;
  };
  // The first save is drawn whole (the start's frame holds the first compile,
  // so it decides nothing); it measures the scene.
  const long started = sceneFrames();
  ps::test::writeFile(frag, edited("0.25"));
  ASSERT_TRUE(waitFor([&] { return sceneFrames() > started; }, std::chrono::seconds(30)));
  ASSERT_TRUE(settle());
  const auto measured = frames();
  ASSERT_GT(measured.back().lastFullMs, 100.0) << "slow.frag with 300 loops is not slow enough here for bands";
  const long before = measured.back().sceneFrames;

  ps::test::writeFile(frag, edited("0.2"));
  ASSERT_TRUE(waitFor([&] { return sceneFrames() > before; }, std::chrono::seconds(30)))
      << "the second save drew nothing; program log:\n" << app.log();
  ASSERT_TRUE(settle()) << "the window never went idle after the save";
  const auto after = frames();
  int drawn = 0;
  for (std::size_t i = measured.size(); i < after.size(); ++i) drawn += after[i].sceneDrawn;
  EXPECT_GE(drawn, 2) << "the picture of " << measured.back().lastFullMs << " ms was drawn in one frame";
  EXPECT_LE(drawn, 8) << "more bands than kMaxBands";
  EXPECT_EQ(after.back().sceneFrames, before + drawn);
  EXPECT_EQ(after.back().divisor, 1);
  // Every band came within a second of the one before, without input.
  double worst = 0.0;
  for (std::size_t i = measured.size(); i < after.size(); ++i)
    if (after[i].sceneDrawn) worst = std::max(worst, after[i].uiMs);
  EXPECT_LT(worst, measured.back().lastFullMs) << "a band's UI frame took as long as the whole picture";
}

TEST_F(SceneRedraw, F11ShowsTheViewportAloneAndItsMouseStillWorks) {
  GuiSession app(dir_, {"--window-size", "1600x1000", "--frame-log", log().string(), "shaders/default.vert",
                        "shaders/slow.frag"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  ASSERT_TRUE(settle()) << "the window never went idle; program log:\n" << app.log();
  const ps::ui::PanelRects layout = ps::test::ideLayout(1600, 1000);
  const fs::path docked = dir_ / "docked.png", alone = dir_ / "alone.png", back = dir_ / "back.png";
  ASSERT_TRUE(app.capture(docked));
  const int editorText = whitePixels(docked, layout.editor);
  ASSERT_GT(editorText, 200) << "the editor's text does not show in " << docked;

  const ps::ui::PanelRect viewport = layout.viewport;
  app.moveMouse(int(viewport.x + viewport.width / 2), int(viewport.y + viewport.height / 2));
  app.key("F11");
  ASSERT_TRUE(settle());
  ASSERT_TRUE(app.capture(alone));
  keepCapture(alone, "viewport-alone.png");
  const long scenesAlone = sceneFrames();
  EXPECT_LT(whitePixels(alone, layout.editor), editorText / 20) << "the editor still shows after F11: " << alone;
  EXPECT_LT(whitePixels(alone, {0, 0, 1600, 19}), 20) << "the menu bar still shows after F11: " << alone;

  // The picture now fills the window, and a drag anywhere on it turns the camera.
  app.drag(1, 1300, 700, 1100, 650);
  ASSERT_TRUE(settle());
  EXPECT_GT(sceneFrames(), scenesAlone) << "a drag over the viewport alone drew no scene frame";

  app.key("F11");
  ASSERT_TRUE(settle());
  ASSERT_TRUE(app.capture(back));
  EXPECT_GT(whitePixels(back, layout.editor), editorText / 2) << "F11 again did not bring the panels back: " << back;
}

}  // namespace
