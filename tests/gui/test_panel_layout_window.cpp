// The panel layout in the real window (ui/panel_window.h): a drag of the
// splitter between the columns resizes the Viewport, and the next start
// shows it so; a panel moved to another area with its tab's "Move to" menu
// stays there after a restart; a layout saved at 1600x1000 still gives the
// Viewport its share at 1024x768, where `s` over the left half of the
// window is the Viewport's screenshot key. Each start's XDG_CONFIG_HOME is
// the test's own folder, so the restarts read what the first run saved. A
// tab dragged onto another area's tab moves its panel there too.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "gui_test.h"
#include "ide_layout.h"
#include "image_helpers.h"

namespace fs = std::filesystem;
using ps::test::GuiSession;
using ps::test::ScreenRect;
using ps::test::waitFor;

namespace {

// Where the tab labelled `label` is drawn, from the layout report
// (ui/layout_report.h): the item map does not list tabs.
std::optional<std::pair<int, int>> tabCentre(const fs::path& report, const std::string& label) {
  std::ifstream in(report);
  const auto r = nlohmann::json::parse(in, nullptr, false);
  if (r.is_discarded() || !r.contains("tabs")) return std::nullopt;
  for (const auto& t : r["tabs"])
    if (t["label"] == label) return std::pair{t["center"][0].get<int>(), t["center"][1].get<int>()};
  return std::nullopt;
}

class PanelLayoutWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-gui-panel-layout-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }
  // The Viewport's window once the item map has it.
  static std::optional<ScreenRect> viewportOf(GuiSession& app) {
    std::optional<ScreenRect> v;
    waitFor([&] { return (v = app.findWindow(ps::ui::panel::kViewport)).has_value(); }, std::chrono::seconds(30));
    return v;
  }
  // Drags the splitter between the columns (its middle at fromX) to toX.
  static void dragColumns(GuiSession& app, int fromX, int toX) {
    app.moveMouse(fromX, 400);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    app.drag(1, fromX, 400, toX, 400);
  }
  // Waits for the Viewport's right edge to be at x; false, with where it
  // is, when it does not get there.
  static bool viewportEndsAt(GuiSession& app, float x, float* right) {
    return waitFor(
        [&] {
          const auto v = app.findWindow(ps::ui::panel::kViewport);
          *right = v ? v->x1 : 0.0f;
          return std::abs(*right - x) <= 1.0f;
        },
        std::chrono::seconds(20));
  }
  // The first program has ended: its item map and layout report
  // (GuiSession::itemMapFile) would otherwise be read as the next start's.
  void forgetFirstRun() const {
    fs::remove(dir_ / "ui_map.txt");
    fs::remove(dir_ / "report.json");
  }
  fs::path layoutFile() const { return dir_ / "config/ProgrammableShading/layout.json"; }
  fs::path dir_;
};

TEST_F(PanelLayoutWindow, ASplitterDragResizesTheViewportAndOutlivesARestart) {
  const std::vector<std::string> args = {"--window-size", "1600x1000"};
  const float defaultRight = ps::test::ideLayout(1600, 1000).viewport.width;
  {
    GuiSession app(dir_, args);
    ASSERT_TRUE(app.hasWindow()) << app.log();
    const auto before = viewportOf(app);
    ASSERT_TRUE(before) << app.log();
    EXPECT_NEAR(before->x1, defaultRight, 1.0f) << "not the default layout";
    dragColumns(app, int(defaultRight) + 1, 1101);
    float right = 0.0f;
    ASSERT_TRUE(viewportEndsAt(app, 1100.0f, &right))
        << "the Viewport's right edge is at " << right << ", not under the pointer at 1100; log:\n" << app.log();
    ASSERT_TRUE(waitFor([&] { return fs::exists(layoutFile()); }, std::chrono::seconds(10))) << "no layout saved";
  }
  forgetFirstRun();
  GuiSession again(dir_, args);
  ASSERT_TRUE(again.hasWindow()) << again.log();
  const auto after = viewportOf(again);
  ASSERT_TRUE(after) << again.log();
  EXPECT_NEAR(after->x1, 1100.0f, 1.0f) << "the restart did not keep the dragged split";
}

