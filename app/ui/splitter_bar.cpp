#include "ui/splitter_bar.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>

#include "ui/item_record.h"

namespace ps::ui {

namespace {

const char* splitName(Split s) {
  switch (s) {
    case Split::Columns: return "##splitter columns";
    case Split::Left: return "##splitter left";
    case Split::RightTop: return "##splitter right top";
    case Split::Right: return "##splitter right";
  }
  return "##splitter";
}

}  // namespace

bool drawSplitterBar(const Splitter& s, float uiScale, PanelLayout& layout) {
  // The separator is 2 pixels; the pointer finds it over a few more on
  // either side, over the panels' edges.
  const float reach = std::max(2.0f, std::floor(3.0f * uiScale));
  const ImVec2 pos = s.vertical ? ImVec2(s.gap.x - reach, s.gap.y) : ImVec2(s.gap.x, s.gap.y - reach);
  const ImVec2 size = s.vertical ? ImVec2(s.gap.width + 2 * reach, s.gap.height)
                                 : ImVec2(s.gap.width, s.gap.height + 2 * reach);
  ImGui::SetNextWindowPos(pos);
  ImGui::SetNextWindowSize(size);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  // Not NoBringToFrontOnFocus: ImGui creates such a window behind all the
  // others, where the panels' edges would hide it from the pointer.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBackground |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoScrollWithMouse;
  bool ended = false;
  if (ImGui::Begin(splitName(s.split), nullptr, flags)) {
    item::InvisibleButton("##bar", size);
    const bool active = ImGui::IsItemActive();
    const bool hovered = ImGui::IsItemHovered();
    if (active || hovered) ImGui::SetMouseCursor(s.vertical ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_ResizeNS);
    ended = ImGui::IsItemDeactivated();
    // The release's frame too: in a slow frame ImGui applies the pointer's
    // last moves and the release together, and the split must end under it.
    if (active || ended) dragSplitter(layout, s, s.vertical ? ImGui::GetIO().MousePos.x : ImGui::GetIO().MousePos.y);
    const ImU32 colour = ImGui::GetColorU32(active ? ImGuiCol_SeparatorActive
                                            : hovered ? ImGuiCol_SeparatorHovered
                                                      : ImGuiCol_Border);
    ImGui::GetWindowDrawList()->AddRectFilled(ImVec2(s.gap.x, s.gap.y),
                                              ImVec2(s.gap.x + s.gap.width, s.gap.y + s.gap.height), colour);
  }
  ImGui::End();
  ImGui::PopStyleVar(3);
  return ended;
}

}  // namespace ps::ui
