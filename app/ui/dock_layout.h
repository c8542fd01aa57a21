#pragma once
// The IDE's panels are ImGui windows docked into one dockspace that fills the
// main window below the menu bar. Its default arrangement (built with ImGui's
// DockBuilder on the first run, and again on View > Reset layout): the
// Viewport over the Log on the left, the Shaders, Uniforms (with its Export
// tab) and Editor panels down the right, the Status bar across the bottom.
// The user may rearrange it; ImGui keeps the result in imgui.ini.
//
// defaultLayout says where that arrangement puts each panel without asking
// ImGui, with the same arithmetic the docking code applies to the split
// ratios DockLayout hands it (a unit test holds the two together), so that
// the GUI tests can find a panel's controls from the window size alone.
namespace ps::ui {

namespace panel {  // the windows' names, as their panels Begin them
inline constexpr const char* kViewport = "Viewport";
inline constexpr const char* kLog = "Log";
inline constexpr const char* kShaders = "Shaders";
inline constexpr const char* kUniforms = "Uniforms";  // with the Export tab
inline constexpr const char* kEditor = "Editor";
inline constexpr const char* kStatus = "Status";
}  // namespace panel

struct PanelRect {
  float x = 0, y = 0, width = 0, height = 0;
};

struct PanelRects {
  PanelRect viewport, log, shaders, uniforms, editor, status;
};

namespace dock_layout {
inline constexpr float kLeftShare = 0.58f;      // of the width: Viewport and Log
inline constexpr float kViewportShare = 0.66f;  // of the left column, over the Log
inline constexpr float kShadersHeight = 190.0f;  // at most (times the UI scale), and at most kShadersShare of the body
inline constexpr float kShadersShare = 0.4f;
inline constexpr float kUniformsShare = 0.5f;  // of the right column below Shaders, over the Editor
}  // namespace dock_layout

// work: the dockspace (the window below the menu bar); statusHeight: the
// Status panel's; separator: the gap ImGui leaves between docked panels
// (ImGuiStyle::DockingSeparatorSize, 2 pixels in the default style);
// uiScale: the UI's scale (ui/ui_scale.h), which the Shaders panel's
// height follows so that its rows still fit at 2x.
PanelRects defaultLayout(PanelRect work, float statusHeight, float separator, float uiScale = 1.0f);

// The dockspace itself, drawn each frame before any panel.
class DockLayout {
 public:
  // Submits the dockspace over the main viewport's work area, first building
  // the default arrangement when there is none yet or a reset was asked for.
  void draw();
  // Keeps the arrangement while the viewport shows alone (F11) and the
  // panels are not drawn: ImGui would otherwise undock them.
  void keepAlive();
  void requestReset() { resetRequested_ = true; }

 private:
  bool resetRequested_ = false;
};

// The Status panel's height: one row of text and the window's padding.
float statusPanelHeight();

}  // namespace ps::ui
