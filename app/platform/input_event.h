#pragma once
// One input event as the window system reported it, in the order it came,
// for the UI's input queue (platform/input_queue.h). Plain data: no window
// system's or ImGui's types, so the queue and its tests see neither.
namespace ps::platform {

struct Modifiers {
  bool ctrl = false;
  bool shift = false;
  bool alt = false;
  bool super = false;
  bool operator==(const Modifiers&) const = default;
};

struct InputEvent {
  enum class Type { Key, Char, MouseButton, MousePos, Wheel, Focus };
  Type type = Type::Key;
  // Key: the key, numbered as the bridge that made the event hands it to
  // ImGui; MouseButton: 0 left, 1 right, 2 middle; Char: the code point.
  int code = 0;
  // Key and MouseButton: pressed (true) or released; Focus: gained.
  bool down = false;
  // Key: one of Ctrl, Shift, Alt or Super, of either side.
  bool modifierKey = false;
  // Key, Char and MouseButton: the modifiers held at this event, the
  // event's own key counted (a Ctrl press has ctrl set, its release not).
  Modifiers mods;
  // MousePos: window coordinates, both -FLT_MAX once the pointer has left
  // the window; Wheel: the horizontal and vertical offsets.
  float x = 0.0f;
  float y = 0.0f;

  bool operator==(const InputEvent&) const = default;
};

}  // namespace ps::platform

namespace ps::platform {

// Where a window on screen sends every InputEvent as it happens.
struct InputEventSink {
  virtual ~InputEventSink() = default;
  virtual void onInputEvent(const InputEvent& event) = 0;
};

}  // namespace ps::platform
