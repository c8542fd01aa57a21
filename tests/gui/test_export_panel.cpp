// The Export tab in the real window, clicked with xdotool: an export at the
// viewport's size is the scene as the viewport shows it; "2x viewport" with
// 2x supersampling writes twice the viewport's pixels with "supersample": 2
// in the scene record; pressing Export again takes a counter name instead
// of replacing the file; With UI writes the whole window.
//
// With PS_SCREENSHOT_OUT set, it also takes the README's screenshot of the tab:
//   PS_SCREENSHOT_OUT=images/ide_export.png xvfb-run -a build/tests/gui/gui_tests --gtest_filter='Export*Twice*'
//
// The widgets are found from the default panel layout (ide_layout.h), the
// tab's grid (app/ui/export_layout.h) and ImGui's default style, which the
// IDE does not change: 13-pixel font, frames 19 pixels high, 4 pixels
// between rows, 8 pixels of window padding.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>

#include "export/scene_record.h"
#include "gui_test.h"
#include "ide_layout.h"
#include "io/image_io.h"
#include "ui/export_layout.h"

namespace fs = std::filesystem;
namespace layout = ps::ui::export_layout;
using ps::Image;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

constexpr float kFrameH = 19.0f;     // font 13 + 2 * frame padding 3
constexpr float kRowPitch = 23.0f;   // a frame and the item spacing below it

// Where things are in a window of this size.
struct Layout {
  int width = 0, height = 0;
  ps::ui::PanelRects panels;
  float left = 0, top = 0;  // the Uniforms panel, whose second tab is Export

  explicit Layout(int w, int h) : width(w), height(h), panels(ps::test::ideLayout(w, h)) {
    left = panels.uniforms.x;
    top = panels.uniforms.y;
  }
  // Title bar, window padding, the tab bar and the spacing under it.
  float contentTop() const { return top + kFrameH + 8.0f + kFrameH + 4.0f; }
  int rowY(int row) const { return int(contentTop() + float(row) * kRowPitch + kFrameH / 2); }
  // The circle of a radio button (or the box of a checkbox) in a slot.
  int slotX(int slot) const { return int(left + layout::kLabelColumn + float(slot) * layout::kSlotWidth + kFrameH / 2); }
  int exportTabX() const { return int(left + 8.0f + (8 * 7 + 8) + 4.0f + (6 * 7 + 8) / 2.0f); }
  int exportTabY() const { return int(top + kFrameH + 8.0f + kFrameH / 2); }
  int exportButtonX() const { return int(left + 8.0f + layout::kExportButtonWidth / 2); }
  // Before any export has written its outcome line, the Sequence header
  // follows row kRowOutcome after a separator (1 pixel and the spacing);
  // opened, it shows the times row, the pattern row, a line of text, and
  // then the Export sequence button, or the progress bar with Cancel at
  // the right edge.
  float sequenceHeaderTop() const { return contentTop() + float(layout::kRowOutcome) * kRowPitch + 5.0f; }
  int sequenceHeaderY() const { return int(sequenceHeaderTop() + kFrameH / 2); }
  int sequenceButtonY() const { return int(sequenceHeaderTop() + 3 * kRowPitch + 17.0f + kFrameH / 2); }
  int sequenceButtonX() const { return int(left + 8.0f + 40.0f); }
  int cancelButtonX() const { return width - 40; }
  // The times row: "Start [ ] s, for [ ] s at [ ] fps", fields 64 pixels wide.
  int durationFieldX() const { return int(left + layout::kLabelColumn + 64.0f + 8.0f + 6 * 7 + 8.0f + 32.0f); }
  int timesRowY() const { return int(sequenceHeaderTop() + kRowPitch + kFrameH / 2); }
  // The viewport's picture: its panel under the panel's tab.
  int viewportTop() const { return int(panels.viewport.y + kFrameH); }
  int viewportWidth() const { return int(panels.viewport.width); }
  int viewportHeight() const { return int(panels.viewport.height - kFrameH); }
};

float luma(const float* p) { return 0.2126f * p[0] + 0.7152f * p[1] + 0.0722f * p[2]; }

