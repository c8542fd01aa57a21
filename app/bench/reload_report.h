#pragma once
// `bench reload`'s results as a Markdown table (p50 / p99 per save style and
// for all saves) and as JSON (every statistic, and what the run was run on).
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "bench/compile_measure.h"
#include "bench/reload_stats.h"

namespace ps::bench {

// What the run was, for the report's head and the JSON's fields.
struct RunDescription {
  int saves = 0;  // per style
  int width = 0, height = 0, samples = 0, planeQuads = 0;  // the frame drawn after each reload
  bool inotify = true;
  std::string watcherDescription;
  std::chrono::milliseconds debounce{0};
  std::optional<int> pollMs;
  std::string glRenderer, glVendor, glVersion, glPlatform;
  double betweenSavesMs = 0;
  std::vector<double> loadBefore, loadAfter;  // loadAverage(), empty when unknown
  std::string shaderCache;  // where the driver's cache was, or "off"
  bool buildThread = false;  // an edit built on a second context first (live::BuildWorker)
};

// Issue 15's target: our share of a reload (the file event to a linked
// program, less the driver's compile and link) at most this at p99, in
// every save style. It is taken from the save's end (Sample::oursAfterSave):
// a writer's own time between its first write and its close is not ours.
inline constexpr double kTargetOursP99Ms = 5.0;

// The 1-, 5- and 15-minute load averages: frames on llvmpipe share the CPU
// cores with whatever else runs, so a figure means little without them.
// Empty when /proc/loadavg cannot be read.
std::vector<double> loadAverage();

struct Report {
  std::string table;  // Markdown, with a head naming the run and a verdict on the target
  std::string json;   // ends with a newline
};

Report makeReport(const RunDescription& run, const std::vector<StyleResult>& results,
                  const std::vector<CompileFigures>& compiles);

}  // namespace ps::bench
