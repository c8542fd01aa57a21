#include "platform/glfw_input_event.h"

#include <GLFW/glfw3.h>

#include <cfloat>

namespace ps::platform {

namespace {

Modifiers fromGlfw(int mods) {
  return {(mods & GLFW_MOD_CONTROL) != 0, (mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_ALT) != 0,
          (mods & GLFW_MOD_SUPER) != 0};
}

// The modifier a key is, as a GLFW_MOD_* bit; 0 for any other key.
int modifierBit(int key) {
  switch (key) {
    case GLFW_KEY_LEFT_CONTROL:
    case GLFW_KEY_RIGHT_CONTROL: return GLFW_MOD_CONTROL;
    case GLFW_KEY_LEFT_SHIFT:
    case GLFW_KEY_RIGHT_SHIFT: return GLFW_MOD_SHIFT;
    case GLFW_KEY_LEFT_ALT:
    case GLFW_KEY_RIGHT_ALT: return GLFW_MOD_ALT;
    case GLFW_KEY_LEFT_SUPER:
    case GLFW_KEY_RIGHT_SUPER: return GLFW_MOD_SUPER;
    default: return 0;
  }
}

}  // namespace

InputEvent glfwKeyEvent(int key, bool down, int mods) {
  InputEvent e;
  e.type = InputEvent::Type::Key;
  e.code = key;
  e.down = down;
  const int bit = modifierBit(key);
  e.modifierKey = bit != 0;
  // X11 gives a key event the modifier state from before it, so a Ctrl
  // press arrives without GLFW_MOD_CONTROL and its release with it. (Two
  // Ctrl keys held and one let go then reads as no Ctrl: rare, and the next
  // event of the other key puts it right.)
  if (bit != 0) mods = down ? (mods | bit) : (mods & ~bit);
  e.mods = fromGlfw(mods);
  return e;
}

InputEvent glfwButtonEvent(int button, bool down, int mods) {
  InputEvent e;
  e.type = InputEvent::Type::MouseButton;
  e.code = button;
  e.down = down;
  e.mods = fromGlfw(mods);
  return e;
}

InputEvent glfwCharEvent(unsigned codepoint) {
  InputEvent e;
  e.type = InputEvent::Type::Char;
  e.code = int(codepoint);
  return e;
}

namespace {

InputEvent eventAt(InputEvent::Type type, float x, float y) {
  InputEvent e;
  e.type = type;
  e.x = x;
  e.y = y;
  return e;
}

}  // namespace

InputEvent glfwPointerEvent(double x, double y) { return eventAt(InputEvent::Type::MousePos, float(x), float(y)); }
InputEvent glfwPointerLeftEvent() { return eventAt(InputEvent::Type::MousePos, -FLT_MAX, -FLT_MAX); }
InputEvent glfwWheelEvent(double x, double y) { return eventAt(InputEvent::Type::Wheel, float(x), float(y)); }

InputEvent glfwFocusEvent(bool focused) {
  InputEvent e;
  e.type = InputEvent::Type::Focus;
  e.down = focused;
  return e;
}

}  // namespace ps::platform
