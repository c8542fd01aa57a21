#include "bench/reload_measure.h"

#include "render/scene_renderer.h"
#include "render/window_frame.h"

namespace ps::bench {

void WakeSignal::notify() {
  {
    const std::lock_guard lock(mutex_);
    ++count_;
  }
  cv_.notify_all();
}

std::uint64_t WakeSignal::count() {
  const std::lock_guard lock(mutex_);
  return count_;
}

void WakeSignal::waitPast(std::uint64_t seen, Clock::time_point until) {
  std::unique_lock lock(mutex_);
  cv_.wait_until(lock, until, [&] { return count_ != seen; });
}

double ReloadBench::drawAndFinish() {
  const auto start = Clock::now();
  render::drawFrame({scene.shaders().program(), scene.mesh(live::MeshKind::Plane), camera, params, scene.textures()},
                    target);
  render::finishGpuWork();
  return ms(Clock::now() - start);
}

std::optional<Sample> ReloadBench::awaitRebuild(Clock::time_point until, Clock::time_point saveStart) {
  for (;;) {
    const std::uint64_t seen = wake.count();
    const auto pollStart = Clock::now();
    const live::ReloadStep step = reloader.poll();
    if (step.shadersRebuilt) {
      const auto pollEnd = Clock::now();
      Sample s;
      s.frame = drawAndFinish();
      const auto presented = Clock::now();
      scene.shaders().markPresented(presented);
      const live::ReloadRecord& record = scene.shaders().history().back();
      s.latency = record.latencyMs.value_or(0.0);
      s.compileLink = record.compileLinkMs;
      s.overhead = s.latency - s.compileLink;
      s.worker = step.workerMs.value_or(0.0);
      s.cacheWait = step.cacheWaitMs.value_or(0.0);
      s.watcher = s.latency - ms(presented - pollStart) - s.worker - s.cacheWait;
      s.stall = ms(presented - pollStart);
      s.reloadRest = ms(pollEnd - pollStart) - s.compileLink;
      s.saveToFrame = ms(presented - saveStart);
      s.ours = s.watcher + s.reloadRest;
      s.oursAfterSave =
          ms(pollStart - step.shaderSaveEnded.value_or(pollStart)) - s.worker - s.cacheWait + s.reloadRest;
      s.nextFrame = drawAndFinish();
      return s;
    }
    const auto now = Clock::now();
    if (now >= until) return std::nullopt;
    wake.waitPast(seen, until);
  }
}

std::string ReloadBench::lastBuildProblem() const {
  const auto& outcome = scene.shaders().lastOutcome();
  std::string report = outcome.report();
  if (const auto nl = report.find('\n'); nl != std::string::npos) report.resize(nl);
  return report.empty() ? "the build failed" : report;
}

Result<StyleResult> measureStyle(ReloadBench& bench, const StyleRun& run) {
  StyleResult result{run.style, {}, 0, 0, 0, {}};
  auto noteFirst = [&result](int save, const std::string& what) {
    if (result.firstFailure.empty()) result.firstFailure = "save " + std::to_string(save) + ": " + what;
  };
  // An undo returns to a text built before: the two it alternates between
  // are each built once, unmeasured.
  const int unmeasured = run.style == SaveStyle::Undo ? 2 : 0;
  for (int i = -unmeasured; i < run.saves; ++i) {
    const std::string text = savedText(run.baseText, run.run, run.style, i + unmeasured);
    if (i < 0) {
      const auto start = Clock::now();
      if (auto saved = save(run.style, run.file, text); !saved) return Error{saved.error()};
      (void)bench.awaitRebuild(start + run.saveTimeout, start);
      const auto gapEnd = Clock::now() + kBetweenSaves;
      while (bench.awaitRebuild(gapEnd, gapEnd)) {
      }
      continue;
    }
    const auto saveStart = Clock::now();
    if (auto saved = save(run.style, run.file, text); !saved) return Error{saved.error()};
    auto sample = bench.awaitRebuild(saveStart + run.saveTimeout, saveStart);
    if (!sample) {
      ++result.timeouts;
      noteFirst(i, "no rebuild within " + std::to_string(run.saveTimeout.count()) + " ms");
    } else {
      if (!bench.scene.shaders().history().back().ok) {
        ++result.failedBuilds;
        noteFirst(i, bench.lastBuildProblem());
      }
      result.samples.push_back(*sample);
    }
    // The gap before the next save; a rebuild in it means the save was split.
    const auto gapEnd = Clock::now() + kBetweenSaves;
    while (bench.awaitRebuild(gapEnd, gapEnd)) {
      ++result.extraRebuilds;
      noteFirst(i, "rebuilt twice (" +
                       (bench.scene.shaders().history().back().ok ? std::string("built") : bench.lastBuildProblem()) +
                       ")");
    }
  }
  return result;
}

}  // namespace ps::bench
