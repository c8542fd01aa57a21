#include "ui/editor_panel.h"

#include <imgui.h>
#include <imgui_internal.h>
#include <imgui_stdlib.h>

#include <string>
#include <vector>

#include "cli/edit_target.h"
#include "ui/diff_view.h"
#include "ui/imgui_compat.h"
#include "ui/item_record.h"
#include "ui/panel_window.h"
#include "ui/wrap_row.h"

namespace ps::ui {

namespace {

constexpr const char* kGoToPopup = "Go to line";
constexpr const char* kClosePopup = "Unsaved file";

std::vector<LineMarker> markersFor(const Workspace& ws, const std::filesystem::path& file) {
  std::vector<LineMarker> out;
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(file, ec);
  for (const auto& d : ws.scene->shaders().lastOutcome().diagnostics) {
    if (d.line <= 0 || d.file.empty()) continue;
    if (std::filesystem::weakly_canonical(d.file, ec) != canonical) continue;
    out.push_back({d.line, d.column, d.severity, d.message});
  }
  return out;
}

bool button(WrapRow& row, const char* label, bool enabled = true) {
  row.next(ImGui::CalcTextSize(label, nullptr, true).x);
  ImGui::BeginDisabled(!enabled);
  const bool pressed = item::Button(label);
  ImGui::EndDisabled();
  return pressed;
}

// A bar as tall as its contents, whatever they wrap to: drawn first, in the
// draw list's front channel, and its background put behind it once its
// height is known (1.86's child windows cannot fit their contents).
void drawConflictBar(EditorTab& tab) {
  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->ChannelsSplit(2);
  draw->ChannelsSetCurrent(1);
  const ImVec2 padding = ImGui::GetStyle().FramePadding;
  ImGui::SetCursorPos(ImVec2(ImGui::GetCursorPosX() + padding.x, ImGui::GetCursorPosY() + padding.y));
  ImGui::BeginGroup();
  ImGui::PushTextWrapPos(ImGui::GetContentRegionMax().x - padding.x);
  ImGui::TextWrapped("%s changed on disk while you have unsaved edits. Saving waits until you choose:",
                     tab.buffer.path().filename().string().c_str());
  WrapRow row;
  if (button(row, "Overwrite")) {
    if (auto written = tab.buffer.overwrite(); !written) tab.message = written.error();
    else tab.message.clear();
  }
  if (button(row, "Reload from disk")) {
    // One edit in the widget's history: Ctrl+Z brings the discarded text back.
    tab.buffer.reloadFromDisk();
    tab.editor.follow(tab.buffer);
    tab.message.clear();
  }
  if (button(row, "Show the difference"))
    tab.diff = std::make_unique<DiffView>(tab.buffer.conflictingDiskText(), tab.buffer.text());
  ImGui::PopTextWrapPos();
  ImGui::EndGroup();
  const ImVec2 window = ImGui::GetWindowPos();
  const ImVec2 min(window.x + ImGui::GetWindowContentRegionMin().x, ImGui::GetItemRectMin().y - padding.y);
  const ImVec2 max(window.x + ImGui::GetWindowContentRegionMax().x, ImGui::GetItemRectMax().y + padding.y);
  draw->ChannelsSetCurrent(0);
  draw->AddRectFilled(min, max, ImGui::GetColorU32(ImVec4(0.45f, 0.28f, 0.04f, 1.0f)));
  draw->ChannelsMerge();
  ImGui::Dummy(ImVec2(0.0f, padding.y));
}

void drawGoToPopup(EditorTab& tab, std::string& field, std::string& error) {
  if (!ImGui::BeginPopup(kGoToPopup)) return;
  ImGui::TextUnformatted("Line, or line:column");
  if (ImGui::IsWindowAppearing()) ImGui::SetKeyboardFocusHere();
  const bool entered = item::InputText("##line", &field, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::SameLine();
  if (entered || item::Button("Go")) {
    if (auto place = cli::parseLineColumn(field); place && place->line <= tab.editor.lineCount()) {
      tab.editor.goTo(place->line, place->column);
      error.clear();
      field.clear();
      ImGui::CloseCurrentPopup();
    } else {
      error = "a line from 1 to " + std::to_string(tab.editor.lineCount()) + ", or line:column";
    }
  }
  if (!error.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%s", error.c_str());
  ImGui::EndPopup();
}

// text, or its end after "...", whichever is the longest that fits width.
std::string fitFromLeft(const std::string& text, float width) {
  if (ImGui::CalcTextSize(text.c_str()).x <= width) return text;
  for (std::size_t cut = 1; cut < text.size(); ++cut) {
    if ((text[cut] & 0xC0) == 0x80) continue;  // not inside a UTF-8 character
    const std::string candidate = "..." + text.substr(cut);
    if (ImGui::CalcTextSize(candidate.c_str()).x <= width) return candidate;
  }
  return "...";
}

void drawToolbar(Workspace& ws, EditorTab& tab) {
  WrapRow row;
  if (button(row, "Save")) ws.save(tab);
  if (button(row, "Undo", tab.editor.canUndo())) tab.editor.undo();
  if (button(row, "Redo", tab.editor.canRedo())) tab.editor.redo();
  if (button(row, "Find")) tab.editor.openFind();
  if (button(row, "Go to line")) ImGui::OpenPopup(kGoToPopup);
  const TextPlace at = tab.editor.cursor();
  const std::string place = "Ln " + std::to_string(at.line) + ", Col " + std::to_string(at.column);
  row.next(ImGui::CalcTextSize(place.c_str()).x);
  ImGui::AlignTextToFramePadding();
  ImGui::TextDisabled("%s", place.c_str());
  // The path on a line of its own, cut from the left to the panel's width
  // (the file name matters most), whole on hover.
  const std::string path = tab.buffer.path().string() + (tab.buffer.dirty() ? "  (unsaved)" : "");
  const std::string shown = fitFromLeft(path, ImGui::GetContentRegionAvail().x);
  ImGui::TextDisabled("%s", shown.c_str());
  if (shown != path && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", path.c_str());
}

void drawTab(Workspace& ws, EditorTab& tab, bool panelFocused) {
  if (tab.buffer.inConflict()) drawConflictBar(tab);
  drawToolbar(ws, tab);
  if (panelFocused && compat::ctrlPressed(compat::Key::G)) ImGui::OpenPopup(kGoToPopup);
  drawGoToPopup(tab, ws.goToField, ws.goToError);
  if (!tab.message.empty()) ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1.0f), "%s", tab.message.c_str());
  tab.editor.setMarkers(markersFor(ws, tab.buffer.path()));
  if (tab.editor.draw("##code", ImGui::GetContentRegionAvail(), ws.codeFont)) tab.buffer.setText(tab.editor.text());
}

void drawCloseDialog(Workspace& ws) {
  if (ws.closingTab && !ImGui::IsPopupOpen(kClosePopup)) ImGui::OpenPopup(kClosePopup);
  if (!ImGui::BeginPopupModal(kClosePopup, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  if (!ws.closingTab || *ws.closingTab >= ws.tabs.size()) {
    ws.closingTab.reset();
    ImGui::CloseCurrentPopup();
    ImGui::EndPopup();
    return;
  }
  const std::size_t index = *ws.closingTab;
  EditorTab& tab = ws.tabs[index];
  ImGui::Text("%s has unsaved edits.", tab.buffer.path().filename().string().c_str());
  bool done = false;
  if (item::Button("Save and close")) {
    done = true;
    if (ws.save(tab)) ws.close(index);  // a refused save keeps the tab, saying why
  }
  ImGui::SameLine();
  if (item::Button("Close without saving")) {
    done = true;
    ws.close(index);
  }
  ImGui::SameLine();
  if (item::Button("Cancel")) done = true;
  if (done) {
    ws.closingTab.reset();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void drawDiffWindows(Workspace& ws) {
  for (auto& tab : ws.tabs) {
    if (!tab.diff) continue;
    switch (tab.diff->draw(tab.buffer.path().filename().string(), ws.codeFont)) {
      case DiffView::Answer::None: continue;
      case DiffView::Answer::Overwrite:
        if (auto written = tab.buffer.overwrite(); !written) tab.message = written.error();
        else tab.message.clear();
        break;
      case DiffView::Answer::Reload:
        tab.buffer.reloadFromDisk();
        tab.editor.follow(tab.buffer);
        break;
      case DiffView::Answer::Close: break;
    }
    tab.diff.reset();
  }
}

}  // namespace

void drawEditorPanel(Workspace& ws) {
  if (ImGui::Begin(panel::kEditor, nullptr, kPanelWindowFlags)) {
    const bool focused = ImGui::IsWindowFocused(ImGuiFocusedFlags_RootAndChildWindows);
    if (ws.tabs.empty()) ImGui::TextDisabled("Open a shader from the Shaders panel, or click a message in the Log.");
    std::optional<std::size_t> closeNow;
    if (ImGui::BeginTabBar("files", ImGuiTabBarFlags_Reorderable | ImGuiTabBarFlags_FittingPolicyScroll)) {
      for (std::size_t i = 0; i < ws.tabs.size(); ++i) {
        EditorTab& tab = ws.tabs[i];
        const std::string label = tab.buffer.path().filename().string() + "###" + tab.buffer.path().string();
        ImGuiTabItemFlags flags = tab.buffer.dirty() ? ImGuiTabItemFlags_UnsavedDocument : 0;
        if (ws.selectTab == i) flags |= ImGuiTabItemFlags_SetSelected;
        bool open = true;
        if (item::BeginTabItem(label.c_str(), &open, flags)) {
          ws.activeTab = i;
          drawTab(ws, tab, focused);
          ImGui::EndTabItem();
        }
        if (!open) {
          if (tab.buffer.dirty()) ws.closingTab = i;
          else closeNow = i;
        }
      }
      ws.selectTab.reset();
      ImGui::EndTabBar();
    }
    if (closeNow) ws.close(*closeNow);
    if (focused && compat::ctrlPressed(compat::Key::S) && ws.activeTab && *ws.activeTab < ws.tabs.size())
      ws.save(ws.tabs[*ws.activeTab]);
  }
  ImGui::End();
  drawCloseDialog(ws);
  drawDiffWindows(ws);
}

}  // namespace ps::ui