TEST_F(PanelLayoutWindow, APanelMovedWithItsTabsMenuStaysThereAfterARestart) {
  const std::vector<std::string> args = {"--window-size", "1600x1000"};
  const GuiSession::Environment env = {{"PS_LAYOUT_REPORT", (dir_ / "report.json").string()}};
  const ps::ui::PanelRects defaults = ps::test::ideLayout(1600, 1000);
  // The Log's tab in the top right area's strip, right of the Shaders tab.
  const auto movedRight = [&](const std::optional<std::pair<int, int>>& t) {
    return t && t->first > defaults.shaders.x && t->second < defaults.shaders.y + 19.0f;
  };
  {
    GuiSession app(dir_, args, env);
    ASSERT_TRUE(app.hasWindow()) << app.log();
    std::optional<std::pair<int, int>> tab;
    ASSERT_TRUE(waitFor([&] { return (tab = tabCentre(dir_ / "report.json", "Log")).has_value(); },
                        std::chrono::seconds(30)))
        << "no Log tab; log:\n" << app.log();
    EXPECT_NEAR(tab->second, defaults.log.y + 9.5f, 2.0f) << "the Log's tab is not over the Log";
    app.moveMouse(tab->first, tab->second);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    app.drag(3, tab->first, tab->second, tab->first, tab->second);
    ASSERT_TRUE(app.clickItem("Move to")) << "no Move to in the tab's menu; log:\n" << app.log();
    ASSERT_TRUE(app.clickItem("Top right, with Shaders")) << app.log();
    ASSERT_TRUE(waitFor([&] { return movedRight(tabCentre(dir_ / "report.json", "Log")); }, std::chrono::seconds(20)))
        << "the Log's tab did not move; log:\n" << app.log();
  }
  forgetFirstRun();
  GuiSession again(dir_, args, env);
  ASSERT_TRUE(again.hasWindow()) << again.log();
  ASSERT_TRUE(waitFor([&] { return movedRight(tabCentre(dir_ / "report.json", "Log")); }, std::chrono::seconds(30)))
      << "the restart put the Log back; log:\n" << again.log();
  // The moved panel is its new area's selected tab, and the Viewport has
  // the whole left column now that the Log's old area is empty.
  // The item map may come a frame after the report.
  std::optional<ScreenRect> log;
  ASSERT_TRUE(waitFor([&] { return (log = again.findWindow(ps::ui::panel::kLog)).has_value(); },
                      std::chrono::seconds(20)))
      << "the Log is not shown";
  EXPECT_NEAR(log->x0, defaults.shaders.x, 1.0f);
  const auto viewport = viewportOf(again);
  ASSERT_TRUE(viewport);
  EXPECT_NEAR(viewport->y1, defaults.log.y + defaults.log.height, 1.0f);
}

// Drags the tab `from` onto the tab `onto` of another area, all in one
// frame, and waits for it to sit right of `onto`, in the same strip.
void flickTabOnto(GuiSession& app, const fs::path& report, const std::string& from, const std::string& onto) {
  std::optional<std::pair<int, int>> source, target;
  ASSERT_TRUE(waitFor(
      [&] {
        source = tabCentre(report, from);
        target = tabCentre(report, onto);
        return source && target;
      },
      std::chrono::seconds(30)))
      << app.log();
  app.moveMouse(source->first, source->second);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  // All in one frame: ImGui delivers a drop the frame after its target first
  // sees the payload (a frame later when the target's strip is drawn before
  // the source's), and lays a moved tab out the frame after it appears; the
  // program must keep drawing until both are done.
  app.dragAtOnce(1, source->first, source->second, target->first, target->second);
  ASSERT_TRUE(waitFor(
      [&] {
        const auto moved = tabCentre(report, from);
        return moved && moved->second == target->second && moved->first > target->first;
      },
      std::chrono::seconds(20)))
      << "the " << from << " tab did not move; log:\n" << app.log();
}

TEST_F(PanelLayoutWindow, ATabDraggedOntoAnotherAreasTabMovesItsPanel) {
  const fs::path report = dir_ / "report.json";
  GuiSession app(dir_, {"--window-size", "1600x1000"}, {{"PS_LAYOUT_REPORT", report.string()}});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  // The Log's strip is drawn before the right column's, the Shaders' after.
  flickTabOnto(app, report, "Log", "Shaders");
  ASSERT_TRUE(waitFor([&] { return fs::exists(layoutFile()); }, std::chrono::seconds(10))) << "the move was not saved";
}

TEST_F(PanelLayoutWindow, ATabDraggedOntoAnAreaDrawnBeforeItMovesItsPanel) {
  const fs::path report = dir_ / "report.json";
  GuiSession app(dir_, {"--window-size", "1600x1000"}, {{"PS_LAYOUT_REPORT", report.string()}});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  flickTabOnto(app, report, "Shaders", "Log");
}

TEST_F(PanelLayoutWindow, ALayoutSavedLargeKeepsTheViewportsShareSmall) {
  {
    GuiSession app(dir_, {"--window-size", "1600x1000"});
    ASSERT_TRUE(app.hasWindow()) << app.log();
    ASSERT_TRUE(viewportOf(app)) << app.log();
    const int from = int(ps::test::ideLayout(1600, 1000).viewport.width) + 1;
    dragColumns(app, from, 1121);  // 70% of the width
    float right = 0.0f;
    ASSERT_TRUE(viewportEndsAt(app, 1120.0f, &right)) << "the Viewport ends at " << right << "; log:\n" << app.log();
    ASSERT_TRUE(waitFor([&] { return fs::exists(layoutFile()); }, std::chrono::seconds(20))) << app.log();
  }
  forgetFirstRun();
  GuiSession app(dir_, {"--window-size", "1024x768"});
  ASSERT_TRUE(app.hasWindow()) << app.log();
  const auto viewport = viewportOf(app);
  ASSERT_TRUE(viewport) << app.log();
  EXPECT_NEAR(viewport->x1 / 1024.0f, 0.70f, 0.01f) << "the Viewport lost its share of the width";
  // `s` with the pointer in the middle of the window's left half: the
  // Viewport's key, so the screenshot is written, at the window's size.
  app.moveMouse(256, 384);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  ASSERT_TRUE(app.screenshot(dir_ / "shot.jpg")) << "no screenshot; log:\n" << app.log();
  const ps::Image shot = ps::test::loadPicture(dir_ / "shot.jpg");
  EXPECT_EQ(shot.width, 1024);
  EXPECT_EQ(shot.height, 768);
}

}  // namespace
