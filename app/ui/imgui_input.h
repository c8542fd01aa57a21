#pragma once
// Hands a frame's input events (platform/input_queue.h) to ImGui, before
// ImGui::NewFrame. The one place that knows how ImGui learns input: 1.86
// takes state (io.KeysDown, io.MousePos, ...), not events, so a key pressed
// and released between two frames would never be seen; the queue hands
// over at most one change of each key and button a frame, and this sets the
// state to what the events say.
#include <vector>

#include "platform/input_event.h"

namespace ps::ui {

// Key codes in the events are indices into io.KeysDown: the window
// system's own numbers (window/glfw_imgui_keys.h).
void applyInputEvents(const std::vector<platform::InputEvent>& events);

// Whether ImGui still holds input it has not acted on, so the program draws
// another frame for it: a drag and drop in flight. A drop is delivered the
// frame after its target first saw the payload; when press, moves and
// release came in one poll, that can be a frame after the last event, and
// without it the drop would wait for the next input.
bool imguiHoldsInput();

}  // namespace ps::ui
