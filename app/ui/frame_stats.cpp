#include "ui/frame_stats.h"

#include <algorithm>
#include <vector>

namespace ps::ui {

void FrameStats::frameDone(std::chrono::steady_clock::time_point start, std::chrono::steady_clock::time_point end) {
  costs_.push_back(std::chrono::duration<double, std::milli>(end - start).count());
  if (costs_.size() > kCostFrames) costs_.pop_front();
  ends_.push_back(end);
  while (end - ends_.front() >= std::chrono::seconds(1)) ends_.pop_front();
}

double FrameStats::frameMs() const {
  if (costs_.empty()) return 0.0;
  std::vector<double> sorted(costs_.begin(), costs_.end());
  std::sort(sorted.begin(), sorted.end());
  const std::size_t n = sorted.size();
  return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0;
}

}  // namespace ps::ui
