#pragma once
// A row of buttons that wraps instead of running off a narrow panel: before
// each button after the first, next() puts it on the same line when it fits
// in what is left of the window's width, and on a new line when not.
#include <imgui.h>

namespace ps::ui {

class WrapRow {
 public:
  // Where the row may end: the right edge of the space left at its start.
  WrapRow() : limit_(ImGui::GetCursorScreenPos().x + ImGui::GetContentRegionAvail().x) {}

  // textWidth: the width of the button's label (ImGui::CalcTextSize).
  void next(float textWidth) {
    const ImGuiStyle& style = ImGui::GetStyle();
    const float width = textWidth + 2.0f * style.FramePadding.x;
    if (started_) {
      const float right = ImGui::GetItemRectMax().x + style.ItemSpacing.x + width;
      if (right <= limit_) ImGui::SameLine();
    }
    started_ = true;
  }

 private:
  float limit_;
  bool started_ = false;
};

}  // namespace ps::ui
