#include "platform/input_queue.h"

#include <algorithm>

namespace ps::platform {

namespace {

// What a frame has taken so far, to judge the next event against.
struct FrameSoFar {
  std::vector<int> keys;
  std::vector<int> buttons;
  bool pressed = false;       // a key that is not a modifier, or a button, went down
  bool buttonOrWheel = false;  // a button changed or the wheel turned
  bool moved = false;          // the pointer moved
  bool typed = false;          // a character came

  static bool has(const std::vector<int>& codes, int code) {
    return std::find(codes.begin(), codes.end(), code) != codes.end();
  }

  // Whether `e` must wait for the next frame.
  bool stopsBefore(const InputEvent& e) const {
    switch (e.type) {
      case InputEvent::Type::Key:
        return has(keys, e.code) || (e.modifierKey && pressed) || (e.down && !e.modifierKey && typed);
      case InputEvent::Type::MouseButton: return has(buttons, e.code) || moved;
      case InputEvent::Type::MousePos: return buttonOrWheel;
      case InputEvent::Type::Char:
      case InputEvent::Type::Wheel:
      case InputEvent::Type::Focus: return false;
    }
    return false;
  }

  void take(const InputEvent& e) {
    switch (e.type) {
      case InputEvent::Type::Key:
        keys.push_back(e.code);
        pressed = pressed || (e.down && !e.modifierKey);
        break;
      case InputEvent::Type::MouseButton:
        buttons.push_back(e.code);
        pressed = pressed || e.down;
        buttonOrWheel = true;
        break;
      case InputEvent::Type::Wheel: buttonOrWheel = true; break;
      case InputEvent::Type::MousePos: moved = true; break;
      case InputEvent::Type::Char: typed = true; break;
      case InputEvent::Type::Focus: break;
    }
  }
};

}  // namespace

std::vector<InputEvent> InputQueue::takeFrame() {
  std::vector<InputEvent> frame;
  FrameSoFar so;
  // The first event always goes: no earlier one of its frame can clash.
  while (!events_.empty() && (frame.empty() || !so.stopsBefore(events_.front()))) {
    so.take(events_.front());
    frame.push_back(events_.front());
    events_.pop_front();
  }
  return frame;
}

}  // namespace ps::platform
