#pragma once
// The measurement loop of `bench reload`: save, poll the reloader until the
// program is rebuilt, draw and finish one frame, mark it presented, and take
// the times from the reload record; then wait out the gap before the next
// save, counting any rebuild in it as a split save.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <filesystem>
#include <mutex>
#include <optional>
#include <string>

#include "base/result.h"
#include "bench/reload_stats.h"
#include "bench/save_styles.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "render/camera.h"
#include "render/render_target.h"
#include "render/scene_params.h"

namespace ps::bench {

using Clock = std::chrono::steady_clock;

// Between saves: longer than the watcher's 250 ms burst window, so each save
// is measured as a person's save (seconds apart) and not as part of a burst,
// which the watcher deliberately waits longer for. Rebuilds in this gap are
// counted as split saves.
inline constexpr std::chrono::milliseconds kBetweenSaves{300};
// A save whose frame has not come by then is reported as a timeout.
inline constexpr std::chrono::milliseconds kSaveTimeout{3000};

inline double ms(Clock::duration d) { return std::chrono::duration<double, std::milli>(d).count(); }

// The watcher's wake callback, turned into something the loop can sleep on.
class WakeSignal {
 public:
  void notify();
  std::uint64_t count();
  // Returns when a wake newer than `seen` came, or at `until`.
  void waitPast(std::uint64_t seen, Clock::time_point until);

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::uint64_t count_ = 0;
};

// Everything one run needs, built once.
struct ReloadBench {
  live::SceneSession& scene;
  live::LiveReloader& reloader;
  WakeSignal& wake;
  const render::RenderTarget& target;
  render::OrbitCamera camera;
  render::SceneParams params = render::defaultSceneParams();

  // Draws the plane and waits for the GPU; returns the time it took.
  double drawAndFinish();

  // Polls until the program is rebuilt and its frame is out, or `until`.
  // Returns the sample of that rebuild, nothing on timeout.
  std::optional<Sample> awaitRebuild(Clock::time_point until, Clock::time_point saveStart);

  // The first line of the last build's report.
  std::string lastBuildProblem() const;
};

struct StyleRun {
  SaveStyle style;
  std::filesystem::path file;  // the fragment shader the reloader watches
  std::string baseText;        // its text, which savedText() varies
  std::uint32_t run = 0;       // this run's number, for savedText()
  int saves = 0;
  std::chrono::milliseconds saveTimeout = kSaveTimeout;
};

// Saves `run.saves` times in `run.style` and measures each save. Fails only
// when a save cannot be written; timeouts and failed builds are counted.
Result<StyleResult> measureStyle(ReloadBench& bench, const StyleRun& run);

}  // namespace ps::bench
