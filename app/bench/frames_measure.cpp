#include "bench/frames_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "bench/reload_stats.h"

namespace ps::bench {

Interleaved interleave(const FrameTimer& timer, const std::function<void()>& ours, const std::function<void()>& floor,
                       const FrameCount& count) {
  double pairMs = 0.0;
  for (int i = 0; i < count.warmup; ++i) pairMs = timer.time(ours).wallMs + timer.time(floor).wallMs;
  int frames = count.most;
  if (count.budgetMs > 0.0 && pairMs > 0.0)
    frames = std::clamp(int(count.budgetMs / pairMs), std::min(count.least, count.most), count.most);
  Interleaved t;
  for (int i = 0; i < frames; ++i) {
    if (i % 2 == 0) {
      t.ours.push_back(timer.time(ours));
      t.floor.push_back(timer.time(floor));
    } else {
      t.floor.push_back(timer.time(floor));
      t.ours.push_back(timer.time(ours));
    }
  }
  return t;
}

void summarise(const Interleaved& times, SceneResult& result) {
  auto median = [](const std::vector<FrameTime>& v, double FrameTime::*field) {
    std::vector<double> values;
    for (const FrameTime& t : v) values.push_back(t.*field);
    return stats(std::move(values)).p50;
  };
  result.frames = int(times.ours.size());
  result.oursMs = median(times.ours, &FrameTime::ms);
  result.floorMs = median(times.floor, &FrameTime::ms);
  result.oursWallMs = median(times.ours, &FrameTime::wallMs);
  result.floorWallMs = median(times.floor, &FrameTime::wallMs);
  result.oursCpuMs = median(times.ours, &FrameTime::cpuMs);
  result.floorCpuMs = median(times.floor, &FrameTime::cpuMs);
}

double maxDifference(const std::vector<float>& a, const std::vector<float>& b) {
  if (a.size() != b.size()) return std::numeric_limits<double>::infinity();
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, double(std::fabs(a[i] - b[i])));
  return worst;
}

}  // namespace ps::bench
