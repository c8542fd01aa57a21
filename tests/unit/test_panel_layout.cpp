// The IDE's panel layout as numbers (ui/panel_layout.h) and its file
// (ui/layout_file.h): the default puts each panel where docking put it (the
// GUI tests click by those numbers), the splits keep their shares across
// window sizes and give way to the minimum sizes in a small window, a panel
// moves to another area, and the file round-trips or, damaged, gives the
// default with a message.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "temp_dir.h"
#include "ui/config_files.h"
#include "ui/layout_file.h"
#include "ui/panel_layout.h"

namespace {

using namespace ps;
using ui::Area;
using ui::Panel;
using ui::PanelRect;

// A window of w x h as the IDE sees it at a scale of 1: a 19-pixel menu
// bar, a 35-pixel Status bar.
ui::LayoutFrame frameOf(float w, float h, float scale = 1.0f) {
  return {{0.0f, 19.0f * scale, w, h - 19.0f * scale}, 35.0f * scale, scale};
}

void expectRect(const PanelRect& got, PanelRect want, const char* what) {
  EXPECT_EQ(got.x, want.x) << what;
  EXPECT_EQ(got.y, want.y) << what;
  EXPECT_EQ(got.width, want.width) << what;
  EXPECT_EQ(got.height, want.height) << what;
}

const ui::Splitter& splitterOf(const ui::LayoutRects& r, ui::Split s) {
  for (const auto& sp : r.splitters)
    if (sp.split == s) return sp;
  ADD_FAILURE() << "no splitter " << int(s);
  return r.splitters.front();
}

TEST(PanelLayout, DefaultIsWhereDockingPutThePanels) {
  // Docking's arithmetic at 1024x768: 2-pixel separators, the left column
  // 58% of the width, the Viewport 66% of it, the Shaders panel 190 pixels,
  // Uniforms half of the rest (ImGui's split of the same ratios gave these).
  const ui::PanelRects r = ui::panelRects(ui::defaultPanelLayout(), frameOf(1024, 768));
  expectRect(r.viewport, {0, 19, 592, 468}, "Viewport");
  expectRect(r.log, {0, 489, 592, 242}, "Log");
  expectRect(r.shaders, {594, 19, 430, 190}, "Shaders");
  expectRect(r.uniforms, {594, 211, 430, 259}, "Uniforms");
  expectRect(r.editor, {594, 472, 430, 259}, "Editor");
  expectRect(r.status, {0, 733, 1024, 35}, "Status");
  // The Viewport keeps more than 55% of the width.
  EXPECT_GT(r.viewport.width / 1024.0f, 0.55f);
  const auto rects = ui::layoutRects(ui::defaultPanelLayout(), frameOf(1024, 768));
  EXPECT_EQ(rects.splitters.size(), 4u);
  expectRect(splitterOf(rects, ui::Split::Columns).gap, {592, 19, 2, 712}, "the columns' splitter");
}

TEST(PanelLayout, ShadersHeightFollowsTheScaleUpToItsShare) {
  // 2x: 380 pixels of rows; in a short window, 40% of the body.
  EXPECT_EQ(ui::panelRects(ui::defaultPanelLayout(), frameOf(1920, 1200, 2.0f)).shaders.height, 380.0f);
  const float bodyH = 500 - 19 - 2 - 35;
  EXPECT_EQ(ui::panelRects(ui::defaultPanelLayout(), frameOf(800, 500)).shaders.height, std::floor(bodyH * 0.4f));
  EXPECT_EQ(ui::separatorSize(2.0f), 4.0f);
}

TEST(PanelLayout, ADraggedSplitKeepsItsShareAtAnotherWindowSize) {
  ui::PanelLayout layout = ui::defaultPanelLayout();
  const auto big = ui::layoutRects(layout, frameOf(1600, 1000));
  // The pointer holds the separator by its middle.
  ui::dragSplitter(layout, splitterOf(big, ui::Split::Columns), 1001.0f);
  ui::dragSplitter(layout, splitterOf(big, ui::Split::Left), 600.0f);
  const ui::PanelRects atBig = ui::panelRects(layout, frameOf(1600, 1000));
  EXPECT_EQ(atBig.viewport.width, 1000.0f) << "the drag did not put the separator under the pointer";
  EXPECT_EQ(atBig.viewport.y + atBig.viewport.height, 599.0f);
  const ui::PanelRects atSmall = ui::panelRects(layout, frameOf(1024, 768));
  EXPECT_NEAR(atSmall.viewport.width / 1022.0f, 1000.0f / 1598.0f, 0.002f);
  EXPECT_NEAR(atSmall.viewport.height / 710.0f, atBig.viewport.height / 942.0f, 0.002f);
}

TEST(PanelLayout, MinimumSizesWinInASmallWindow) {
  ui::PanelLayout layout = ui::defaultPanelLayout();
  const auto rects = ui::layoutRects(layout, frameOf(1024, 768));
  // Dragged far right and far down: the other sides keep their minimums.
  ui::dragSplitter(layout, splitterOf(rects, ui::Split::Columns), 5000.0f);
  ui::dragSplitter(layout, splitterOf(rects, ui::Split::Right), 5000.0f);
  const ui::PanelRects r = ui::panelRects(layout, frameOf(1024, 768));
  EXPECT_EQ(r.shaders.width, ui::kMinAreaWidth);
  EXPECT_EQ(r.editor.height, ui::kMinAreaHeight);
  // A window too small for the shares: each area still has its minimum.
  const ui::PanelRects small = ui::panelRects(ui::defaultPanelLayout(), frameOf(400, 300, 1.0f));
  for (const PanelRect& p : {small.viewport, small.log, small.shaders, small.uniforms, small.editor}) {
    EXPECT_GE(p.width, ui::kMinAreaWidth);
    EXPECT_GE(p.height, ui::kMinAreaHeight);
  }
  // Smaller still: they share what there is, without overlapping.
  const ui::PanelRects tiny = ui::panelRects(ui::defaultPanelLayout(), frameOf(200, 150));
  EXPECT_LE(tiny.viewport.x + tiny.viewport.width, tiny.shaders.x);
  EXPECT_LE(tiny.shaders.y + tiny.shaders.height, tiny.uniforms.y);
  EXPECT_LE(tiny.uniforms.y + tiny.uniforms.height, tiny.editor.y);
}

TEST(PanelLayout, AMovedPanelBecomesATabOfItsNewArea) {
  ui::PanelLayout layout = ui::defaultPanelLayout();
  ASSERT_TRUE(ui::movePanel(layout, Panel::Log, Area::TopRight));
  EXPECT_FALSE(ui::movePanel(layout, Panel::Log, Area::TopRight)) << "already there";
  EXPECT_EQ(ui::areaOf(layout, Panel::Log), Area::TopRight);
  EXPECT_TRUE(ui::isShown(layout, Panel::Log)) << "a moved panel is its area's selected tab";
  EXPECT_FALSE(ui::isShown(layout, Panel::Shaders));
  // The Log's old area is empty and takes no room: the Viewport has the column.
  const ui::PanelRects r = ui::panelRects(layout, frameOf(1024, 768));
  EXPECT_EQ(r.viewport.height, 712.0f);
  EXPECT_EQ(r.log.y, 19.0f);
  EXPECT_EQ(r.shaders.width, 0.0f) << "a panel behind another tab has no rectangle";
  ui::selectPanel(layout, Panel::Shaders);
  EXPECT_TRUE(ui::isShown(layout, Panel::Shaders));
  // Moving the selected tab away selects its neighbour.
  ASSERT_TRUE(ui::movePanel(layout, Panel::Shaders, Area::BottomLeft));
  EXPECT_TRUE(ui::isShown(layout, Panel::Log));
  EXPECT_TRUE(ui::isShown(layout, Panel::Shaders));
}

TEST(PanelLayout, LayoutFileRoundTrips) {
  ui::PanelLayout layout = ui::defaultPanelLayout();
  ui::movePanel(layout, Panel::Editor, Area::TopLeft);
  ui::selectPanel(layout, Panel::Viewport);
  layout.columns = 0.7f;
  layout.rightTop = 0.25f;
  auto back = ui::parseLayout(ui::layoutJson(layout));
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(*back, layout);
  auto plain = ui::parseLayout(ui::layoutJson(ui::defaultPanelLayout()));
  ASSERT_TRUE(plain) << plain.error();
  EXPECT_EQ(*plain, ui::defaultPanelLayout());
  EXPECT_FALSE(plain->rightTop) << "the Shaders panel's default height stays the default";

  test::TempDir dir("panel_layout");
  ASSERT_TRUE(ui::saveLayout(dir / "layout.json", layout));
  const ui::LoadedLayout loaded = ui::loadLayout(dir / "layout.json");
  EXPECT_TRUE(loaded.message.empty()) << loaded.message;
  EXPECT_EQ(loaded.layout, layout);
  const ui::LoadedLayout none = ui::loadLayout(dir / "missing.json");
  EXPECT_TRUE(none.message.empty()) << "no file is no problem";
  EXPECT_EQ(none.layout, ui::defaultPanelLayout());
}

TEST(PanelLayout, DamagedFileGivesTheDefaultWithAMessage) {
  test::TempDir dir("panel_layout");
  std::string good = ui::layoutJson(ui::defaultPanelLayout());
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  const std::pair<std::string, std::string> cases[] = {
      {"{\"version\": 1, \"splits\": ", "not JSON"},
      {replaced("\"version\": 1", "\"version\": 7"), "version"},
      {replaced("\"Log\"", "\"Console\""), "\"Console\""},
      {replaced("\"Log\"", "\"Editor\""), "two places"},
      {replaced("\"top left\"", "\"far away\""), "far away"},
      {replaced("0.58", "1.5"), "columns"},
      {"[]", "version"},
  };
  for (const auto& [text, why] : cases) {
    std::ofstream(dir / "layout.json") << text;
    const ui::LoadedLayout loaded = ui::loadLayout(dir / "layout.json");
    EXPECT_EQ(loaded.layout, ui::defaultPanelLayout()) << text;
    EXPECT_NE(loaded.message.find(why), std::string::npos) << loaded.message;
    EXPECT_NE(loaded.message.find((dir / "layout.json").string()), std::string::npos) << loaded.message;
    EXPECT_NE(loaded.message.find("default layout"), std::string::npos) << loaded.message;
    // Set aside whole, before any save could write the default over it.
    EXPECT_FALSE(std::filesystem::exists(dir / "layout.json"));
    std::ifstream aside(dir / "layout.json.damaged");
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(aside), {}), text);
    EXPECT_NE(loaded.message.find("layout.json.damaged"), std::string::npos) << loaded.message;
  }
}

TEST(PanelLayout, SettingsFolderFollowsXdgConfigHome) {
  EXPECT_EQ(ui::configFolder("/cfg", "/home/u").value(), "/cfg/ProgrammableShading");
  EXPECT_EQ(ui::configFolder(nullptr, "/home/u").value(), "/home/u/.config/ProgrammableShading");
  EXPECT_EQ(ui::configFolder("", "/home/u").value(), "/home/u/.config/ProgrammableShading");
  // The XDG spec: a relative XDG_CONFIG_HOME is to be ignored.
  EXPECT_EQ(ui::configFolder("rel", "/home/u").value(), "/home/u/.config/ProgrammableShading");
  const auto none = ui::configFolder(nullptr, nullptr);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("not kept"), std::string::npos) << none.error();
  EXPECT_FALSE(ui::userLayoutFile(false)) << "a headless IDE keeps no layout";
}

}  // namespace
