#include "ui/panel_window.h"

#include <algorithm>
#include <cstring>

#include "ui/item_record.h"
#include "ui/layout_file.h"
#include "ui/splitter_bar.h"

namespace ps::ui {

namespace {

// "Top right, with Shaders": where a panel would go, and what is there now.
std::string areaLabel(const PanelLayout& layout, Area a) {
  std::string label = areaName(a);
  label[0] = char(label[0] - 'a' + 'A');
  const auto& panels = layout.areas[std::size_t(a)].panels;
  label += panels.empty() ? " (empty)" : ", with ";
  for (std::size_t i = 0; i < panels.size(); ++i) label += (i > 0 ? ", " : "") + std::string(panelName(panels[i]));
  return label;
}

// The right-click menu of a panel's tab; true when it moved the panel.
bool moveMenu(PanelLayout& layout, Panel p) {
  bool moved = false;
  if (!ImGui::BeginPopupContextItem()) return false;
  if (item::BeginMenu("Move to")) {
    const Area here = areaOf(layout, p);
    for (std::size_t i = 0; i < kAreaCount; ++i)
      if (Area(i) != here && item::MenuItem(areaLabel(layout, Area(i)).c_str())) moved = movePanel(layout, p, Area(i));
    ImGui::EndMenu();
  }
  ImGui::EndPopup();
  return moved;
}

constexpr const char* kPanelPayload = "PS_PANEL";

// A tab dragged onto a tab of another area moves its panel there, as with
// docking; true when a panel was dropped on this tab's area.
bool dragAndDrop(PanelLayout& layout, Panel p, Area area) {
  if (ImGui::BeginDragDropSource()) {
    ImGui::SetDragDropPayload(kPanelPayload, &p, sizeof p);
    ImGui::Text("Move %s to another area's tabs", panelName(p));
    ImGui::EndDragDropSource();
  }
  bool moved = false;
  if (ImGui::BeginDragDropTarget()) {
    if (const ImGuiPayload* payload = ImGui::AcceptDragDropPayload(kPanelPayload)) {
      Panel dragged = Panel::Viewport;
      std::memcpy(&dragged, payload->Data, sizeof dragged);
      moved = movePanel(layout, dragged, area);
    }
    ImGui::EndDragDropTarget();
  }
  return moved;
}

void setNext(const PanelRect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.width, r.height));
}

}  // namespace

float statusPanelHeight() { return ImGui::GetFrameHeight() + 2.0f * ImGui::GetStyle().WindowPadding.y; }

PanelWindows::PanelWindows(std::optional<std::filesystem::path> file)
    : file_(std::move(file)), layout_(defaultPanelLayout()) {
  if (file_) {
    LoadedLayout loaded = loadLayout(*file_);
    layout_ = std::move(loaded.layout);
    if (!loaded.message.empty()) messages_.push_back(std::move(loaded.message));
  }
  selectionToShow_.fill(true);
}

void PanelWindows::reset() {
  layout_ = defaultPanelLayout();
  selectionToShow_.fill(true);
  save();
}

void PanelWindows::save() {
  if (!file_) return;
  if (auto saved = saveLayout(*file_, layout_); !saved) messages_.push_back(saved.error());
}

void PanelWindows::place(float uiScale) {
  const ImGuiViewport* main = ImGui::GetMainViewport();
  // The main menu bar is one frame high; the work area starts below it in
  // this very frame (ImGui's WorkPos would say so only from the next).
  const float menuH = ImGui::GetFrameHeight();
  const PanelRect work{main->Pos.x, main->Pos.y + menuH, main->Size.x, main->Size.y - menuH};
  uiScale_ = uiScale;
  tabHeight_ = ImGui::GetFrameHeight();
  rects_ = layoutRects(layout_, {work, statusPanelHeight(), uiScale});
}

PanelRect PanelWindows::windowRect(Panel p) const {
  PanelRect r = rects_.areas[std::size_t(areaOf(layout_, p))];
  r.y += tabHeight_;
  r.height = std::max(0.0f, r.height - tabHeight_);
  return r;
}

void PanelWindows::placeNext(Panel p) const { setNext(windowRect(p)); }

void PanelWindows::placeStatus() const { setNext(rects_.status); }

bool PanelWindows::drawTabs() {
  // A click on a tab is a click on its panel, as it was with docking: its
  // keys (the Viewport's, the editor's Ctrl+S) apply without another click.
  // Once the button is up: ImGui gives the clicked window (the tab strip's)
  // the focus at the end of the frame of the click, and a focus moved while
  // the tab is held would end its drag.
  if (focusNext_ && !ImGui::IsMouseDown(ImGuiMouseButton_Left))
    ImGui::SetWindowFocus(panelName(*std::exchange(focusNext_, std::nullopt)));
  bool anyChange = false;
  for (std::size_t i = 0; i < kAreaCount; ++i)
    if (!layout_.areas[i].panels.empty()) anyChange |= drawTabStrip(Area(i));
  if (anyChange) save();
  return anyChange;
}

bool PanelWindows::drawTabStrip(Area area) {
  const PanelRect r = rects_.areas[std::size_t(area)];
  setNext({r.x, r.y, r.width, tabHeight_});
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(0.0f, 0.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowMinSize, ImVec2(1.0f, 1.0f));
  ImGui::PushStyleVar(ImGuiStyleVar_WindowBorderSize, 0.0f);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, ImGui::GetStyleColorVec4(ImGuiCol_TitleBg));
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove |
                                 ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus |
                                 ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoScrollWithMouse;
  const std::string name = std::string("##area ") + areaName(area);
  const bool open = ImGui::Begin(name.c_str(), nullptr, flags);
  ImGui::PopStyleColor();
  ImGui::PopStyleVar(3);
  std::optional<Panel> clicked;
  bool tabsChanged = false;  // a panel moved in or out: the list changed under the loop
  AreaPanels& a = layout_.areas[std::size_t(area)];
  if (open && ImGui::BeginTabBar("##tabs", ImGuiTabBarFlags_FittingPolicyScroll)) {
    for (std::size_t i = 0; i < a.panels.size(); ++i) {
      const Panel p = a.panels[i];
      const bool select = selectionToShow_[std::size_t(area)] && i == a.selected;
      const bool tabOpen = item::BeginTabItem(panelName(p), nullptr, select ? ImGuiTabItemFlags_SetSelected : 0);
      if (ImGui::IsItemClicked(ImGuiMouseButton_Left)) clicked = p;
      tabsChanged = moveMenu(layout_, p) || dragAndDrop(layout_, p, area);
      if (tabOpen) ImGui::EndTabItem();
      if (tabsChanged) break;
    }
    ImGui::EndTabBar();
    selectionToShow_[std::size_t(area)] = false;
  }
  ImGui::End();
  if (clicked) focusNext_ = clicked;
  if (tabsChanged) {
    selectionToShow_.fill(true);
    return true;
  }
  if (!clicked || shows(*clicked)) return false;
  selectPanel(layout_, *clicked);
  return true;
}

void PanelWindows::drawSplitters() {
  bool ended = false;
  for (const Splitter& s : rects_.splitters) ended |= drawSplitterBar(s, uiScale_, layout_);
  if (ended) save();
}

}  // namespace ps::ui
