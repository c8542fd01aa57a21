#pragma once
// GLFW's key numbers as ImGui wants them in an input event
// (ui/imgui_input.h). ImGui 1.86 indexes io.KeysDown by the window system's
// own numbers and learns which of them are its named keys from io.KeyMap;
// the keys it has no name for (F, G, O, S, F3) the UI asks for by GLFW's
// number, which for a letter is its capital's ASCII code
// (ui/imgui_compat.h).
struct ImGuiIO;

namespace ps::window {

// The code for ui::applyInputEvents; 0 (no key) for one outside
// io.KeysDown, which the bridge then leaves out.
int imguiKeyCode(int glfwKey);

// Fills io.KeyMap.
void mapImGuiKeys(ImGuiIO& io);

}  // namespace ps::window
