#pragma once
// GLFW's callbacks' arguments as platform::InputEvent values: the keys keep
// GLFW's numbers (the bridge to ImGui renumbers them), and the modifiers
// count the event's own key, which X11 reports only from the next event on.
#include "platform/input_event.h"

namespace ps::platform {

InputEvent glfwKeyEvent(int key, bool down, int mods);
InputEvent glfwButtonEvent(int button, bool down, int mods);
InputEvent glfwCharEvent(unsigned codepoint);
InputEvent glfwPointerEvent(double x, double y);
// Where the pointer is once it has left the window: nowhere.
InputEvent glfwPointerLeftEvent();
InputEvent glfwWheelEvent(double x, double y);
InputEvent glfwFocusEvent(bool focused);

}  // namespace ps::platform
