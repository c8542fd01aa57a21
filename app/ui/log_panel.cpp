#include "ui/log_panel.h"

#include <algorithm>
#include <string>
#include <vector>

#include <imgui.h>
#include <imgui_stdlib.h>

#include "ui/item_record.h"
#include "ui/panel_window.h"
#include "ui/log_rows.h"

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

// A log of 20,000 errors (one mistake early in a long file) must not make
// every frame lay out 20,000 wrapped rows; the first ones are what to fix.
constexpr std::size_t kMaxRows = 500;

// "3 errors, 1 warning" for the latest build, or "" when it was clean.
std::string counts(const std::vector<live::Diagnostic>& diagnostics) {
  std::size_t errors = 0, warnings = 0;
  for (const auto& d : diagnostics) {
    errors += d.severity == live::Severity::Error;
    warnings += d.severity == live::Severity::Warning;
  }
  if (errors + warnings == 0) return {};
  const auto say = [](std::size_t n, const char* what) {
    return std::to_string(n) + " " + what + (n == 1 ? "" : "s");
  };
  return say(errors, "error") + ", " + say(warnings, "warning");
}

void drawDiagnostics(Workspace& ws) {
  const auto& diagnostics = ws.scene->shaders().lastOutcome().diagnostics;
  const std::vector<LogRow> others = otherLogRows(ws);
  if (diagnostics.empty() && others.empty()) {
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
  const std::size_t shown = std::min(diagnostics.size(), kMaxRows);
  for (std::size_t i = 0; i < shown; ++i) {
    const auto& d = diagnostics[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    ImGui::PushID(int(i));
    // A row-wide selectable makes the whole row the click target.
    if (item::Selectable("##row", false, ImGuiSelectableFlags_SpanAllColumns) && !d.file.empty()) {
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
  if (shown < diagnostics.size()) {
    ImGui::TableNextRow();
    ImGui::TableSetColumnIndex(4);
    ImGui::TextDisabled("... and %zu more (the driver's raw text has them all)", diagnostics.size() - shown);
  }
  for (std::size_t i = 0; i < others.size(); ++i) {
    const LogRow& row = others[i];
    ImGui::TableNextRow();
    ImGui::TableNextColumn();
    if (row.object) {
      ImGui::PushID(int(kMaxRows + i));
      if (item::Selectable("##object", false, ImGuiSelectableFlags_SpanAllColumns)) ws.selectObject = *row.object;
      ImGui::PopID();
      ImGui::SameLine();
    }
    ImGui::TextColored(severityColour(row.severity), "%s", row.kind);
    ImGui::TableSetColumnIndex(4);
    ImGui::TextWrapped("%s", row.text.c_str());
  }
  ImGui::EndTable();
}

}  // namespace

void drawLogPanel(Workspace& ws, bool& showRaw) {
  if (ImGui::Begin(panel::kLog, nullptr, kPanelWindowFlags)) {
    item::Checkbox("Driver's raw text", &showRaw);
    if (const std::string n = counts(ws.scene->shaders().lastOutcome().diagnostics); !n.empty()) {
      ImGui::SameLine();
      ImGui::TextDisabled("%s", n.c_str());
    }
    std::string raw = ws.scene->shaders().lastOutcome().rawLog;
    if (showRaw) {
      ImGui::SameLine();
      if (item::SmallButton("Copy")) ImGui::SetClipboardText(raw.c_str());
      if (raw.empty()) raw = "(the driver said nothing)";
      // Read-only but selectable, so part of it can be copied with Ctrl+C.
      item::InputTextMultiline("##raw", &raw, ImGui::GetContentRegionAvail(), ImGuiInputTextFlags_ReadOnly);
    } else {
      drawDiagnostics(ws);
    }
  }
  ImGui::End();
}

}  // namespace ps::ui