// 0 outside the image (a capture that failed is empty).
float lumaAt(const Image& image, int x, int y) {
  return x >= 0 && y >= 0 && x < image.width && y < image.height ? luma(image.at(x, y)) : 0.0f;
}

bool near(const float* p, float r, float g, float b, float tolerance) {
  return std::abs(p[0] - r) < tolerance && std::abs(p[1] - g) < tolerance && std::abs(p[2] - b) < tolerance;
}

// ImGui's check mark colour (0.26, 0.59, 0.98) fills a chosen radio button.
bool radioChosen(const Image& shot, int x, int y) {
  return x >= 0 && y >= 0 && x < shot.width && y < shot.height && near(shot.at(x, y), 0.26f, 0.59f, 0.98f, 0.08f);
}

// Row 0 of the Export tab is a label and a text field; of the Uniforms tab,
// a collapsing header's blue bar across the whole row. Between the label
// and the field the Export tab shows only the window's dark background.
bool exportTabShown(const Image& shot, const Layout& l) {
  const int y = l.rowY(layout::kRowFile);
  for (int x = int(l.left) + 50; x < int(l.left + layout::kLabelColumn) - 6; ++x) {
    if (luma(shot.at(x, y)) > 0.1f) return false;
  }
  return true;
}

// Mean absolute difference over RGB of a w x h block of a at (ax, ay) and b at (bx, by).
float meanDifference(const Image& a, int ax, int ay, const Image& b, int bx, int by, int w, int h) {
  double sum = 0.0;
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const float* p = a.at(ax + x, ay + y);
      const float* q = b.at(bx + x, by + y);
      for (int c = 0; c < 3; ++c) sum += std::abs(p[c] - q[c]);
    }
  }
  return float(sum / (3.0 * double(w) * double(h)));
}

Image halve(const Image& in) {
  Image out(in.width / 2, in.height / 2, 4);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      for (int c = 0; c < std::min(in.channels, 4); ++c) {
        out.at(x, y)[c] = 0.25f * (in.at(2 * x, 2 * y)[c] + in.at(2 * x + 1, 2 * y)[c] +
                                   in.at(2 * x, 2 * y + 1)[c] + in.at(2 * x + 1, 2 * y + 1)[c]);
      }
    }
  }
  return out;
}

// Not black and not one flat colour: the lit plane of phong.frag.
float litFraction(const Image& image) {
  int lit = 0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) lit += luma(image.at(x, y)) > 0.05f;
  return float(lit) / float(image.width * image.height);
}

class ExportPanel : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-export-" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "shaders");
    const fs::path src(PS_SOURCE_DIR);
    fs::copy_file(src / "shaders/default.vert", dir_ / "shaders/default.vert");
    fs::copy_file(src / "shaders/phong.frag", dir_ / "shaders/phong.frag");
  }
  void TearDown() override {
    std::error_code ec;
    if (!HasFailure()) fs::remove_all(dir_, ec);
  }

  Image capture(GuiSession& app) {
    const fs::path png = dir_ / "window.png";
    if (!app.capture(png)) return {};
    auto image = ps::io::loadImage(png);
    return image ? std::move(*image) : Image{};
  }

  // A press and release without moving, after the pointer has rested on
  // the spot for longer than a frame: a tab (the Export tab) takes a press
  // only once it was hovered in the frame before (ImGui's rule for items
  // that allow overlap), and on llvmpipe under load a frame can take most of
  // a second. ImGui's input queue keeps the move, the press and the release
  // in order; each step below waits for the click's effect before the next
  // one moves the pointer, so a failure names the click that did not take.
  void click(GuiSession& app, int x, int y) {
    app.moveMouse(x, y);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    app.drag(1, x, y, x, y);
  }

  // Clicks a radio button and waits until it shows as chosen.
  bool choose(GuiSession& app, int x, int y) {
    click(app, x, y);
    return waitFor([&] { return radioChosen(capture(app), x, y); }, std::chrono::seconds(30));
  }

  bool waitForFile(const fs::path& file) {
    return waitFor([&] { return fs::exists(file); }, std::chrono::seconds(90));
  }

  // Waits for the scene to show, then clicks the Export tab open.
  bool openExportTab(GuiSession& app, Layout& l) {
    Image shot;
    if (!waitFor([&] { return !(shot = capture(app)).empty() && litFraction(shot) > 0.05f; },
                 std::chrono::seconds(60))) {
      ADD_FAILURE() << "the window never showed the scene; program log:\n" << app.log();
      return false;
    }
    l = Layout(shot.width, shot.height);
    click(app, l.exportTabX(), l.exportTabY());
    if (!waitFor([&] { return exportTabShown(capture(app), l); }, std::chrono::seconds(30))) {
      ADD_FAILURE() << "the Export tab did not open after a click at (" << l.exportTabX() << ", " << l.exportTabY()
                    << "); see " << dir_ / "window.png";
      return false;
    }
    return true;
  }

  fs::path dir_;
};

