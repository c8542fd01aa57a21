#pragma once
// Frame timing for the status line.
//
// The window draws only when something changed, so its frames come in
// bursts with long gaps, and the start's first frames (compiles, uploads)
// cost many times what the later ones do. The two numbers are therefore
// kept apart, and each is one a user can check against the other: the cost
// is the median of the last kCostFrames frames (start to swap), so the
// start's frames drop out once a few more are drawn; the rate is how many
// frames ended in the second up to the latest, so an idle window shows as
// few as it drew. (Smoothing each frame's cost and 1 / the gap before it
// showed "78.9 fps 100.23 ms/frame" on a window that had drawn a handful of
// frames: the first frame's cost lingered, and a burst of two frames 10 ms
// apart counted as a hundred a second.)
#include <chrono>
#include <cstddef>
#include <deque>

namespace ps::ui {

class FrameStats {
 public:
  static constexpr std::size_t kCostFrames = 9;

  void frameDone(std::chrono::steady_clock::time_point start, std::chrono::steady_clock::time_point end);
  // The median cost of the last kCostFrames frames, ms; 0 before any.
  double frameMs() const;
  // Frames that ended within the second up to the latest frame's end.
  double fps() const { return double(ends_.size()); }

 private:
  std::deque<double> costs_;
  std::deque<std::chrono::steady_clock::time_point> ends_;
};

}  // namespace ps::ui
