#pragma once
// The Textures section's "Make a mirror-ball probe": an equirectangular
// image (what HDR sites publish) turned into the mirror-ball probe that
// lightprobe.frag reads, as the `probe` command does (io/probe_convert.h),
// on a worker thread: a 4096x2048 HDR takes seconds on two cores, and the
// window keeps drawing meanwhile. The new file goes next to the source and
// never over an existing one.
#include <filesystem>
#include <functional>
#include <future>
#include <optional>

#include "base/result.h"

namespace ps::ui {

// `stem_ball.exr` for a float source (.exr, .hdr), else `stem_ball.png`,
// in the source's folder; `stem_ball-2.png` and so on when that is taken.
std::filesystem::path mirrorBallNameFor(const std::filesystem::path& equirect);

class ProbeConversion {
 public:
  ProbeConversion() = default;
  ProbeConversion(const ProbeConversion&) = delete;
  ProbeConversion& operator=(const ProbeConversion&) = delete;
  // Waits for a conversion still running: its thread reads and writes files.
  ~ProbeConversion();

  // Starts one; fails in words while another runs. `done` runs on the
  // worker when it finishes (the window's wake-up, so the frame loop comes
  // round to takeFinished).
  Status start(const std::filesystem::path& equirect, std::function<void()> done = {});
  bool running() const { return job_.valid(); }
  // The file written, or why not, once the worker is done; nullopt before.
  std::optional<Result<std::filesystem::path>> takeFinished();

 private:
  std::future<Result<std::filesystem::path>> job_;
};

}  // namespace ps::ui
