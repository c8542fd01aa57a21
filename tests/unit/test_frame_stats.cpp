// The status line's two numbers, from frames as the window draws them: only
// when something changed, so with long gaps, and with a start whose first
// frames cost far more than the rest. Each number must be possible beside
// the other and say what it says in the window's own terms.
#include <gtest/gtest.h>

#include <chrono>

#include "ui/frame_stats.h"

namespace {

using ps::ui::FrameStats;
using Clock = std::chrono::steady_clock;
using std::chrono::milliseconds;

// A frame that starts at `at` (from the clock's zero) and costs `cost`.
void frame(FrameStats& stats, milliseconds at, milliseconds cost) {
  const Clock::time_point start{at};
  stats.frameDone(start, start + cost);
}

TEST(FrameStats, AWindowDrawingWithoutPauseShowsItsRateAndItsCost) {
  FrameStats stats;
  for (int i = 0; i < 30; ++i) frame(stats, milliseconds(100 * i), milliseconds(100));
  EXPECT_NEAR(stats.frameMs(), 100.0, 1e-9);
  EXPECT_NEAR(stats.fps(), 10.0, 1.0);
}

TEST(FrameStats, TheStartsSlowFramesLeaveTheCostOnceFastFramesFollow) {
  FrameStats stats;
  frame(stats, milliseconds(0), milliseconds(900));  // the start: compiles, uploads
  frame(stats, milliseconds(900), milliseconds(300));
  for (int i = 0; i < 10; ++i) frame(stats, milliseconds(1200 + 10 * i), milliseconds(10));
  EXPECT_NEAR(stats.frameMs(), 10.0, 1e-9);
}

TEST(FrameStats, AnIdleWindowsShortBurstIsNotARate) {
  // After the start the window sleeps; a hover draws two frames 10 ms apart.
  // Those are two frames in the last second, not a hundred a second.
  FrameStats stats;
  for (int i = 0; i < 3; ++i) frame(stats, milliseconds(100 * i), milliseconds(100));
  frame(stats, milliseconds(5000), milliseconds(5));
  frame(stats, milliseconds(5010), milliseconds(5));
  EXPECT_NEAR(stats.fps(), 2.0, 1e-9);
  EXPECT_LE(stats.fps(), 1000.0 / stats.frameMs());
}

TEST(FrameStats, NothingDrawnYetIsZero) {
  FrameStats stats;
  EXPECT_EQ(stats.frameMs(), 0.0);
  EXPECT_EQ(stats.fps(), 0.0);
}

}  // namespace
