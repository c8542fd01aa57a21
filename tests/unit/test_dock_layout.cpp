// The IDE's dock layout under ImGui's null backend (no window, no GPU): the
// default arrangement puts each panel exactly where ui::defaultLayout says
// (the GUI tests click by those numbers); the layout file lives under
// XDG_CONFIG_HOME; a rearranged layout comes back from imgui.ini on the next
// start instead of being rebuilt, and Reset layout restores the default.
#include <gtest/gtest.h>

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>

#include "temp_dir.h"
#include "ui/dock_layout.h"
#include "ui/layout_file.h"
#include "ui/main_menu.h"

namespace {

using namespace ps;

constexpr const char* kPanels[] = {ui::panel::kViewport, ui::panel::kLog,    ui::panel::kShaders,
                                   ui::panel::kUniforms, ui::panel::kEditor, ui::panel::kStatus};

// A context set up as ui::ImGuiLayer sets up the IDE's, with ini as its
// layout file (empty: none).
class Context {
 public:
  explicit Context(std::string ini) : ini_(std::move(ini)) {
    context_ = ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.ConfigFlags |= ImGuiConfigFlags_DockingEnable;
    io.IniFilename = ini_.empty() ? nullptr : ini_.c_str();
    io.DisplaySize = ImVec2(1024, 768);
    // ImGui 1.92 rasterises glyphs as frames ask for them and hands the
    // atlas to a renderer that says it takes texture updates; none runs
    // here, so the updates are left unconsumed and nothing is drawn.
    io.BackendFlags |= ImGuiBackendFlags_RendererHasTextures;
  }
  ~Context() { ImGui::DestroyContext(context_); }  // writes imgui.ini
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  // A frame as the IDE draws one: the menu bar, the dockspace, the panels.
  void frame() {
    ImGui::GetIO().DeltaTime = 1.0f / 60.0f;
    ImGui::NewFrame();
    EXPECT_EQ(ui::drawMainMenu({}).kind, ui::MenuAction::Kind::None);
    layout.draw();
    for (const char* name : kPanels) {
      ImGui::Begin(name);
      ImGui::End();
    }
    ImGui::Render();
  }
  void frames(int n) {
    for (int i = 0; i < n; ++i) frame();
  }

  ui::DockLayout layout;

