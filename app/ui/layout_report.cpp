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
  const bool clippedX = w.ScrollMax.x > kSlack && !w.ScrollbarX;
  const bool clippedY = w.ScrollMax.y > kSlack && !w.ScrollbarY;
  const bool offscreen = w.Pos.x < -kSlack || w.Pos.y < -kSlack || w.Pos.x + w.Size.x > display.x + kSlack ||
                         w.Pos.y + w.Size.y > display.y + kSlack;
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

}  // namespace

std::string layoutReport(float uiScale) {
  const ImGuiContext& g = *ImGui::GetCurrentContext();
  const ImVec2 display = ImGui::GetIO().DisplaySize;
  nlohmann::json windows = nlohmann::json::array();
  for (const ImGuiWindow* w : g.Windows) {
    // Drawn this frame and not a tooltip, whose place follows the pointer.
    if (!w->WasActive || w->Hidden || (w->Flags & ImGuiWindowFlags_Tooltip)) continue;
    windows.push_back(describe(*w, display));
  }
  return nlohmann::json{{"display", pair(display)}, {"scale", uiScale}, {"windows", windows}}.dump(1) + "\n";
}

}  // namespace ps::ui
