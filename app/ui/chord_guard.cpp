#include "ui/chord_guard.h"

#include <algorithm>

namespace ps::ui {

namespace {

bool isModifier(ImGuiKey key) {
  switch (key) {
    case ImGuiMod_Ctrl:
    case ImGuiMod_Shift:
    case ImGuiMod_Alt:
    case ImGuiMod_Super:
    case ImGuiKey_LeftCtrl:
    case ImGuiKey_RightCtrl:
    case ImGuiKey_LeftShift:
    case ImGuiKey_RightShift:
    case ImGuiKey_LeftAlt:
    case ImGuiKey_RightAlt:
    case ImGuiKey_LeftSuper:
    case ImGuiKey_RightSuper: return true;
    default: return false;
  }
}

}  // namespace

int chordCut(const ImVector<ImGuiInputEvent>& queue) {
  bool pressed = false;
  for (int i = 0; i < queue.Size; ++i) {
    const ImGuiInputEvent& e = queue[i];
    if (e.Type == ImGuiInputEventType_MouseButton && e.MouseButton.Down) pressed = true;
    if (e.Type != ImGuiInputEventType_Key) continue;
    const bool modifier = isModifier(e.Key.Key);
    if (!modifier && e.Key.Down) pressed = true;
    if (modifier && !e.Key.Down && pressed) return i;
  }
  return queue.Size;
}

void ChordGuard::beforeNewFrame(ImVector<ImGuiInputEvent>& queue) {
  const int cut = chordCut(queue);
  held_.assign(queue.begin() + cut, queue.end());
  queue.resize(cut);
}

void ChordGuard::afterNewFrame(ImVector<ImGuiInputEvent>& queue) {
  // Back in the queue at once, after what ImGui left: io.AddKeyEvent drops
  // an event that repeats the last queued state of its key, and it must see
  // these to judge the next ones.
  for (const ImGuiInputEvent& e : held_) queue.push_back(e);
  held_.clear();
}

}  // namespace ps::ui