 private:
  std::string ini_;
  ImGuiContext* context_ = nullptr;
};

ImGuiWindow* window(const char* name) {
  ImGuiWindow* w = ImGui::FindWindowByName(name);
  EXPECT_NE(w, nullptr) << name;
  return w;
}

// Each panel where defaultLayout puts it, in the work area below the menu bar.
void expectDefaultLayout() {
  // Below the menu bar, one frame high: the GUI tests count on that.
  const float menuH = ImGui::GetFrameHeight();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  const ui::PanelRects expected = ui::defaultLayout({0.0f, menuH, display.x, display.y - menuH},
                                                    ui::statusPanelHeight(), ImGui::GetStyle().DockingSeparatorSize);
  const std::pair<const char*, ui::PanelRect> panels[] = {
      {ui::panel::kViewport, expected.viewport}, {ui::panel::kLog, expected.log},
      {ui::panel::kShaders, expected.shaders},   {ui::panel::kUniforms, expected.uniforms},
      {ui::panel::kEditor, expected.editor},     {ui::panel::kStatus, expected.status}};
  for (const auto& [name, rect] : panels) {
    ImGuiWindow* w = window(name);
    if (w == nullptr) continue;
    EXPECT_TRUE(w->DockIsActive) << name << " is not docked";
    EXPECT_FLOAT_EQ(w->Pos.x, rect.x) << name;
    EXPECT_FLOAT_EQ(w->Pos.y, rect.y) << name;
    EXPECT_FLOAT_EQ(w->Size.x, rect.width) << name;
    EXPECT_FLOAT_EQ(w->Size.y, rect.height) << name;
  }
}

std::string readFile(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Sets an environment variable for the test's lifetime.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::string& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    setenv(name, value.c_str(), 1);
  }
  ~ScopedEnv() {
    if (old_)
      setenv(name_, old_->c_str(), 1);
    else
      unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(DockLayout, DefaultPanelsLandWhereDefaultLayoutSays) {
  Context context("");
  // Docking puts the windows into their nodes in their second frame; the
  // IDE draws two frames before it reads any input (IdeApp::run), so from
  // the first input on the panels are in place.
  context.frames(2);
  expectDefaultLayout();
  context.frames(2);
  expectDefaultLayout();
  // The sizes the GUI tests assume at 1024x768: the right column starts at
  // 58% of the width, the Shaders panel is 190 pixels high.
  const ImGuiWindow* shaders = window(ui::panel::kShaders);
  ASSERT_NE(shaders, nullptr);
  EXPECT_NEAR(shaders->Pos.x, 1024 * 0.58f, 2.0f);
  EXPECT_FLOAT_EQ(shaders->Size.y, 190.0f);
}

TEST(DockLayout, LayoutFileFollowsXdgConfigHome) {
  EXPECT_EQ(ui::layoutFilePath("/cfg", "/home/u").value(), "/cfg/ProgrammableShading/imgui.ini");
  EXPECT_EQ(ui::layoutFilePath(nullptr, "/home/u").value(), "/home/u/.config/ProgrammableShading/imgui.ini");
  EXPECT_EQ(ui::layoutFilePath("", "/home/u").value(), "/home/u/.config/ProgrammableShading/imgui.ini");
  // The XDG spec: a relative XDG_CONFIG_HOME is to be ignored.
  EXPECT_EQ(ui::layoutFilePath("rel", "/home/u").value(), "/home/u/.config/ProgrammableShading/imgui.ini");
  const auto none = ui::layoutFilePath(nullptr, nullptr);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().find("not kept"), std::string::npos) << none.error();
}

TEST(DockLayout, LayoutIsWrittenUnderXdgConfigHome) {
  test::TempDir dir("dock_layout");
  ScopedEnv xdg("XDG_CONFIG_HOME", (dir / "config").string());
  const auto file = ui::prepareLayoutFile();
  ASSERT_TRUE(file) << file.error();
  EXPECT_EQ(*file, dir / "config/ProgrammableShading/imgui.ini");
  EXPECT_TRUE(std::filesystem::is_directory(file->parent_path())) << "the folder is made when missing";
  EXPECT_FALSE(std::filesystem::exists(*file));
  {
    Context context(file->string());
    context.frames(3);
  }
  const std::string ini = readFile(*file);
  EXPECT_NE(ini.find("[Docking][Data]"), std::string::npos) << ini;
  EXPECT_NE(ini.find("[Window][Viewport]"), std::string::npos) << ini;
}

TEST(DockLayout, RearrangedLayoutPersistsAndResetRestoresTheDefault) {
  test::TempDir dir("dock_layout");
  const std::string ini = (dir / "imgui.ini").string();
  {
    Context context(ini);
    context.frames(3);
    // The user drags the Log onto the Shaders panel: they share a node.
    ImGui::DockBuilderDockWindow(ui::panel::kLog, window(ui::panel::kShaders)->DockId);
    context.frames(3);
    EXPECT_EQ(window(ui::panel::kLog)->DockId, window(ui::panel::kShaders)->DockId);
  }
  Context context(ini);
  context.frames(3);
  ASSERT_NE(window(ui::panel::kLog), nullptr);
  EXPECT_EQ(window(ui::panel::kLog)->DockId, window(ui::panel::kShaders)->DockId)
      << "the saved layout was not restored";
  context.layout.requestReset();
  context.frames(3);
  EXPECT_NE(window(ui::panel::kLog)->DockId, window(ui::panel::kShaders)->DockId);
  expectDefaultLayout();
}

}  // namespace
