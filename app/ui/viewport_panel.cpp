#include "ui/viewport_panel.h"

#include <imgui.h>

#include <cstdint>

#include "ui/imgui_compat.h"
#include "ui/panel_window.h"

namespace ps::ui {

namespace {

// A window of its own, so the Viewport's place in the layout stays as it was.
constexpr const char* kViewportAlone = "Viewport alone";

void drawBanner(const ViewportView& view, ImVec2 origin, float width) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 pad(8.0f, 6.0f);
  const ImVec2 textSize = ImGui::CalcTextSize(view.banner.c_str(), nullptr, false, width - 2 * pad.x);
  const ImU32 colour = view.bannerIsError ? IM_COL32(200, 40, 40, 235) : IM_COL32(190, 120, 20, 235);
  draw->AddRectFilled(origin, ImVec2(origin.x + width, origin.y + textSize.y + 2 * pad.y), colour);
  draw->AddText(nullptr, 0.0f, ImVec2(origin.x + pad.x, origin.y + pad.y), IM_COL32_WHITE, view.banner.c_str(),
                nullptr, width - 2 * pad.x);
}

}  // namespace

glm::vec2 targetPixel(const ViewportFrame& f, double x, double y) {
  const double w = f.maxX - f.minX, h = f.maxY - f.minY;
  if (w <= 0.0 || h <= 0.0) return {0.0f, 0.0f};
  return {float((x - f.minX) / w * f.pixelWidth), float((f.maxY - y) / h * f.pixelHeight)};
}

ViewportFrame drawViewportPanel(const ViewportView& view) {
  ViewportFrame out;
  if (view.focusOnFirstFrame) ImGui::SetNextWindowFocus();
  ImGuiWindowFlags flags = kPanelWindowFlags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse;
  // The picture covers the whole panel: a background under it would be
  // drawn and blended for nothing, which a software renderer pays for in
  // every UI frame (bench/README.md, "The IDE's overhead").
  if (view.textureId != 0) flags |= ImGuiWindowFlags_NoBackground;
  if (view.alone) {
    const ImGuiViewport* main = ImGui::GetMainViewport();
    ImGui::SetNextWindowPos(main->Pos);
    ImGui::SetNextWindowSize(main->Size);
    flags |= ImGuiWindowFlags_NoDecoration;
  }
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0, 0));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, view.alone ? 0.0f : ImGui::GetStyle().WindowBorderSize);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowRounding, view.alone ? 0.0f : ImGui::GetStyle().WindowRounding);
  const bool open = ImGui::Begin(view.alone ? kViewportAlone : panel::kViewport, nullptr, flags);
  ImGui::PopStyleVar(3);
  if (open) {
    const ImVec2 size = ImGui::GetContentRegionAvail();
    const ImVec2 origin = ImGui::GetCursorScreenPos();
    const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
    out.pixelWidth = int(size.x * scale.x + 0.5f);
    out.pixelHeight = int(size.y * scale.y + 0.5f);
    if (size.x > 0 && size.y > 0) {
      // GL keeps row 0 at the bottom; flip v so the picture is upright.
      // Before the first scene frame there is no picture: the panel's own
      // background shows, not an unbound texture.
      if (view.textureId != 0)
        ImGui::Image(compat::textureRef(view.textureId), size, ImVec2(0, 1), ImVec2(1, 0));
      else
        ImGui::Dummy(size);
      out.minX = origin.x;
      out.minY = origin.y;
      out.maxX = origin.x + size.x;
      out.maxY = origin.y + size.y;
      if (!view.banner.empty()) drawBanner(view, origin, size.x);
      // A click on the picture focuses the panel, so its keys then apply.
      if (ImGui::IsWindowHovered() && (ImGui::IsMouseClicked(0) || ImGui::IsMouseClicked(1))) ImGui::SetWindowFocus();
    }
    out.focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    out.hovered = ImGui::IsWindowHovered(ImGuiHoveredFlags_ChildWindows | ImGuiHoveredFlags_AllowWhenBlockedByActiveItem);
  }
  ImGui::End();
  return out;
}

}  // namespace ps::ui
