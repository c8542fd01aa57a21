#pragma once
// One scene of `bench frames`: our frame and the floor's, timed in turns.
#include <functional>

#include "bench/frame_timer.h"
#include "bench/frames_report.h"

namespace ps::bench {

struct Interleaved {
  std::vector<FrameTime> ours, floor;
};

struct FrameCount {
  int warmup = 3;       // untimed frames of each: llvmpipe compiles a program at its first draw
  int most = 15;        // timed frames of each, at most
  int least = 5;        // and at least, whatever the budget
  double budgetMs = 0;  // the wall time the timed frames may take, by the last warm-up pair; 0: no limit
};

// The warm-up frames, then timed frames of each in pairs, the pair's order
// alternating (ours first, then the floor first), so that the machine's
// drift and whatever one frame leaves behind fall on both. As many pairs as
// fit the budget, within least..most.
Interleaved interleave(const FrameTimer& timer, const std::function<void()>& ours, const std::function<void()>& floor,
                       const FrameCount& count);

// The medians of the clock's, the wall's and the CPU times.
void summarise(const Interleaved& times, SceneResult& result);

// The largest difference of any channel of two images of the same size.
double maxDifference(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace ps::bench
