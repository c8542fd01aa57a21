#include "ui/item_map.h"

#include <imgui_internal.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <utility>

#include "watch/atomic_write.h"

namespace ps::ui {

namespace {

std::string lineOf(const char* kind, const char* name, const ImRect& r, const char* window) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "\t%.0f %.0f %.0f %.0f\t", r.Min.x, r.Min.y, r.Max.x, r.Max.y);
  std::string out = kind;
  out += '\t';
  for (const char* c = name; *c != '\0'; ++c) out += (*c == '\n' || *c == '\t') ? ' ' : *c;
  out += numbers;
  out += window;
  out += '\n';
  return out;
}

std::string keyOf(const char* label, const ImGuiWindow* window) {
  return std::string(window != nullptr ? window->Name : "") + '\t' + label;
}

}  // namespace

std::unique_ptr<ItemMap> ItemMap::fromEnvironment() {
  const char* file = std::getenv("PS_UI_MAP");
  if (file == nullptr || *file == '\0') return nullptr;
  return std::make_unique<ItemMap>(file);
}

ItemMap::ItemMap(std::filesystem::path file) : file_(std::move(file)) {
  ImGuiIO& io = ImGui::GetIO();
  IM_ASSERT(io.UserData == nullptr);
  io.UserData = static_cast<ItemRecorder*>(this);
}

ItemMap::~ItemMap() {
  if (ImGui::GetCurrentContext() != nullptr && ImGui::GetIO().UserData == static_cast<ItemRecorder*>(this))
    ImGui::GetIO().UserData = nullptr;
}

void ItemMap::recordLastItem(const char* label) {
  const ImGuiWindow* window = ImGui::GetCurrentWindowRead();
  const ImRect rect(ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  // Items scrolled or clipped out of their window are not where a click lands.
  if (window != nullptr && !window->ClipRect.Overlaps(rect)) return;
  std::string line = lineOf("item", label, rect, window != nullptr ? window->Name : "");
  frame_ += line;
  lines_[keyOf(label, window)] = std::move(line);
}

void ItemMap::recordAgain(const char* label) {
  // The popup is the current window now; the item was in its parent.
  const ImGuiWindow* popup = ImGui::GetCurrentWindowRead();
  const ImGuiWindow* window = popup != nullptr ? popup->ParentWindow : nullptr;
  const std::string key = keyOf(label, window);
  const auto last = lastLines_.find(key);
  if (last == lastLines_.end()) return;
  frame_ += last->second;
  lines_[key] = last->second;
}

void ItemMap::state(const std::string& key, const std::string& value) {
  frame_ += "state\t" + key + "\t" + value + "\n";
}

void ItemMap::endFrame() {
  for (const ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
    if (!w->WasActive || w->Hidden) continue;
    frame_ += lineOf("window", w->Name, ImRect(w->Pos, ImVec2(w->Pos.x + w->Size.x, w->Pos.y + w->Size.y)), "");
  }
  lastLines_ = std::exchange(lines_, {});
  if (frame_ != written_) {
    if (auto ok = live::writeFileAtomically(file_, frame_); !ok) std::cerr << "ProgrammableShading: " << ok.error() << "\n";
    written_ = frame_;
  }
  frame_.clear();
}

}  // namespace ps::ui
