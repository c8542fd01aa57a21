#include "ui/log_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <string>

#include "ui/dock_layout.h"

namespace ps::ui {

namespace {

ImVec4 severityColour(live::Severity s) {
  switch (s) {
    case live::Severity::Error: return ImVec4(1.0f, 0.45f, 0.45f, 1.0f);
    case live::Severity::Warning: return ImVec4(1.0f, 0.8f, 0.35f, 1.0f);
    case live::Severity::Note: return ImVec4(0.7f, 0.7f, 0.7f, 1.0f);
  }
  return ImVec4(1, 1, 1, 1);
}

void drawDiagnostics(Workspace& ws) {
  const auto& diagnostics = ws.scene.shaders().lastOutcome().diagnostics;
  if (diagnostics.empty() && ws.imageErrors.empty() && ws.meshMessages.empty()) {
    ImGui::TextDisabled("No messages: the last build was clean.");
    return;
  }
  const ImGuiTableFlags flags = ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV | ImGuiTableFlags_Resizable |
                                ImGuiTableFlags_ScrollY | ImGuiTableFlags_SizingStretchProp;
  if (!ImGui::BeginTable("diagnostics", 5, flags)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("severity", ImGuiTableColumnFlags_WidthFixed, 64.0f);
  ImGui::TableSetupColumn("file", ImGuiTableColumnFlags_WidthStretch, 2.0f);
  ImGui::TableSetupColumn("line", ImGuiTableColumnFlags_WidthFixed, 40.0f);
  ImGui::TableSetupColumn("col", ImGuiTableColumnFlags_WidthFixed, 32.0f);
  ImGui::TableSetupColumn("message", ImGuiTableColumnFlags_WidthStretch, 6.0f);
  ImGui::TableHeadersRow();
  for (std::size_t i = 0; i < diagnostics.size(); ++i) {
    const auto& d = diagnostics[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::PushID(int(i));
    // A row-wide selectable makes the whole row the click target.
    if (ImGui::Selectable("##row", false, ImGuiSelectableFlags_SpanAllColumns) && !d.file.empty()) {
      std::string why;
      if (ws.openAt(d.file, d.line, d.column, &why) == nullptr) ws.imageErrors.push_back(why);
    }
    ImGui::SameLine();
    ImGui::TextColored(severityColour(d.severity), "%s", live::severityName(d.severity));
    ImGui::TableNextColumn();
    ImGui::TextUnformatted(d.file.c_str());
    ImGui::TableNextColumn();
    if (d.line > 0) ImGui::Text("%d", d.line);
    ImGui::TableNextColumn();
    if (d.column > 0) ImGui::Text("%d", d.column);
    ImGui::TableNextColumn();
    ImGui::TextWrapped("%s", d.message.c_str());
    ImGui::PopID();
  }
  for (const auto& e : ws.imageErrors) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(severityColour(live::Severity::Error), "image");
    ImGui::TableSetColumnIndex(4);
    ImGui::TextWrapped("%s", e.c_str());
  }
  // The OBJ file's: an error (it did not load) or a warning (what it lacks).
  for (const auto& m : ws.meshMessages) {
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::TextColored(severityColour(ws.meshFailed ? live::Severity::Error : live::Severity::Warning), "mesh");
    ImGui::TableSetColumnIndex(4);
    ImGui::TextWrapped("%s", m.c_str());
  }
  ImGui::EndTable();
}

}  // namespace

void drawLogPanel(Workspace& ws, bool& showRaw) {
  if (ImGui::Begin(panel::kLog, nullptr, ImGuiWindowFlags_NoCollapse)) {
    ImGui::Checkbox("Driver's raw text", &showRaw);
    std::string raw = ws.scene.shaders().lastOutcome().rawLog;
    if (showRaw) {
      ImGui::SameLine();
      if (ImGui::SmallButton("Copy")) ImGui::SetClipboardText(raw.c_str());
      if (raw.empty()) raw = "(the driver said nothing)";
      // Read-only but selectable, so part of it can be copied with Ctrl+C.
      ImGui::InputTextMultiline("##raw", &raw, ImGui::GetContentRegionAvail(), ImGuiInputTextFlags_ReadOnly);
    } else {
      drawDiagnostics(ws);
    }
  }
  ImGui::End();
}

}  // namespace ps::ui
