#include "ui/layout_report.h"

#include <imgui.h>
#include <imgui_internal.h>
#include <nlohmann/json.hpp>

#include <cmath>

namespace ps::ui {

namespace {

// Half a pixel of slack: ImGui's sizes are floats rounded at different steps.
constexpr float kSlack = 0.5f;

nlohmann::json pair(ImVec2 v) { return nlohmann::json::array({std::round(v.x), std::round(v.y)}); }

nlohmann::json describe(const ImGuiWindow& w, ImVec2 display) {
  // A window without contents (the menu bar's, all bar) has a scroll range
  // of its padding alone, which hides nothing.
  const bool clippedX = w.ContentSize.x > 0.0f && w.ScrollMax.x > kSlack && !w.ScrollbarX;
  const bool clippedY = w.ContentSize.y > 0.0f && w.ScrollMax.y > kSlack && !w.ScrollbarY;
  // A child may lie partly outside the screen, inside a parent that scrolls
  // to it; a window of its own may not.
  const bool child = (w.Flags & ImGuiWindowFlags_ChildWindow) != 0;
  const bool offscreen = !child && (w.Pos.x < -kSlack || w.Pos.y < -kSlack || w.Pos.x + w.Size.x > display.x + kSlack ||
                                    w.Pos.y + w.Size.y > display.y + kSlack);
  return {{"name", w.Name},
          {"pos", pair(w.Pos)},
          {"size", pair(w.Size)},
          {"content", pair(w.ContentSize)},
          {"scrollMax", pair(w.ScrollMax)},
          {"scrollbarX", w.ScrollbarX},
          {"scrollbarY", w.ScrollbarY},
          {"clippedX", clippedX},
          {"clippedY", clippedY},
          {"offscreen", offscreen}};
}

// Every tab of the tab bars drawn this frame, with its middle on screen, so
// that a test can click a tab whatever the font. A tab bar that cannot
// show all its tabs says so: clipped.
nlohmann::json describeTabs(ImGuiContext& g) {
  nlohmann::json tabs = nlohmann::json::array();
  for (int i = 0; i < g.TabBars.GetMapSize(); ++i) {
    ImGuiTabBar* bar = g.TabBars.TryGetMapData(i);
    if (bar == nullptr || bar->PrevFrameVisible < g.FrameCount - 1) continue;
    const float y = (bar->BarRect.Min.y + bar->BarRect.Max.y) * 0.5f;
    const bool clipped = bar->WidthAllTabsIdeal > bar->BarRect.GetWidth() + kSlack;
    for (ImGuiTabItem& tab : bar->Tabs) {
      const float x = bar->BarRect.Min.x + tab.Offset - bar->ScrollingAnim + tab.Width * 0.5f;
      tabs.push_back({{"label", bar->GetTabName(&tab)}, {"center", pair(ImVec2(x, y))},
                      {"selected", bar->SelectedTabId == tab.ID}, {"clipped", clipped}});
    }
  }
  return tabs;
}

}  // namespace

std::string layoutReport(float uiScale) {
  ImGuiContext& g = *ImGui::GetCurrentContext();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  nlohmann::json windows = nlohmann::json::array();
  for (const ImGuiWindow* w : g.Windows) {
    // Drawn this frame and not a tooltip, whose place follows the pointer.
    if (!w->WasActive || w->Hidden || (w->Flags & ImGuiWindowFlags_Tooltip)) continue;
    windows.push_back(describe(*w, display));
  }
  return nlohmann::json{{"display", pair(display)}, {"scale", uiScale}, {"windows", windows}, {"tabs", describeTabs(g)}}.dump(1) + "\n";
}

}  // namespace ps::ui
