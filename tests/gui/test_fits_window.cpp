// Nothing is cut off: the IDE in its real fonts at 800x600, at 1920x1200
// (standing in for big screens; the tests' X screen is that size) and at a
// content scale of 2 (forced with PS_CONTENT_SCALE, as Xvfb reports 1).
// With PS_LAYOUT_REPORT the program writes, for every window it draws,
// whether its contents reach past what it shows without a scroll bar to
// reach them (ui/layout_report.h); the test reads that for the panels, the
// Export tab and the Open dialog, and captures each view.
//
// With PS_SCREENSHOT_DIR set, the captures are also copied there (README's
// images/ide_800x600.png and images/ide_scale2x.png):
//   PS_SCREENSHOT_DIR=images xvfb-run -a -s '-screen 0 1920x1200x24' build/tests/gui/gui_tests --gtest_filter='*FitsWindow*'
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "gui_test.h"

namespace fs = std::filesystem;
using nlohmann::json;
using ps::test::GuiSession;
using ps::test::waitFor;

namespace {

struct Case {
  const char* name;  // the captures' names: ide_<name>*.png
  const char* size;
  const char* contentScale;
};

std::optional<json> readReport(const fs::path& file) {
  std::ifstream in(file);
  if (!in) return std::nullopt;
  std::stringstream text;
  text << in.rdbuf();
  auto parsed = json::parse(text.str(), nullptr, false);
  if (parsed.is_discarded()) return std::nullopt;
  return parsed;
}

bool hasWindow(const json& report, const std::string& nameContains) {
  for (const auto& w : report["windows"])
    if (w["name"].get<std::string>().find(nameContains) != std::string::npos) return true;
  return false;
}

// What a user would find cut off, one line per window or tab bar.
std::vector<std::string> clipProblems(const json& report) {
  std::vector<std::string> problems;
  for (const auto& w : report["windows"]) {
    const std::string name = w["name"];
    if (w["clippedX"]) problems.push_back(name + ": rows run " + w["scrollMax"][0].dump() + " px past its right edge, with no scroll bar");
    if (w["clippedY"]) problems.push_back(name + ": contents run " + w["scrollMax"][1].dump() + " px past its bottom, with no scroll bar");
    if (w["offscreen"]) problems.push_back(name + ": does not fit the window (at " + w["pos"].dump() + ", " + w["size"].dump() + ")");
  }
  for (const auto& t : report["tabs"])
    if (t["clipped"]) problems.push_back("tab " + t["label"].get<std::string>() + ": its tab bar cannot show all its tabs");
  return problems;
}

std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += "\n  " + l;
  return out;
}

class FitsWindow : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    PS_REQUIRE_GUI();
    dir_ = fs::temp_directory_path() / ("ps-fits-" + std::string(GetParam().name) + "-" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty() && !HasFailure()) fs::remove_all(dir_, ec);
  }

  // The report once it holds what `ready` asks for and has stopped changing
  // (the app draws a few frames after each event, then sleeps).
  std::optional<json> settledReport(const std::function<bool(const json&)>& ready) {
    std::string last;
    int steady = 0;
    std::optional<json> result;
    waitFor(
        [&] {
          std::ifstream in(report());
          std::stringstream text;
          text << in.rdbuf();
          steady = text.str() == last ? steady + 1 : 0;
          last = text.str();
          auto parsed = readReport(report());
          if (!parsed || !ready(*parsed) || steady < 5) return false;
          result = parsed;
          return true;
        },
        std::chrono::seconds(60));
    return result;
  }

  void captureAs(GuiSession& app, const std::string& suffix) {
    const std::string name = std::string("ide_") + GetParam().name + suffix + ".png";
    ASSERT_TRUE(app.capture(dir_ / name));
    if (const char* out = std::getenv("PS_SCREENSHOT_DIR")) {
      std::error_code ec;
      fs::copy_file(dir_ / name, fs::path(out) / name, fs::copy_options::overwrite_existing, ec);
      EXPECT_FALSE(ec) << "cannot copy the capture to " << out << ": " << ec.message();
    }
  }

  void click(GuiSession& app, int x, int y) {
    app.moveMouse(x, y);
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    app.drag(1, x, y, x, y);
  }

  fs::path report() const { return dir_ / "layout.json"; }
  fs::path dir_;
};

TEST_P(FitsWindow, PanelsExportTabAndOpenDialogShowEverythingOrScroll) {
  const Case& c = GetParam();
  GuiSession app(dir_, {"--window-size", c.size},
                 {{"PS_FONT", ""}, {"PS_CONTENT_SCALE", c.contentScale}, {"PS_LAYOUT_REPORT", report().string()}});
  ASSERT_TRUE(app.hasWindow()) << app.log();

  // The panels, as the window first shows them.
  const auto panels = settledReport([](const json& r) {
    for (const char* p : {"Viewport", "Log", "Shaders", "Uniforms", "Editor", "Status"})
      if (!hasWindow(r, p)) return false;
    return true;
  });
  ASSERT_TRUE(panels) << "no report with every panel in it:\n" << app.log();
  EXPECT_FLOAT_EQ((*panels)["scale"].get<float>(), std::stof(c.contentScale));
  EXPECT_EQ(app.log().find("not found"), std::string::npos) << "a font was not found:\n" << app.log();
  EXPECT_TRUE(clipProblems(*panels).empty()) << "cut off in the panels:" << joined(clipProblems(*panels));
  captureAs(app, "");

  // The Export tab, shown in the Uniforms panel's place.
  std::optional<std::pair<int, int>> exportTab;
  for (const auto& t : (*panels)["tabs"])
    if (t["label"] == "Export") exportTab = {{t["center"][0].get<int>(), t["center"][1].get<int>()}};
  ASSERT_TRUE(exportTab) << "the report names no Export tab";
  click(app, exportTab->first, exportTab->second);
  const auto exportShown = settledReport([](const json& r) {
    for (const auto& t : r["tabs"])
      if (t["label"] == "Export") return t["selected"].get<bool>();
    return false;
  });
  ASSERT_TRUE(exportShown) << "the Export tab did not open";
  EXPECT_TRUE(clipProblems(*exportShown).empty()) << "cut off with the Export tab:" << joined(clipProblems(*exportShown));
  captureAs(app, "_export");

  // File > Open's dialog (Ctrl+O).
  app.chord("ctrl", "o");
  const auto dialog = settledReport([](const json& r) { return hasWindow(r, "psFileDialog"); });
  ASSERT_TRUE(dialog) << "Ctrl+O showed no Open dialog";
  EXPECT_TRUE(clipProblems(*dialog).empty()) << "cut off with the Open dialog:" << joined(clipProblems(*dialog));
  captureAs(app, "_open_dialog");
}

INSTANTIATE_TEST_SUITE_P(Sizes, FitsWindow,
                         ::testing::Values(Case{"800x600", "800x600", "1"}, Case{"1920x1200", "1920x1200", "1"},
                                           Case{"scale2x", "1920x1200", "2"}),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name).substr(0, 1) == "s" ? std::string("Scale2x") : "Size" + std::string(info.param.name); });

}  // namespace