TEST_F(ExportPanel, ExportsTheSceneAtTwiceTheViewportWithoutOverwriting) {
  GuiSession app(dir_, {"shaders/default.vert", "shaders/phong.frag"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  Layout l(0, 0);
  ASSERT_TRUE(openExportTab(app, l));

  // The defaults: the viewport's size, 1x, scene only, no overwriting.
  click(app, l.exportButtonX(), l.rowY(layout::kRowExport));
  ASSERT_TRUE(waitForFile(dir_ / "export.png")) << "Export wrote nothing; program log:\n" << app.log();
  // The outcome shows in the Log as well: at 1024x768 its line under the
  // Export button is below the panel's fold.
  EXPECT_TRUE(waitFor(
      [&] {
        const std::string log = app.state("log messages").value_or("");
        return log.find("export: wrote ") != std::string::npos && log.find("export.png") != std::string::npos;
      },
      std::chrono::seconds(10)))
      << "the Log does not say what the export wrote: " << app.state("log messages").value_or("");
  auto single = ps::io::loadImage(dir_ / "export.png");
  ASSERT_TRUE(single) << single.error();
  EXPECT_NEAR(single->width, l.viewportWidth(), 2) << "not the viewport's width";
  EXPECT_NEAR(single->height, l.viewportHeight(), 2) << "not the viewport's height";
  // The same picture as the viewport shows (so the scene, not black and not the UI).
  const Image shot = capture(app);
  const int w = std::min(single->width, shot.width), h = std::min(single->height, shot.height - l.viewportTop());
  EXPECT_LT(meanDifference(*single, 0, 0, shot, 0, l.viewportTop(), w, h), 0.03f)
      << "export.png differs from the viewport in " << dir_ / "window.png";
  EXPECT_GT(litFraction(*single), 0.2f) << "export.png is mostly black";

  ASSERT_TRUE(choose(app, l.slotX(1), l.rowY(layout::kRowSize))) << "\"2x viewport\" did not take the click";
  ASSERT_TRUE(choose(app, l.slotX(1), l.rowY(layout::kRowSupersample))) << "supersample 2x did not take the click";
  click(app, l.exportButtonX(), l.rowY(layout::kRowExport));
  const fs::path doubled = dir_ / "export_0001.png";
  ASSERT_TRUE(waitForFile(doubled)) << "the 2x export wrote no export_0001.png; program log:\n" << app.log();
  auto twice = ps::io::loadImage(doubled);
  ASSERT_TRUE(twice) << twice.error();
  // The README's picture of the Export tab, with the 2x export's result line.
  if (const char* out = std::getenv("PS_SCREENSHOT_OUT"); out != nullptr && *out != '\0') {
    std::this_thread::sleep_for(std::chrono::seconds(2));
    EXPECT_TRUE(app.capture(out)) << "cannot write the screenshot to " << out;
  }
  EXPECT_EQ(twice->width, 2 * single->width);
  EXPECT_EQ(twice->height, 2 * single->height);
  if (twice->width == 2 * single->width && twice->height == 2 * single->height) {
    EXPECT_LT(meanDifference(halve(*twice), 0, 0, *single, 0, 0, single->width, single->height), 0.03f)
        << "the 2x export, halved, is not the 1x picture";
  }
  auto metadata = ps::io::readImageMetadata(doubled);
  ASSERT_TRUE(metadata) << metadata.error();
  const auto entry = metadata->find(ps::exporting::kSceneRecordKey);
  ASSERT_NE(entry, metadata->end()) << "no scene record in " << doubled;
  auto record = ps::exporting::sceneRecordFromJson(entry->second);
  ASSERT_TRUE(record) << record.error() << "\n" << entry->second;
  EXPECT_EQ(record->output.supersample, 2);
  EXPECT_EQ(record->output.width, twice->width);
  EXPECT_EQ(record->output.height, twice->height);

  // Export again: a new counter name; the earlier files stay as they were.
  const auto before = fs::last_write_time(doubled);
  click(app, l.exportButtonX(), l.rowY(layout::kRowExport));
  ASSERT_TRUE(waitForFile(dir_ / "export_0002.png")) << "the second 2x export took no new name";
  EXPECT_EQ(fs::last_write_time(doubled), before) << "export_0001.png was replaced";
  auto again = ps::io::loadImage(dir_ / "export.png");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->width, single->width) << "export.png was replaced";

  // With UI: the window as it is, at its size.
  ASSERT_TRUE(choose(app, l.slotX(1), l.rowY(layout::kRowSource))) << "\"With UI\" did not take the click";
  click(app, l.exportButtonX(), l.rowY(layout::kRowExport));
  ASSERT_TRUE(waitForFile(dir_ / "export_0003.png")) << "the With UI export wrote nothing";
  auto window = ps::io::loadImage(dir_ / "export_0003.png");
  ASSERT_TRUE(window) << window.error();
  EXPECT_EQ(window->width, l.width);
  EXPECT_EQ(window->height, l.height);
}

// A sequence runs with a progress bar while the window keeps drawing, and
// Cancel stops it early with every frame on disk complete.
TEST_F(ExportPanel, SequenceShowsProgressAndCancels) {
  // Tall enough that the Export tab's default height shows the sequence's
  // progress row without scrolling (at 1024x768 the tab scrolls).
  GuiSession app(dir_, {"shaders/displacement.vert", "shaders/phong.frag", "--window-size", "1280x1000"});
  ASSERT_TRUE(app.hasWindow()) << "no window appeared; program log:\n" << app.log();
  Layout l(0, 0);
  ASSERT_TRUE(openExportTab(app, l));
  click(app, l.sequenceButtonX(), l.sequenceHeaderY());
  // The header opens onto the button; its place is dark before that.
  ASSERT_TRUE(waitFor([&] { return lumaAt(capture(app), l.sequenceButtonX(), l.sequenceButtonY()) > 0.1f; },
                      std::chrono::seconds(30)))
      << "the Sequence section did not open; see " << dir_ / "window.png";
  // 1000 s at 30 fps, so that no machine finishes before Cancel. A click
  // into a number field selects its text, so typing replaces it.
  click(app, l.durationFieldX(), l.timesRowY());
  for (const char* digit : {"1", "0", "0", "0"}) app.key(digit);
  click(app, l.sequenceButtonX(), l.sequenceButtonY());
  const fs::path frames = dir_ / "frames";
  ASSERT_TRUE(waitForFile(frames / "frame_0003.png")) << "no frames appeared; program log:\n" << app.log();
  // While it runs, the progress bar takes the button's row and Cancel sits
  // at its right end, where the row was empty before.
  EXPECT_GT(lumaAt(capture(app), l.cancelButtonX(), l.sequenceButtonY()), 0.1f)
      << "no Cancel button while the sequence runs; see " << dir_ / "window.png";

  click(app, l.cancelButtonX(), l.sequenceButtonY());
  ASSERT_TRUE(waitFor([&] { return app.log().find("sequence: cancelled") != std::string::npos; },
                      std::chrono::seconds(60)))
      << "Cancel did not stop the sequence; program log:\n" << app.log();
  int written = 0;
  for (const auto& entry : fs::directory_iterator(frames)) {
    const std::string name = entry.path().filename().string();
    EXPECT_NE(name.front(), '.') << "a temporary file was left behind: " << name;
    auto frame = ps::io::loadImage(entry.path());
    EXPECT_TRUE(frame) << name << ": " << frame.error();
    ++written;
  }
  EXPECT_GE(written, 4);
  EXPECT_NE(app.log().find(" of 30000 frames"), std::string::npos) << "the typed duration did not take:\n" << app.log();
  EXPECT_LT(written, 30000);
}

}  // namespace
