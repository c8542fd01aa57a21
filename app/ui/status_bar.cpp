#include "ui/status_bar.h"

#include <imgui.h>

#include <filesystem>
#include <string>

#include "ui/panel_window.h"

namespace ps::ui {

std::string previewNote(int divisor) {
  if (divisor <= 1) return {};
  return "preview at 1/" + std::to_string(divisor) + " resolution while dragging";
}

void drawStatusBar(const FrameStats& stats, const SceneStatus& scene, const live::ShaderSession& shaders) {
  // Across the bottom, without a tab (ui/panel_window.h): IdeApp places it.
  const ImGuiWindowFlags flags = kPanelWindowFlags | ImGuiWindowFlags_NoScrollbar;
  if (ImGui::Begin(panel::kStatus, nullptr, flags)) {
    // Frames drawn in the last second (the window draws only on a change)
    // and what the recent ones cost (ui/frame_stats.h).
    ImGui::Text("%3.0f fps  %6.1f ms/frame", stats.fps(), stats.frameMs());
    ImGui::SameLine(0.0f, 24.0f);
    ImGui::Text("scene frames: %llu", static_cast<unsigned long long>(scene.framesDrawn));
    if (scene.lastFullMs) {
      ImGui::SameLine(0.0f, 0.0f);
      ImGui::Text(" (full size %.0f ms)", *scene.lastFullMs);
    }
    if (scene.fastViewport) {
      // Said where the frame's cost is, so nobody takes the viewport's
      // edges for what an export will look like; short, to fit 800 pixels.
      ImGui::SameLine(0.0f, 0.0f);
      ImGui::TextDisabled(" (fast: RGBA8, no MSAA)");
    }
    if (const std::string note = previewNote(scene.divisor); !note.empty()) {
      ImGui::SameLine(0.0f, 24.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "%s", note.c_str());
    }
    const auto& history = shaders.history();
    if (scene.building) {
      // The old program draws meanwhile; without this the wait looks like a
      // save that was missed.
      ImGui::SameLine(0.0f, 24.0f);
      ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "building the edit...");
    } else if (!history.empty()) {
      const auto& last = history.back();
      ImGui::SameLine(0.0f, 24.0f);
      const std::string name = std::filesystem::path(last.trigger).filename().string();
      // The driver's compile is the build thread's when it built first:
      // this thread's was a lookup in the cache.
      ImGui::Text("last reload: %s %s, compile+link %.1f ms", name.c_str(), last.ok ? "ok" : "failed",
                  last.buildThreadMs.value_or(last.compileLinkMs));
      if (last.buildThreadMs && ImGui::IsItemHovered())
        ImGui::SetTooltip("compiled on the build thread, then here from the shader cache in %.1f ms",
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
