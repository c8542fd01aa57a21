#pragma once
// Keeps a chord a chord when a frame takes longer than the chord. ImGui's
// input queue hands a frame every event it holds except a second change of
// the same key, so a quick Ctrl+S whose Ctrl is let go before the S (as
// xdotool does, and as many people do) reaches one slow frame as: Ctrl up
// in the same frame as S down, and the widgets see a plain "s". The guard
// cuts the queue before a modifier's release that follows a press of
// another key or button for the length of ImGui::NewFrame, so the press is
// seen with the modifier still held and the release comes a frame later.
#include <vector>

#include <imgui.h>
#include <imgui_internal.h>

namespace ps::ui {

// Where a frame's events must stop: the index of the first release of a
// modifier (Ctrl, Shift, Alt, Super, either side or ImGui's merged one) that
// follows the press of a key that is not a modifier, or of a mouse button;
// queue.Size when there is none.
int chordCut(const ImVector<ImGuiInputEvent>& queue);

class ChordGuard {
 public:
  // Before ImGui::NewFrame: takes the events after the cut out of the queue.
  void beforeNewFrame(ImVector<ImGuiInputEvent>& queue);
  // After ImGui::NewFrame: puts them back behind what ImGui left queued, so
  // the next frame starts with them.
  void afterNewFrame(ImVector<ImGuiInputEvent>& queue);

 private:
  std::vector<ImGuiInputEvent> held_;
};

}  // namespace ps::ui
