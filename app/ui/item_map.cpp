#include "ui/item_map.h"

#include <cstdio>
#include <cstdlib>
#include <iostream>

#include "watch/atomic_write.h"

namespace ps::ui {

namespace {

void appendLine(std::string& out, const char* kind, const char* name, const ImRect& r, const char* window) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, "\t%.0f %.0f %.0f %.0f\t", r.Min.x, r.Min.y, r.Max.x, r.Max.y);
  out += kind;
  out += '\t';
  for (const char* c = name; *c != '\0'; ++c) out += (*c == '\n' || *c == '\t') ? ' ' : *c;
  out += numbers;
  out += window;
  out += '\n';
}

}  // namespace

std::unique_ptr<ItemMap> ItemMap::fromEnvironment() {
  const char* file = std::getenv("PS_UI_MAP");
  if (file == nullptr || *file == '\0') return nullptr;
  return std::make_unique<ItemMap>(file);
}

ItemMap::ItemMap(std::filesystem::path file) : file_(std::move(file)) {
  ImGuiContext* ctx = ImGui::GetCurrentContext();
  IM_ASSERT(ctx != nullptr && ctx->TestEngine == nullptr);
  ctx->TestEngine = static_cast<PsItemHook*>(this);
  ctx->TestEngineHookItems = true;
}

ItemMap::~ItemMap() {
  if (ImGuiContext* ctx = ImGui::GetCurrentContext(); ctx != nullptr && ctx->TestEngine == this) {
    ctx->TestEngine = nullptr;
    ctx->TestEngineHookItems = false;
  }
}

void ItemMap::onItem(ImGuiID, const char* label, const ImRect& rect, const ImGuiWindow* window) {
  // Items scrolled or clipped out of their window are not where a click lands.
  if (window != nullptr && !window->ClipRect.Overlaps(rect)) return;
  appendLine(frame_, "item", label, rect, window != nullptr ? window->Name : "");
}

void ItemMap::state(const std::string& key, const std::string& value) {
  frame_ += "state\t" + key + "\t" + value + "\n";
}

void ItemMap::endFrame() {
  for (const ImGuiWindow* w : ImGui::GetCurrentContext()->Windows) {
    if (!w->WasActive || w->Hidden) continue;
    appendLine(frame_, "window", w->Name, ImRect(w->Pos, ImVec2(w->Pos.x + w->Size.x, w->Pos.y + w->Size.y)), "");
  }
  if (frame_ != written_) {
    if (auto ok = live::writeFileAtomically(file_, frame_); !ok) std::cerr << "ProgrammableShading: " << ok.error() << "\n";
    written_ = frame_;
  }
  frame_.clear();
}

}  // namespace ps::ui
