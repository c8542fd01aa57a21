#include "ui/texture_slot.h"

#include <imgui.h>

#include <algorithm>

#include "ui/imgui_compat.h"
#include "ui/item_record.h"

namespace ps::ui {

namespace {

const ImVec4 kErrorColour(1.0f, 0.45f, 0.45f, 1.0f);

std::string imageText(const live::UserTexture& slot) {
  if (!slot.texture) return {};
  std::string out = std::to_string(slot.width) + "x" + std::to_string(slot.height);
  static const char* const kChannels[] = {"", "grey", "grey+alpha", "RGB", "RGBA"};
  out += std::string(" ") + kChannels[std::clamp(slot.channels, 0, 4)];
  return out + (slot.floats ? ", float" : "");
}

// Only the part on screen: a slot scrolled out of view takes no drops.
void addDropTarget(DropTargets& drops, const std::string& uniform, ImVec2 topLeft, float side) {
  const ImVec2 windowMin = ImGui::GetWindowPos();
  const ImVec2 windowMax(windowMin.x + ImGui::GetWindowWidth(), windowMin.y + ImGui::GetWindowHeight());
  const float bottom = std::max(ImGui::GetItemRectMax().y, topLeft.y + side);
  const ScreenRect r{std::max(topLeft.x, windowMin.x), std::max(topLeft.y, windowMin.y), windowMax.x,
                     std::min(bottom, windowMax.y)};
  if (r.maxY > r.minY) drops.textureSlots.push_back({uniform, r});
}

}  // namespace

std::string samplingText(const TextureSampling& sampling) {
  std::string out = std::string(textureFilterName(sampling.filter)) + ", " + std::string(textureWrapName(sampling.wrap));
  return sampling.srgb ? out + ", sRGB" : out;
}

void drawTextureSlot(Workspace& ws, const live::UniformEntry& e, DropTargets* drops) {
  const live::UserTexture* slot = ws.scene->userTextures().find(e.name);
  const ImVec2 topLeft = ImGui::GetCursorScreenPos();
  // As tall as three lines of text and a row of buttons, at any UI scale.
  const float side = 3.0f * ImGui::GetFrameHeightWithSpacing();
  if (slot != nullptr && slot->texture) {
    // GL's rows are bottom first: the thumbnail flips them back.
    ImGui::Image(compat::textureRef(slot->texture.id()), ImVec2(side, side), ImVec2(0, 1), ImVec2(1, 0));
  } else {
    ImGui::Dummy(ImVec2(side, side));
    ImGui::GetWindowDrawList()->AddRect(topLeft, ImVec2(topLeft.x + side, topLeft.y + side),
                                        ImGui::GetColorU32(ImGuiCol_Border));
  }
  ImGui::SameLine();
  ImGui::BeginGroup();
  const std::string unit = e.value.empty() ? std::string() : ", unit " + std::to_string(int(e.value[0]));
  ImGui::Text("%s  sampler2D%s", e.label.c_str(), unit.c_str());
  if (slot != nullptr && !slot->file.empty()) {
    ImGui::TextUnformatted(slot->file.filename().string().c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", slot->file.string().c_str());
  } else {
    ImGui::TextDisabled("no image: the shader reads black");
  }
  if (item::SmallButton("Open...")) ws.textureBrowse = e.name;
  ImGui::SameLine();
  if (item::SmallButton("Clear") && slot != nullptr) ws.reloader->clearUserTexture(e.name);
  ImGui::SameLine();
  const std::string details = slot != nullptr ? imageText(*slot) : std::string();
  ImGui::TextDisabled("%s%s%s", details.c_str(), details.empty() ? "" : "; ",
                      samplingText(e.annotation.sampling()).c_str());
  if (slot != nullptr && !slot->error.empty()) {
    // At the visible edge: the column scrolls sideways, so its content edge
    // would grow with the text instead of wrapping it.
    const ImGuiStyle& style = ImGui::GetStyle();
    ImGui::PushTextWrapPos(ImGui::GetScrollX() + ImGui::GetWindowWidth() - style.WindowPadding.x - style.ScrollbarSize);
    ImGui::TextColored(kErrorColour, "%s", slot->error.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::EndGroup();
  if (drops) addDropTarget(*drops, e.name, topLeft, side);
}

void loadUserTexture(Workspace& ws, const std::string& uniform, const std::string& file) {
  // A failure is in the slot's error, which the slot and the Log show.
  (void)ws.reloader->setUserTexture(uniform, file);
}

}  // namespace ps::ui
