#pragma once
// Hands a frame's input events (platform/input_queue.h) to ImGui, before
// ImGui::NewFrame. The one place that knows how this ImGui learns input:
// 1.92 takes events (io.AddKeyEvent and friends) and 1.86 takes state
// (io.KeysDown, io.MousePos, ...), so the file has a part for each until
// the move to Debian's 1.86 is done; each is compiled and tested against
// its own ImGui (tests/imgui186).
#include <vector>

#include "platform/input_event.h"

namespace ps::ui {

// Key codes in the events are what this ImGui wants: an ImGuiKey for 1.92,
// the index into io.KeysDown (the window system's own number) for 1.86.
void applyInputEvents(const std::vector<platform::InputEvent>& events);

// Whether ImGui still holds input it has not acted on, so the program draws
// another frame for it: its own event queue (1.92; 1.86 has none), or a drag
// and drop in flight. A drop is delivered the frame after its target first
// saw the payload; when press, moves and release came in one poll, that can
// be a frame after the last event, and without it the drop would wait for
// the next input.
bool imguiHoldsInput();

}  // namespace ps::ui
