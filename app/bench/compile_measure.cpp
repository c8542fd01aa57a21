#include "bench/compile_measure.h"

#include <chrono>
#include <random>
#include <system_error>

#include "render/camera.h"
#include "render/scene_params.h"
#include "render/scene_renderer.h"
#include "render/window_frame.h"
#include "watch/atomic_write.h"
#include "watch/text_file.h"

namespace ps::bench {

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
  return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// The pairs the program ships (README, "Shaders").
struct Pair {
  const char* vertex;
  const char* fragment;
};
constexpr Pair kPairs[] = {{"default.vert", "phong.frag"},
                           {"displacement.vert", "phong.frag"},
                           {"default.vert", "lightprobe.frag"}};

double drawAndFinish(live::SceneSession& scene, const render::RenderTarget& target) {
  const auto start = Clock::now();
  render::drawFrame({scene.shaders().program(), scene.mesh(live::MeshKind::Plane), render::OrbitCamera{},
                     render::defaultSceneParams(), scene.textures()},
                    target);
  render::finishGpuWork();
  return msSince(start);
}

struct Timed {
  double compileLink = 0, firstFrame = 0;
};

// Writes `text` as the fragment shader, builds it and draws its first frame.
Result<Timed> buildAndDraw(live::SceneSession& scene, const std::string& text, const render::RenderTarget& target) {
  if (auto written = live::writeFileAtomically(scene.files().fragment, text); !written) return Error{written.error()};
  const auto& record = scene.shaders().reload("bench compile");
  if (!record.ok) return fail("does not build: " + scene.shaders().lastOutcome().report());
  return Timed{record.compileLinkMs, drawAndFinish(scene, target)};
}

Result<CompileFigures> measurePair(const CompileRun& run, const Pair& pair, const fs::path& dir,
                                   const render::RenderTarget& target) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return fail("cannot make " + dir.string() + ": " + ec.message());
  live::SceneFiles files = run.shipped;
  files.vertex = dir / pair.vertex;
  files.fragment = dir / pair.fragment;
  const fs::path shippedDir = run.shipped.vertex.parent_path();
  for (const fs::path& name : {fs::path(pair.vertex), fs::path(pair.fragment)}) {
    fs::copy_file(shippedDir / name, dir / name, fs::copy_options::overwrite_existing, ec);
    if (ec) return fail("cannot copy " + (shippedDir / name).string() + ": " + ec.message());
  }
  auto base = live::readTextFile(files.fragment);
  if (!base) return Error{base.error()};
  auto scene = live::SceneSession::load({.files = files, .driverLogs = run.driverLogs}, run.loadImage);
  if (!scene) return Error{scene.error()};
  drawAndFinish(*scene, target);  // the images and the mesh are uploaded before anything is timed

  const std::string label = std::string(pair.vertex) + " + " + pair.fragment;
  std::vector<double> coldCompile, coldFrame, warmCompile, warmFrame, later;
  // A number no earlier run used, so that cold is cold even in a cache
  // directory that outlived its run.
  const auto runId = std::random_device{}();
  for (int i = 0; i < run.samples; ++i) {
    const std::string text = *base + "// bench compile " + std::to_string(runId) + "." + std::to_string(i) + "\n";
    for (bool warm : {false, true}) {
      auto timed = buildAndDraw(*scene, text, target);
      if (!timed) return fail(label + ": " + timed.error());
      (warm ? warmCompile : coldCompile).push_back(timed->compileLink);
      (warm ? warmFrame : coldFrame).push_back(timed->firstFrame);
    }
    later.push_back(drawAndFinish(*scene, target));
  }
  return CompileFigures{label,          run.samples,       stats(coldCompile), stats(coldFrame),
                        stats(warmCompile), stats(warmFrame), stats(later)};
}

}  // namespace

Result<std::vector<CompileFigures>> measureCompiles(const CompileRun& run, const render::RenderTarget& target) {
  std::vector<CompileFigures> out;
  int n = 0;
  for (const Pair& pair : kPairs) {
    auto figures = measurePair(run, pair, run.scratch / ("compile-" + std::to_string(n++)), target);
    if (!figures) return Error{figures.error()};
    out.push_back(std::move(*figures));
  }
  return out;
}

}  // namespace ps::bench
