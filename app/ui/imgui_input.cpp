#include "ui/imgui_input.h"

#include <imgui.h>

namespace ps::ui {

namespace {

using platform::InputEvent;

// ImGui 1.86 learns input as state, read at NewFrame: the keys and buttons
// held, the pointer's place, the wheel turned since the last frame.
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

}  // namespace

void applyInputEvents(const std::vector<InputEvent>& events) {
  ImGuiIO& io = ImGui::GetIO();
  for (const InputEvent& e : events) apply(io, e);
}

bool imguiHoldsInput() { return ImGui::GetDragDropPayload() != nullptr; }

}  // namespace ps::ui
