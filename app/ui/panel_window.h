#pragma once
// The panel layout (ui/panel_layout.h) on screen, with ImGui calls that
// Dear ImGui 1.86 has as well as 1.92 (no docking). Each area is a window
// along its top holding its tab strip (one tab per panel, as docking showed
// them, and a right-click menu to move a panel to another area); below it,
// the selected panel's own window, which its panel Begins under its name
// (panel::kViewport...) after placeNext. Between the areas, splitters: thin
// windows over the separators that a drag moves. The Status bar has no tab.
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <imgui.h>

#include "ui/panel_layout.h"

namespace ps::ui {

// What a panel's window needs to stay where the layout puts it: ImGui
// neither moves, resizes, collapses nor saves it, and a click does not
// raise it over the splitters.
inline constexpr ImGuiWindowFlags kPanelWindowFlags = ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoMove |
                                                      ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                                                      ImGuiWindowFlags_NoSavedSettings |
                                                      ImGuiWindowFlags_NoBringToFrontOnFocus;

// The Status panel's height: one row of text and the window's padding.
float statusPanelHeight();

class PanelWindows {
 public:
  // file: where the layout is kept (read now, written on each change);
  // none: the default, kept nowhere (a headless IDE).
  explicit PanelWindows(std::optional<std::filesystem::path> file);

  const PanelLayout& layout() const { return layout_; }
  const std::optional<std::filesystem::path>& file() const { return file_; }
  // View > Reset layout: the default, saved.
  void reset();
  // Writes the layout to its file (at each change, and when the IDE ends).
  void save();
  // This frame's rectangles, for the main viewport less the main menu bar
  // (one frame high), after ImGui::NewFrame and before any panel.
  void place(float uiScale);
  // The panel is its area's selected tab: its panel is drawn this frame.
  bool shows(Panel p) const { return isShown(layout_, p); }
  // Where the panel's window goes this frame: its area less the tab strip.
  PanelRect windowRect(Panel p) const;
  // Sets the next window's place to the panel's (or the Status bar's).
  void placeNext(Panel p) const;
  void placeStatus() const;
  // The tab strips, before the panels; the splitters, after them (so that
  // they lie over the panels' edges). A changed layout is saved, and
  // drawTabs says so: a tab moved into a strip is laid out by ImGui the
  // frame after it first appears, so the caller draws two more frames.
  bool drawTabs();
  void drawSplitters();
  // Problems met on the way (a damaged file, a failed save), in words.
  std::vector<std::string> takeMessages() { return std::exchange(messages_, {}); }

 private:
  bool drawTabStrip(Area area);

  std::optional<std::filesystem::path> file_;
  PanelLayout layout_;
  LayoutRects rects_;
  float tabHeight_ = 0;
  float uiScale_ = 1.0f;
  // Areas whose tab bar must be told its selected tab (at start, after a move).
  std::array<bool, kAreaCount> selectionToShow_{};
  std::optional<Panel> focusNext_;  // a tab was clicked: its panel takes the keyboard
  std::vector<std::string> messages_;
};

}  // namespace ps::ui
