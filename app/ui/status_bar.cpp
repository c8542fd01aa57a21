#include "ui/status_bar.h"

#include <imgui.h>

#include <filesystem>

#include "ui/dock_layout.h"

namespace ps::ui {

void drawStatusBar(const FrameStats& stats, const live::ShaderSession& shaders) {
  // Docked into a node without a tab bar (ui/dock_layout.cpp); its settings
  // are saved, as those of every docked window must be, to stay docked.
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoScrollbar;
  if (ImGui::Begin(panel::kStatus, nullptr, flags)) {
    ImGui::Text("%5.1f fps  %6.2f ms/frame", stats.fps(), stats.frameMs());
    const auto& history = shaders.history();
    if (!history.empty()) {
      const auto& last = history.back();
      ImGui::SameLine(0.0f, 24.0f);
      const std::string name = std::filesystem::path(last.trigger).filename().string();
      ImGui::Text("last reload: %s %s, compile+link %.1f ms", name.c_str(), last.ok ? "ok" : "failed",
                  last.compileLinkMs);
      if (last.latencyMs) {
        ImGui::SameLine(0.0f, 0.0f);
        ImGui::Text(", latency %.1f ms", *last.latencyMs);
      }
    }
  }
  ImGui::End();
}

}  // namespace ps::ui
