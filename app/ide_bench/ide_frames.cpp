#include "ide_bench/ide_frames.h"

#include <string>
#include <utility>

#include "bench/frame_timer.h"
#include "bench/frames_measure.h"
#include "bench/plain_texture.h"
#include "cli/data_paths.h"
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
// Untimed frames before the timed ones: docking places the panels in the
// second, and image uploads wait for ten (ui/ide_app.h).
constexpr int kSettleFrames = 12;

Result<live::SceneSession> loadScene() {
  const cli::SceneFiles names;
  live::SceneFiles files;
  for (auto [name, out] : {std::pair{std::string("shaders/displacement.vert"), &files.vertex},
                           std::pair{std::string("shaders/phong.frag"), &files.fragment},
                           std::pair{names.lightProbe, &files.lightProbe},
                           std::pair{names.normalMap, &files.normalMap}}) {
    auto found = cli::resolveDataPath(name, cli::defaultDataDirs());
    if (!found) return fail(found.error());
    *out = *found;
  }
  // The benchmarks' plain texture in place of the shipped images, as the
  // scene frames sample it (bench/plain_texture.h).
  auto scene = live::SceneSession::load({files, 256}, bench::plainTexture);
  if (!scene) return fail(scene.error());
  if (!scene->shaders().history().back().ok)
    return fail("the IDE's scene does not build:\n" + scene->shaders().lastOutcome().report());
  scene->finishTextures();
  return scene;
}

std::vector<std::string> logMessages(live::SceneSession& scene) {
  cli::UniformOverrides sets;
  for (int i = 1; i <= kLogMessages; ++i) sets.sets.push_back("noSuchUniform" + std::to_string(i) + "=1");
  return commands::applyUniformOverrides(sets, scene).problems;
}

Result<bench::IdeResult> measureOne(platform::EglContext& context, const IdeFramesOptions& options,
                                    cli::ViewportQualityChoice quality) {
  auto scene = loadScene();
  if (!scene) return fail(scene.error());
  const std::vector<std::string> messages = logMessages(*scene);
  auto window = platform::OffscreenWindow::create(context, options.width, options.height);
  if (!window) return fail(window.error());
  live::FileWatcher watcher(live::WatcherOptions{});
  ui::FrameOptions frames;
  frames.redraw = ui::RedrawPolicy::Always;
  frames.viewportQuality = quality;
  frames.buildThread = false;  // nothing is edited
  ui::IdeApp app({*window, std::make_unique<ui::OffscreenImGuiPlatform>(*window), false}, *scene, watcher,
                 cli::WindowOptions{}.samples, std::move(frames));
  for (const std::string& m : messages) app.addWarning(m);
  for (int i = 0; i < kSettleFrames; ++i) app.runFrame();
  const auto [sceneWidth, sceneHeight] = app.sceneSize();
  if (sceneWidth <= 0 || sceneHeight <= 0) return fail("the headless IDE drew no scene in its first frames");

  const ui::ViewportQuality& viewport = app.viewportQuality();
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
  const auto ideFrame = [&] { app.runFrame(); };

  bench::FrameCount count;
  count.most = options.quick ? 5 : 41;
  count.least = options.quick ? 3 : 5;
  count.budgetMs = options.seconds * 1000.0;
  const bench::FrameTimer timer(bench::FrameClock::WallFinish);
  bench::SceneResult times;
  bench::summarise(bench::interleave(timer, ideFrame, sceneAlone, count), times);

  bench::IdeResult r;
  r.viewport = ui::describeViewportQuality(viewport.fast, viewport.fullSamples);
  r.width = options.width;
  r.height = options.height;
  r.sceneWidth = sceneWidth;
  r.sceneHeight = sceneHeight;
  r.frames = times.frames;
  r.oursMs = times.oursMs;
  r.sceneOnlyMs = times.floorMs;
  r.oursCpuMs = times.oursCpuMs;
  r.sceneOnlyCpuMs = times.floorCpuMs;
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
    return measureIdeFrames(context, options);
  };
}

}  // namespace ps::ide_bench
