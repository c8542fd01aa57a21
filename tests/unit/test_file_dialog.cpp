// The Open and Save as dialog drawn under ImGui's null backend (no window,
// no GPU): it opens as a modal popup, a folder that cannot be listed leaves
// it open and drawable instead of failing, the layout report sees it whole,
// and Escape closes it without choosing anything.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_internal.h>

#include <optional>
#include <string>

#include "null_imgui.h"
#include "temp_dir.h"
#include "ui/file_dialog.h"
#include "ui/layout_report.h"

namespace {

using namespace ps;

std::optional<std::filesystem::path> frame(test::NullImGui& imgui, ui::FileDialog& dialog) {
  imgui.newFrame();
  auto chosen = dialog.draw();
  ImGui::Render();
  return chosen;
}

bool dialogShown() {
  for (const ImGuiWindow* w : ImGui::GetCurrentContext()->Windows)
    if (std::string(w->Name).find("###psFileDialog") != std::string::npos && w->Active) return true;
  return false;
}

TEST(FileDialog, AMissingFolderKeepsTheDialogOpenAndEscapeClosesIt) {
  test::NullImGui imgui;
  ps::test::TempDir dir("file_dialog");
  ui::FileDialog dialog;
  dialog.startOpen(dir / "no-such-folder", ui::kShaderFilter);
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(frame(imgui, dialog).has_value());
  EXPECT_TRUE(dialog.open());
  EXPECT_TRUE(dialogShown());
  // At 800x600 the dialog fits the window, and nothing in it is cut off.
  const std::string report = ui::layoutReport(1.0f);
  EXPECT_NE(report.find("psFileDialog"), std::string::npos);
  EXPECT_EQ(report.find("\"clippedX\": true"), std::string::npos) << report;
  EXPECT_EQ(report.find("\"offscreen\": true"), std::string::npos) << report;

  imgui.key(GLFW_KEY_ESCAPE, true);
  EXPECT_FALSE(frame(imgui, dialog).has_value());
  imgui.key(GLFW_KEY_ESCAPE, false);
  frame(imgui, dialog);
  EXPECT_FALSE(dialog.open());
  frame(imgui, dialog);
  EXPECT_FALSE(dialogShown());
}

TEST(FileDialog, SaveAsOpensInTheSameDialogWithItsOwnTitle) {
  test::NullImGui imgui;
  ps::test::TempDir dir("file_dialog");
  dir.write("", "a.frag", "x");
  ui::FileDialog dialog;
  dialog.startSaveAs(dir.path(), ui::kShaderFilter, {"New fragment shader", "my.frag", ".frag", "Use it", true});
  for (int i = 0; i < 3; ++i) EXPECT_FALSE(frame(imgui, dialog).has_value());
  EXPECT_TRUE(dialog.saving());
  EXPECT_TRUE(dialog.checkbox());
  EXPECT_NE(ImGui::FindWindowByName("New fragment shader###psFileDialog"), nullptr);
}

}  // namespace
