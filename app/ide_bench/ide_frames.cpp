#include "ide_bench/ide_frames.h"

#include <cstdint>
#include <memory>
#include <string>
#include <utility>

#include <imgui.h>

#include "bench/frame_timer.h"
#include "bench/frames_measure.h"
#include "bench/frames_session.h"
#include "bench/reload_stats.h"
#include "commands/uniform_overrides.h"
#include "live/scene_session.h"
#include "platform/offscreen_window.h"
#include "render/scene_renderer.h"
#include "ui/ide_app.h"
#include "ui/imgui_platform.h"

namespace ps::ide_bench {

namespace {

// What the Log holds: as many warnings as bench/ide_overhead.sh's window
// gets from its --set values that name no uniform.
constexpr int kLogMessages = 50;
// Untimed frames before the timed ones: ImGui settles hover from the frame
// before, and image uploads wait for ten at most (ui/ide_app.h).
constexpr int kSettleFrames = 12;
// For the panels alone: frames in a row that drew no scene before timing,
// and the most frames to wait for them.
constexpr int kQuietFrames = 3;
constexpr int kMostSettleFrames = 60;

std::vector<std::string> logMessages(live::SceneSession& scene) {
  cli::UniformOverrides sets;
  for (int i = 1; i <= kLogMessages; ++i) sets.sets.push_back("noSuchUniform" + std::to_string(i) + "=1");
  return commands::applyUniformOverrides(sets, scene).problems;
}

// The settled app: panels drawn, images uploaded, and (for a frame of the
// panels alone) the scene's picture drawn and kept.
Result<std::unique_ptr<ui::IdeApp>> settledApp(platform::OffscreenWindow& window, live::SceneSession& scene,
                                               live::FileWatcher& watcher, const std::vector<std::string>& messages,
                                               cli::ViewportQualityChoice quality, bool panelsAlone) {
  ui::FrameOptions frames;
  frames.redraw = panelsAlone ? ui::RedrawPolicy::OnChange : ui::RedrawPolicy::Always;
  frames.timePlaying = !panelsAlone;  // displacement.vert reads time: playing, it would be redrawn
  frames.viewportQuality = quality;
  frames.buildThread = false;  // nothing is edited
  auto app = std::make_unique<ui::IdeApp>(
      ui::IdeHost{window, std::make_unique<ui::OffscreenImGuiPlatform>(window), false}, scene, watcher,
      cli::WindowOptions{}.samples, std::move(frames));
  for (const std::string& m : messages) app->addWarning(m);
  for (int i = 0; i < kSettleFrames; ++i) app->runFrame();
  // What arrives late (an image, a picture drawn in bands) redraws the
  // scene once more; the panels' frames start when none has for a while.
  for (int quiet = 0, i = 0; panelsAlone && quiet < kQuietFrames; ++i) {
    if (i == kMostSettleFrames) return fail("the headless IDE kept redrawing its scene with nothing changing");
    const std::uint64_t drawn = app->sceneFramesDrawn();
    app->runFrame();
    quiet = app->sceneFramesDrawn() == drawn ? quiet + 1 : 0;
  }
  if (app->sceneSize().first <= 0 || app->sceneSize().second <= 0)
    return fail("the headless IDE drew no scene in its first frames");
  return app;
}

struct Medians {
  double ms = 0, wallMs = 0, cpuMs = 0, submitMs = 0;
};

Medians medians(const std::vector<bench::FrameTime>& times) {
  const auto median = [&times](double bench::FrameTime::*field) {
    std::vector<double> values;
    for (const bench::FrameTime& t : times) values.push_back(t.*field);
    return bench::stats(std::move(values)).p50;
  };
  return {median(&bench::FrameTime::ms), median(&bench::FrameTime::wallMs), median(&bench::FrameTime::cpuMs),
          median(&bench::FrameTime::submitMs)};
}

// What ImGui's backend drew in the latest frame: the panels' GPU work is
// these calls (bench/README.md weighs them).
void countPanelDraws(bench::IdeResult& r) {
  const ImDrawData* d = ImGui::GetDrawData();
  if (d == nullptr || !d->Valid) return;
  r.panelsDrawLists = d->CmdListsCount;
  for (int i = 0; i < d->CmdListsCount; ++i) r.panelsDrawCommands += d->CmdLists[i]->CmdBuffer.Size;
  r.panelsVertices = d->TotalVtxCount;
  r.panelsIndices = d->TotalIdxCount;
}

// ide: the IDE's frames (ours) in turns with the scene alone (floor);
// panels: the panels' frames in turns with the scene alone again.
void putTimes(bench::IdeResult& r, const bench::Interleaved& ide, const bench::Interleaved& panels, bool gpuClock) {
  const Medians ours = medians(ide.ours), alone = medians(ide.floor), panelsOnly = medians(panels.ours);
  r.frames = int(ide.ours.size());
  r.oursMs = ours.wallMs;
  r.sceneOnlyMs = alone.wallMs;
  r.oursCpuMs = ours.cpuMs;
  r.sceneOnlyCpuMs = alone.cpuMs;
  r.panelsOnlyMs = panelsOnly.wallMs;
  r.oursSubmitMs = ours.submitMs;
  r.sceneOnlySubmitMs = alone.submitMs;
  r.panelsOnlySubmitMs = panelsOnly.submitMs;
  r.gpuTimes = gpuClock;
  if (gpuClock) {
    r.oursGpuMs = ours.ms;
    r.sceneOnlyGpuMs = alone.ms;
    r.panelsOnlyGpuMs = panelsOnly.ms;
  }
}

Result<bench::IdeResult> measureOne(platform::EglContext& context, const IdeFramesOptions& options,
                                    cli::ViewportQualityChoice quality) {
  auto scene = bench::loadFrameDraw({"the IDE's scene", "shaders/displacement.vert", "shaders/phong.frag"});
  if (!scene) return fail(scene.error());
  const std::vector<std::string> messages = logMessages(*scene);
  auto window = platform::OffscreenWindow::create(context, options.width, options.height);
  if (!window) return fail(window.error());
  live::FileWatcher watcher(live::WatcherOptions{});
  auto app = settledApp(*window, *scene, watcher, messages, quality, false);
  if (!app) return fail(app.error());
  const auto [sceneWidth, sceneHeight] = (*app)->sceneSize();
  const ui::ViewportQuality viewport = (*app)->viewportQuality();
  auto target = render::RenderTarget::create(
      sceneWidth, sceneHeight, viewport.samples(),
      viewport.floatColour() ? render::TargetColour::Float16 : render::TargetColour::Unorm8);
  if (!target) return fail(target.error());
  const render::OrbitCamera camera;
  render::SceneParams params = render::defaultSceneParams();
  params.time = 1.0f;
  const render::FrameInputs in{scene->shaders().program(), scene->mesh(live::MeshKind::Plane), camera, params,
                               scene->textures()};
  const render::UniformHook hook = [&scene](const gl::Program& p) { scene->shaders().uniforms().apply(p); };
  const auto sceneAlone = [&] { render::drawFrame(in, *target, hook); };

  bench::FrameCount count;
  count.most = options.quick ? 5 : 41;
  count.least = options.quick ? 3 : 5;
  count.budgetMs = options.seconds * 1000.0;
  const bench::FrameTimer timer(bench::clockFor(context.info()));
  const bench::Interleaved ide = bench::interleave(timer, [&app = *app] { app->runFrame(); }, sceneAlone, count);
  // The panels alone in an IDE of their own (one ImGui context at a time),
  // in turns with the scene alone again.
  app->reset();
  auto panels = settledApp(*window, *scene, watcher, messages, quality, true);
  if (!panels) return fail(panels.error());
  const std::uint64_t drawnBefore = (*panels)->sceneFramesDrawn();
  const bench::Interleaved ui = bench::interleave(timer, [&app = *panels] { app->runFrame(); }, sceneAlone, count);
  if ((*panels)->sceneFramesDrawn() != drawnBefore)
    return fail("the headless IDE redrew its scene in frames that should have drawn the panels alone");

  bench::IdeResult r;
  r.viewport = ui::describeViewportQuality(viewport.fast, viewport.fullSamples);
  r.width = options.width;
  r.height = options.height;
  r.sceneWidth = sceneWidth;
  r.sceneHeight = sceneHeight;
  countPanelDraws(r);
  putTimes(r, ide, ui, timer.clock() == bench::FrameClock::GpuTimer);
  return r;
}

}  // namespace

Result<std::vector<bench::IdeResult>> measureIdeFrames(platform::EglContext& context, const IdeFramesOptions& options) {
  const bool software = gl::isSoftwareRenderer(context.info().renderer);
  // The renderer's default first: that is the IDE a user of this machine gets.
  std::vector<cli::ViewportQualityChoice> qualities{cli::ViewportQualityChoice::Auto};
  if (!options.quick)
    qualities.push_back(software ? cli::ViewportQualityChoice::Full : cli::ViewportQualityChoice::Fast);
  std::vector<bench::IdeResult> results;
  for (const auto quality : qualities) {
    auto r = measureOne(context, options, quality);
    if (!r) return fail(r.error());
    results.push_back(std::move(*r));
  }
  return results;
}

bench::IdeMeasure benchFramesIde() {
  return [](platform::EglContext& context, const cli::BenchFramesOptions& frames) {
    IdeFramesOptions options;
    options.quick = frames.quick;
    options.seconds = frames.seconds;
    options.width = frames.ideSize.width;
    options.height = frames.ideSize.height;
    return measureIdeFrames(context, options);
  };
}

}  // namespace ps::ide_bench
