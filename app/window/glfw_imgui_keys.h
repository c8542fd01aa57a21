#pragma once
// GLFW's key numbers as this ImGui wants them in an input event
// (ui/imgui_input.h): 1.92 has a named key for each (ImGuiKey_A, ...); 1.86
// indexes io.KeysDown by the window system's own numbers and learns which
// of them are its named keys from io.KeyMap.
struct ImGuiIO;

namespace ps::window {

// The code for ui::applyInputEvents; 0 (no key) for a key ImGui has no name
// for, which the bridge then leaves out.
int imguiKeyCode(int glfwKey);

// 1.86: fills io.KeyMap; 1.92: nothing to do.
void mapImGuiKeys(ImGuiIO& io);

}  // namespace ps::window
