#pragma once
// The events a window reported, handed to the UI a frame's worth at a time,
// so that nothing typed or clicked is lost or reordered at any frame rate.
//
// Why: ImGui (Debian's 1.86 most of all) learns input as state, read once
// per frame: a key is down or up, the pointer is here. A press and release
// of one key within one frame would leave it up, as if never pressed; at
// the 1 to 8 frames a second of a software renderer, typed keys come that
// fast. So a frame takes events in order and stops before the first one
// that would change what an earlier event of the same frame means:
// - a second change of the same key or mouse button (a tap is two frames);
// - a change of a modifier after a press of another key or of a button (a
//   quick Ctrl+S whose Ctrl is let go before the S reads as Ctrl+S in one
//   frame and the release in the next, instead of a plain "s");
// - a key press after a typed character (a text field reads a frame's keys
//   before its characters, and "a" then Backspace, rolled over, would
//   delete before it typed);
// - a pointer move after a button change or a wheel turn (a click lands
//   where the pointer was when it clicked), and a button change after a
//   pointer move (a drag is seen held and moving for a frame before its
//   release, or ImGui would see a release where no drag began).
// The rest waits for the next frames. Characters go with the frame their
// key press is in, and focus changes with whatever comes around them: a
// window that loses and regains the focus between two frames (as a window
// manager's focus dance does) ends the frame focused, with the pointer
// where the events after it put it, as ImGui then sees it.
#include <cstddef>
#include <deque>
#include <vector>

#include "platform/input_event.h"

namespace ps::platform {

class InputQueue {
 public:
  void push(const InputEvent& event) { events_.push_back(event); }
  // The next frame's events, in the order they came; empty when none wait.
  std::vector<InputEvent> takeFrame();
  bool empty() const { return events_.empty(); }
  std::size_t size() const { return events_.size(); }

 private:
  std::deque<InputEvent> events_;
};

}  // namespace ps::platform
