#include "ui/shaders_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <chrono>
#include <cstdio>
#include <string>

#include "cli/data_paths.h"
#include "ui/item_record.h"
#include "ui/panel_window.h"

namespace ps::ui {

namespace {

// True when the stage's "..." (choose a file in the dialog) was pressed.
bool drawStage(Workspace& ws, const char* label, bool vertex, PathField& field) {
  auto& shaders = ws.scene->shaders();
  const auto sources = shaders.sources();
  const auto& file = vertex ? sources.vertex : sources.fragment;
  ImGui::PushID(label);
  const int errors = shaders.errorsIn(file);
  const int warnings = shaders.warningsIn(file);
  ImGui::Text("%-8s", label);
  ImGui::SameLine();
  if (errors > 0) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%d error%s", errors, errors == 1 ? "" : "s");
  } else if (warnings > 0) {
    ImGui::TextColored(ImVec4(1.0f, 0.8f, 0.35f, 1.0f), "ok, %d warning%s", warnings, warnings == 1 ? "" : "s");
  } else {
    ImGui::TextColored(ImVec4(0.45f, 0.9f, 0.45f, 1.0f), "ok");
  }
  ImGui::SameLine();
  if (item::SmallButton("Edit")) {
    std::string why;
    if (!ws.open(file, &why)) field.error = why;
  }
  // The file's name here, its whole path in the field below: a long path
  // would otherwise run off a narrow panel.
  ImGui::SameLine();
  ImGui::TextUnformatted(file.filename().string().c_str());
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", file.string().c_str());

  if (field.text.empty()) field.text = file.string();
  const ImGuiStyle& style = ImGui::GetStyle();
  const float buttons = ImGui::CalcTextSize("Open").x + ImGui::CalcTextSize("...").x + 4.0f * style.FramePadding.x;
  ImGui::SetNextItemWidth(-(buttons + 2.0f * style.ItemSpacing.x));
  const bool entered = item::InputText("##path", &field.text, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  const bool browse = item::Button("...");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Choose the %s shader in the Open dialog", label);
  ImGui::SameLine();
  if (item::Button("Open") || entered) {
    // The command line's rule, without its data directories: the name is
    // taken as typed, and a directory is called one.
    auto found = cli::resolveDataPath(field.text, {});
    if (!found) {
      field.error = found.error();
    } else {
      auto next = sources;
      (vertex ? next.vertex : next.fragment) = *found;
      ws.reloader->setShaderSources(next);
      field.error.clear();
    }
  }
  if (!field.error.empty()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.45f, 1.0f));
    ImGui::TextWrapped("%s", field.error.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::PopID();
  return browse;
}

void drawLastReload(Workspace& ws) {
  const auto& history = ws.scene->shaders().history();
  if (history.empty()) return;
  const auto& last = history.back();
  const double ago = std::chrono::duration<double>(live::Clock::now() - last.when).count();
  char line[512];
  // The driver's compile is the build thread's when it built first (this
  // thread's was a lookup in the cache).
  int n = std::snprintf(line, sizeof line, "Last reload %.1f s ago (%s): %s, compile+link %.1f ms%s", ago,
                        last.trigger.c_str(), last.ok ? "ok" : "failed", last.buildThreadMs.value_or(last.compileLinkMs),
                        last.buildThreadMs ? " on the build thread" : "");
  if (last.latencyMs && n > 0 && std::size_t(n) < sizeof line)
    std::snprintf(line + n, sizeof line - std::size_t(n), ", on screen after %.1f ms", *last.latencyMs);
  ImGui::TextWrapped("%s", line);
  if (ws.reloader->buildPending()) {
    ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.75f, 0.3f, 1.0f));
    ImGui::TextWrapped("Building the edit on the build thread; the last build draws meanwhile");
    ImGui::PopStyleColor();
  }
}

// A scene file's objects, one row each with its build's state; a click
// selects one, whose shaders, uniforms and log the panels then show.
void drawObjectList(Workspace& ws) {
  if (ws.objects.empty()) return;
  ImGui::TextUnformatted("Objects");
  for (std::size_t i = 0; i < ws.objects.size(); ++i) {
    const auto& row = ws.objects[i];
    ImGui::PushID(int(i));
    if (item::Selectable(row.name.c_str(), i == ws.selectedObject, ImGuiSelectableFlags_AllowItemOverlap))
      ws.selectObject = i;
    if (!row.builds) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "failed to build");
    } else if (row.dropped) {
      ImGui::SameLine();
      ImGui::TextColored(ImVec4(1.0f, 0.75f, 0.3f, 1.0f), "too slow: the fallback draws it");
    }
    ImGui::PopID();
  }
  ImGui::Separator();
}

}  // namespace

ShadersPanelRequest drawShadersPanel(Workspace& ws) {
  ShadersPanelRequest request = ShadersPanelRequest::None;
  // A stage's row (name, state, Edit, file name) scrolls sideways in a
  // column too narrow for it.
  if (ImGui::Begin(panel::kShaders, nullptr, kPanelWindowFlags | ImGuiWindowFlags_HorizontalScrollbar)) {
    drawObjectList(ws);
    if (drawStage(ws, "vertex", true, ws.stageFields[0])) request = ShadersPanelRequest::BrowseVertex;
    if (drawStage(ws, "fragment", false, ws.stageFields[1])) request = ShadersPanelRequest::BrowseFragment;
    ImGui::Separator();
    drawLastReload(ws);
    if (item::Button("Reload")) ws.reloader->rebuildNow("reload button");
    ImGui::SameLine();
    ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    ImGui::TextWrapped("watching: %s", ws.watcherMode.c_str());
    ImGui::PopStyleColor();
  }
  ImGui::End();
  return request;
}

}  // namespace ps::ui
