#include "ui/imgui_input.h"

#include <imgui.h>
#if IMGUI_VERSION_NUM >= 18700
#include <imgui_internal.h>
#endif

namespace ps::ui {

namespace {

using platform::InputEvent;

#if IMGUI_VERSION_NUM >= 18700

void applyModifiers(ImGuiIO& io, const platform::Modifiers& m) {
  // ImGui drops an event that repeats a key's last queued state, so these
  // cost nothing when the modifiers have not changed.
  io.AddKeyEvent(ImGuiMod_Ctrl, m.ctrl);
  io.AddKeyEvent(ImGuiMod_Shift, m.shift);
  io.AddKeyEvent(ImGuiMod_Alt, m.alt);
  io.AddKeyEvent(ImGuiMod_Super, m.super);
}

void apply(ImGuiIO& io, const InputEvent& e) {
  switch (e.type) {
    case InputEvent::Type::Key:
      applyModifiers(io, e.mods);
      io.AddKeyEvent(ImGuiKey(e.code), e.down);
      break;
    case InputEvent::Type::Char: io.AddInputCharacter(unsigned(e.code)); break;
    case InputEvent::Type::MouseButton:
      applyModifiers(io, e.mods);
      io.AddMouseButtonEvent(e.code, e.down);
      break;
    case InputEvent::Type::MousePos: io.AddMousePosEvent(e.x, e.y); break;
    case InputEvent::Type::Wheel: io.AddMouseWheelEvent(e.x, e.y); break;
    case InputEvent::Type::Focus: io.AddFocusEvent(e.down); break;
  }
}

#else

void applyModifiers(ImGuiIO& io, const platform::Modifiers& m) {
  io.KeyCtrl = m.ctrl;
  io.KeyShift = m.shift;
  io.KeyAlt = m.alt;
  io.KeySuper = m.super;
}

void apply(ImGuiIO& io, const InputEvent& e) {
  constexpr int kKeys = int(sizeof(io.KeysDown) / sizeof(io.KeysDown[0]));
  constexpr int kButtons = int(sizeof(io.MouseDown) / sizeof(io.MouseDown[0]));
  switch (e.type) {
    case InputEvent::Type::Key:
      applyModifiers(io, e.mods);
      if (e.code >= 0 && e.code < kKeys) io.KeysDown[e.code] = e.down;
      break;
    case InputEvent::Type::Char: io.AddInputCharacter(unsigned(e.code)); break;
    case InputEvent::Type::MouseButton:
      applyModifiers(io, e.mods);
      if (e.code >= 0 && e.code < kButtons) io.MouseDown[e.code] = e.down;
      break;
    case InputEvent::Type::MousePos: io.MousePos = ImVec2(e.x, e.y); break;
    case InputEvent::Type::Wheel:
      io.MouseWheelH += e.x;
      io.MouseWheel += e.y;
      break;
    case InputEvent::Type::Focus: io.AddFocusEvent(e.down); break;
  }
}

#endif

}  // namespace

void applyInputEvents(const std::vector<InputEvent>& events) {
  ImGuiIO& io = ImGui::GetIO();
  for (const InputEvent& e : events) apply(io, e);
}

bool imguiHoldsInput() {
  if (ImGui::GetDragDropPayload() != nullptr) return true;
#if IMGUI_VERSION_NUM >= 18700
  return !ImGui::GetCurrentContext()->InputEventsQueue.empty();
#else
  return false;
#endif
}

}  // namespace ps::ui
