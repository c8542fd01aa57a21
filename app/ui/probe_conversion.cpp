#include "ui/probe_conversion.h"

#include <chrono>
#include <string>
#include <system_error>

#include "io/probe_convert.h"

namespace ps::ui {

namespace fs = std::filesystem;

fs::path mirrorBallNameFor(const fs::path& equirect) {
  const std::string ext = equirect.extension().string();
  const bool floats = ext == ".exr" || ext == ".EXR" || ext == ".hdr" || ext == ".HDR";
  const std::string suffix = floats ? ".exr" : ".png";
  const fs::path dir = equirect.parent_path();
  const std::string stem = equirect.stem().string() + "_ball";
  std::error_code ec;
  fs::path name = dir / (stem + suffix);
  for (int n = 2; fs::exists(name, ec); ++n) name = dir / (stem + "-" + std::to_string(n) + suffix);
  return name;
}

ProbeConversion::~ProbeConversion() {
  if (job_.valid()) job_.wait();
}

Status ProbeConversion::start(const fs::path& equirect, std::function<void()> done) {
  if (running()) return fail("a probe conversion is running already");
  const fs::path out = mirrorBallNameFor(equirect);
  job_ = std::async(std::launch::async, [equirect, out, done = std::move(done)]() -> Result<fs::path> {
    // The `probe` command's defaults: 512 pixels across, no exposure change.
    Result<fs::path> result = out;
    if (auto converted = io::convertProbeFile(equirect, out, io::ProbeSettings{}); !converted)
      result = fail(converted.error());
    if (done) done();
    return result;
  });
  return {};
}

std::optional<Result<fs::path>> ProbeConversion::takeFinished() {
  if (!job_.valid() || job_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return std::nullopt;
  return job_.get();
}

}  // namespace ps::ui
