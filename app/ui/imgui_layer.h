#pragma once
// Dear ImGui's context, its platform backend (ui/imgui_platform.h) and its
// OpenGL 3 backend, owned together: created after the window's context is
// current, destroyed before it goes.
// The context also owns the fonts: Roboto for the UI and Cousine for code
// (ui/font_files.h), drawn at the UI scale (ui/ui_scale.h). ImGui 1.86 draws
// glyphs from an atlas baked at one size, so a new scale scales the style
// and bakes the fonts again at the new size.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

#include "ui/imgui_platform.h"
#include "ui/ui_scale.h"

namespace ps::ui {

class ImGuiLayer {
 public:
  // userSettings false: the user's UI scale is neither read nor written, so
  // a headless IDE draws at scale 1 and leaves the user's as it was. (The
  // panel layout is ui/panel_window.h's; ImGui keeps no settings file.)
  ImGuiLayer(std::unique_ptr<ImGuiPlatform> platform, bool userSettings);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  // Applies a changed scale first, then starts ImGui's frame.
  void beginFrame();
  // Builds the draw lists and draws them into the bound window framebuffer.
  void endFrame();
  // Input not yet applied: the platform's queue hands a frame at most one
  // press or release of a key or button (so that a tap shorter than a frame
  // still registers, platform/input_queue.h), and the rest wait for the
  // following frames.
  bool inputQueued() const;

  // The UI's font (the default) and the code editor's monospaced one, for
  // compat::pushFont. When a file is missing (a message says so) or
  // PS_FONT=builtin, ImGui's built-in font stands in and these are null,
  // which pushFont takes as "keep the current font". Both change when the
  // scale does: read them each frame, after beginFrame.
  ImFont* uiFont() const { return uiFont_; }
  ImFont* codeFont() const { return codeFont_; }

  // The monitor's content scale, from the platform backend (or PS_CONTENT_SCALE,
  // which then wins over what the window reports).
  void setContentScale(float scale);
  float contentScale() const { return contentScale_; }
  // View > UI scale; kept in ui_scale.json for the next start.
  void setScaleChoice(const UiScaleChoice& choice);
  const UiScaleChoice& scaleChoice() const { return choice_; }
  // The factor the UI is drawn at now.
  float scale() const { return effectiveUiScale(choice_, contentScale_); }

  // Problems met on the way (a missing font, an unreadable setting), in
  // words, for the UI to show once; the caller takes them.
  std::vector<std::string> takeMessages();

 private:
  void loadFonts(float scale);
  void applyScale();

  std::unique_ptr<ImGuiPlatform> platform_;
  std::string scaleFile_;  // ui_scale.json; empty: not kept
  ImFont* uiFont_ = nullptr;
  ImFont* codeFont_ = nullptr;
  ImGuiStyle baseStyle_;  // the style at a scale of 1
  UiScaleChoice choice_;
  float contentScale_ = 1.0f;
  bool contentScaleForced_ = false;
  float appliedScale_ = 0.0f;  // what the style and fonts hold; 0: not yet applied
  std::vector<std::string> messages_;
  std::string reportFile_;  // PS_LAYOUT_REPORT (ui/layout_report.h); empty: none
  std::string lastReport_;
};

}  // namespace ps::ui
