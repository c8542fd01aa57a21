#include "ui/editor_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "ui/dock_layout.h"

namespace ps::ui {

namespace {

struct Marker {
  int line;  // 1-based
  live::Severity severity;
  std::string message;
};

std::vector<Marker> markersFor(const Workspace& ws, const std::filesystem::path& file) {
  std::vector<Marker> out;
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(file, ec);
  for (const auto& d : ws.scene.shaders().lastOutcome().diagnostics) {
    if (d.line <= 0 || d.file.empty()) continue;
    if (std::filesystem::weakly_canonical(d.file, ec) != canonical) continue;
    out.push_back({d.line, d.severity, d.message});
  }
  return out;
}

int lineOfOffset(const char* text, int offset) { return int(std::count(text, text + offset, '\n')); }

int offsetOfLine(const char* text, int length, int line) {
  int current = 1, i = 0;
  for (; i < length && current < line; ++i) {
    if (text[i] == '\n') ++current;
  }
  return i;
}

int onEditCallback(ImGuiInputTextCallbackData* data) {
  auto* tab = static_cast<EditorTab*>(data->UserData);
  if (tab->jumpToLine > 0) {
    data->CursorPos = data->SelectionStart = data->SelectionEnd = offsetOfLine(data->Buf, data->BufTextLen, tab->jumpToLine);
    tab->jumpToLine = 0;
  }
  tab->cursorLine = lineOfOffset(data->Buf, data->CursorPos);
  return 0;
}

void drawConflictBar(EditorTab& tab) {
  ImGui::PushStyleColor(ImGuiCol_ChildBg, ImVec4(0.55f, 0.35f, 0.05f, 1.0f));
  ImGui::BeginChild("conflict", ImVec2(0, ImGui::GetFrameHeightWithSpacing() * 1.6f), ImGuiChildFlags_Borders);
  ImGui::TextUnformatted("This file changed on disk while you have unsaved edits.");
  if (ImGui::Button("Reload from disk")) tab.buffer.reloadFromDisk();
  ImGui::SameLine();
  if (ImGui::Button("Keep mine")) tab.buffer.keepMine();
  ImGui::EndChild();
  ImGui::PopStyleColor();
}

void drawGutterAndMarkers(const EditorTab& tab, const std::vector<Marker>& markers, ImVec2 origin, float gutter,
                          int lines) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float lineH = ImGui::GetTextLineHeight();
  const float padY = ImGui::GetStyle().FramePadding.y;
  const float padX = ImGui::GetStyle().FramePadding.x;
  const float width = ImGui::GetWindowWidth() + ImGui::GetScrollX();
  for (const auto& m : markers) {
    const float y = origin.y + padY + float(m.line - 1) * lineH;
    const ImU32 band = m.severity == live::Severity::Error ? IM_COL32(200, 50, 50, 70) : IM_COL32(200, 160, 40, 60);
    draw->AddRectFilled(ImVec2(origin.x, y), ImVec2(origin.x + width, y + lineH), band);
  }
  char number[16];
  for (int i = 0; i < lines; ++i) {
    std::snprintf(number, sizeof number, "%4d", i + 1);
    draw->AddText(ImVec2(origin.x, origin.y + padY + float(i) * lineH), IM_COL32(130, 130, 140, 255), number);
  }
  // Each marked line carries its message after the code, like an IDE's inline hint.
  const std::string& text = tab.buffer.text();
  for (const auto& m : markers) {
    const int start = offsetOfLine(text.data(), int(text.size()), m.line);
    const auto end = text.find('\n', std::size_t(start));
    const float codeWidth =
        ImGui::CalcTextSize(text.data() + start, text.data() + (end == std::string::npos ? text.size() : end)).x;
    const float y = origin.y + padY + float(m.line - 1) * lineH;
    const ImU32 colour = m.severity == live::Severity::Error ? IM_COL32(255, 120, 120, 255) : IM_COL32(255, 210, 90, 255);
    draw->AddText(ImVec2(origin.x + gutter + padX + codeWidth + 24.0f, y), colour, ("<- " + m.message).c_str());
  }
}

void followCursor(EditorTab& tab) {
  if (tab.cursorLine == tab.followedLine) return;  // leave the user's own scrolling alone
  tab.followedLine = tab.cursorLine;
  const float lineH = ImGui::GetTextLineHeight();
  const float y = ImGui::GetStyle().FramePadding.y + float(tab.cursorLine) * lineH;
  const float top = ImGui::GetScrollY();
  const float visible = ImGui::GetWindowHeight() - ImGui::GetStyle().ScrollbarSize;
  if (y < top) ImGui::SetScrollY(y);
  if (y + lineH > top + visible) ImGui::SetScrollY(y + lineH - visible);
}

void drawCode(Workspace& ws, EditorTab& tab) {
  const auto markers = markersFor(ws, tab.buffer.path());
  std::string& text = tab.buffer.text();
  const int lines = int(std::count(text.begin(), text.end(), '\n')) + 1;
  ImGui::BeginChild("code", ImVec2(0, 0), ImGuiChildFlags_None, ImGuiWindowFlags_HorizontalScrollbar);
  const float lineH = ImGui::GetTextLineHeight();
  const float gutter = ImGui::CalcTextSize("00000").x + 8.0f;
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  drawGutterAndMarkers(tab, markers, origin, gutter, lines);
  if (tab.jumpToLine > 0) {
    ImGui::SetScrollY(std::max(0.0f, float(tab.jumpToLine - 4) * lineH));
    ImGui::SetKeyboardFocusHere();
  }
  ImGui::SetCursorScreenPos(ImVec2(origin.x + gutter, origin.y));
  // Tall enough for every line, so the child scrolls and the gutter stays in step.
  const float height = float(lines + 1) * lineH + 2.0f * ImGui::GetStyle().FramePadding.y;
  const float width = std::max(ImGui::GetContentRegionAvail().x, 600.0f);
  ImGui::PushStyleColor(ImGuiCol_FrameBg, ImVec4(0, 0, 0, 0));
  ImGui::InputTextMultiline("##code", &text, ImVec2(width, height),
                            ImGuiInputTextFlags_AllowTabInput | ImGuiInputTextFlags_CallbackAlways, onEditCallback,
                            &tab);
  ImGui::PopStyleColor();
  if (ImGui::IsItemActive()) followCursor(tab);
  ImGui::EndChild();
}

void drawTab(Workspace& ws, EditorTab& tab) {
  if (tab.buffer.inConflict()) drawConflictBar(tab);
  if (ImGui::SmallButton("Save")) {
    auto saved = tab.buffer.save();
    tab.message = saved ? "" : saved.error();
  }
  ImGui::SameLine();
  ImGui::TextDisabled("%s%s", tab.buffer.path().string().c_str(), tab.buffer.dirty() ? "  (unsaved)" : "");
  if (!tab.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%s", tab.message.c_str());
  drawCode(ws, tab);
}

}  // namespace

void drawEditorPanel(Workspace& ws) {
  if (ImGui::Begin(panel::kEditor, nullptr, ImGuiWindowFlags_NoCollapse)) {
    if (ws.tabs.empty()) ImGui::TextDisabled("Open a shader from the Shaders panel, or click a message in the Log.");
    if (ImGui::BeginTabBar("files")) {
      for (std::size_t i = 0; i < ws.tabs.size(); ++i) {
        EditorTab& tab = ws.tabs[i];
        const std::string label = tab.buffer.path().filename().string() + (tab.buffer.dirty() ? " *" : "") + "###" +
                                  tab.buffer.path().string();
        const ImGuiTabItemFlags flags = ws.selectTab == i ? ImGuiTabItemFlags_SetSelected : 0;
        if (ImGui::BeginTabItem(label.c_str(), nullptr, flags)) {
          ws.activeTab = i;
          drawTab(ws, tab);
          ImGui::EndTabItem();
        }
      }
      ws.selectTab.reset();
      ImGui::EndTabBar();
    }
    const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    if (focused && ImGui::IsKeyChordPressed(ImGuiMod_Ctrl | ImGuiKey_S) && ws.activeTab && *ws.activeTab < ws.tabs.size()) {
      EditorTab& tab = ws.tabs[*ws.activeTab];
      auto saved = tab.buffer.save();
      tab.message = saved ? "" : saved.error();
    }
  }
  ImGui::End();
}

}  // namespace ps::ui
