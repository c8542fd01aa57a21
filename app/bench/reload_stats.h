#pragma once
// What `bench reload` measures per save, and the order statistics it reports.
#include <string>
#include <vector>

#include "bench/save_styles.h"

namespace ps::bench {

// One save's times, in ms.
struct Sample {
  double latency = 0;      // ReloadRecord::latencyMs
  double compileLink = 0;  // ReloadRecord::compileLinkMs
  double overhead = 0;     // latency - compileLink, which is the sum of the three below
  double watcher = 0;      // first raw event -> the poll() that rebuilt: debounce, read, wake-up
  double reloadRest = 0;   // that poll() less compile+link: reading and expanding the files
  double frame = 0;        // drawFrame + glFinish of the first frame after the rebuild
  double nextFrame = 0;    // the same for the frame after it (no new program)
  double saveToFrame = 0;  // the save call's start -> frame finished (includes a poll's wait)
  // Ours, less the driver: watcher + reloadRest, from the first raw event,
  // and from the save's end (its close or rename: ReloadStep::shaderSaveEnded).
  double ours = 0;
  double oursAfterSave = 0;
  // With the build thread (bench reload --build-thread on): its compile+link
  // and warm-up, which 'watcher' and 'ours' leave out as the driver's work.
  double worker = 0;
  // With the build thread: its fixed wait for the driver's cache writes,
  // which 'watcher' and 'ours' leave out too (ours + cacheWait is the
  // stricter count).
  double cacheWait = 0;
  // The render thread's time for the save: the poll that took the program
  // in (its own compile+link included) and the first frame. Without the
  // build thread the driver's whole compile is in it.
  double stall = 0;
};

// One save style's run: the saves that reached the screen and those that did not.
struct StyleResult {
  SaveStyle style;
  std::vector<Sample> samples;
  int timeouts = 0;
  int failedBuilds = 0;   // a rebuild that did not build: the watcher read a half-written file
  int extraRebuilds = 0;  // more than one rebuild for one save
  std::string firstFailure;
};

struct Stats {
  double min = 0, p50 = 0, p90 = 0, p99 = 0, max = 0, mean = 0;
};

// Nearest-rank percentiles: p99 of 100 samples is the 99th smallest. All
// zero for no values.
Stats stats(std::vector<double> values);

// stats() of one field of every sample: statsOf(samples, &Sample::latency).
Stats statsOf(const std::vector<Sample>& samples, double Sample::*field);

}  // namespace ps::bench
