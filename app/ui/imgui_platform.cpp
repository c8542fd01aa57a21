#include "ui/imgui_platform.h"

#include <algorithm>

#include <imgui.h>

namespace ps::ui {

void OffscreenImGuiPlatform::init() {
  ImGuiIO& io = ImGui::GetIO();
  io.BackendPlatformName = "ProgrammableShading offscreen";
  last_ = std::chrono::steady_clock::now();
}

void OffscreenImGuiPlatform::newFrame() {
  ImGuiIO& io = ImGui::GetIO();
  int width = 0, height = 0;
  window_.framebufferSize(width, height);
  io.DisplaySize = ImVec2(float(width), float(height));
  io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
  const auto now = std::chrono::steady_clock::now();
  // ImGui asserts a positive step; two frames within a clock tick get a tiny one.
  io.DeltaTime = std::max(std::chrono::duration<float>(now - last_).count(), 1e-6f);
  last_ = now;
}

void OffscreenImGuiPlatform::shutdown() { ImGui::GetIO().BackendPlatformName = nullptr; }

}  // namespace ps::ui
