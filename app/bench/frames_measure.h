#pragma once
// One scene of `bench frames`: our frame and the floor's, timed in turns.
#include <functional>

#include "bench/frame_timer.h"
#include "bench/frames_report.h"

namespace ps::bench {

struct Interleaved {
  std::vector<FrameTime> ours, floor;
};

// `warmup` untimed frames of each (llvmpipe compiles a program at its first
// draw), then `frames` timed frames of each in pairs, the pair's order
// alternating (ours first, then the floor first), so that the machine's
// drift and whatever one frame leaves behind fall on both.
Interleaved interleave(const FrameTimer& timer, const std::function<void()>& ours, const std::function<void()>& floor,
                       int warmup, int frames);

// The medians of the clock's and of the wall times.
void summarise(const Interleaved& times, SceneResult& result);

// The largest difference of any channel of two images of the same size.
double maxDifference(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace ps::bench
