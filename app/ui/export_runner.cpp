#include "ui/export_runner.h"

#include <string>
#include <system_error>

#include "cli/options.h"
#include "io/image_format.h"
#include "render/window_frame.h"

namespace ps::ui {

namespace fs = std::filesystem;

namespace {

exporting::ExportSource sourceOf(const ExportScene& scene) {
  return {scene.session, scene.uniforms, scene.params, cli::versionString(), scene.objects};
}

std::string absoluteText(const fs::path& file) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  return (ec ? file : absolute).string();
}

// The entry point's line, with the file absolute: the IDE's working
// directory is not one the user sees.
ExportOutcome outcomeOf(Result<exporting::Written> written) {
  if (!written) return {written.error(), true};
  written->file = absoluteText(written->file);
  return {exporting::writtenLine(*written), false};
}

// The panel's request for a still of `size`; the format is asked of the
// one format function only to pick the widgets' depth for it.
Result<exporting::StillRequest> stillRequest(const ExportScene& scene, const ExportSettings& settings, PixelSize size) {
  auto format = io::formatForPath(settings.file);
  if (!format) return fail("cannot export: " + format.error());
  return exporting::StillRequest{settings.file, sceneStateOf(scene),
                                 outputSpecFor(settings, *format, size, scene.samples), settings.overwrite};
}

}  // namespace

SceneState sceneStateOf(const ExportScene& scene) {
  SceneState state;
  render::storeCamera(state, scene.camera);
  state.mesh = scene.mesh;
  state.planeQuads = scene.session.planeQuads();
  state.time = scene.params.time;
  return state;
}

ExportOutcome exportSceneStill(const ExportScene& scene, const ExportSettings& settings, PixelSize viewport) {
  auto request = stillRequest(scene, settings, exportSize(settings, viewport));
  if (!request) return {request.error(), true};
  return outcomeOf(exporting::exportStill(sourceOf(scene), *request));
}

ExportOutcome exportWindow(const ExportScene& scene, const ExportSettings& settings, unsigned framebuffer,
                           PixelSize window) {
  auto request = stillRequest(scene, settings, window);
  if (!request) return {request.error(), true};
  auto image = render::readWindowPixels(framebuffer, window.width, window.height);
  if (!image) return {"cannot export the window: " + image.error(), true};
  return outcomeOf(exporting::exportPixels(std::move(*image), sourceOf(scene), *request));
}

Result<fs::path> exportScreenshot(const ExportScene& scene, PixelSize framebuffer) {
  exporting::StillRequest request{"screenshot.jpg", sceneStateOf(scene), {}, true};
  request.output.width = std::max(1, framebuffer.width);
  request.output.height = std::max(1, framebuffer.height);
  request.output.samples = scene.samples;
  auto written = exporting::exportStill(sourceOf(scene), request);
  if (!written) return fail(written.error());
  return written->file;
}

Status SequenceRunner::start(const ExportScene& scene, const ExportSettings& settings, PixelSize viewport) {
  if (running()) return fail("a sequence is already being exported");
  auto format = io::formatForPath(settings.pattern);
  if (!format) return fail("cannot export the sequence: " + format.error());
  exporting::SequenceRequest request;
  request.settings.out = settings.pattern;
  request.settings.frames = sequenceFrames(settings);
  request.settings.fps = settings.fps;
  request.scene = sceneStateOf(scene);
  request.scene.time = float(settings.startTime);
  request.output = outputSpecFor(settings, *format, exportSize(settings, viewport), scene.samples);
  // With UI is for stills; a sequence is always the scene alone.
  request.output.transparent = settings.transparent && io::keepsAlpha(*format);
  auto started = exporting::SceneSequence::start(sourceOf(scene), request);
  if (!started) return fail("cannot export the sequence: " + started.error());
  export_ = std::move(*started);
  return {};
}

std::optional<ExportOutcome> SequenceRunner::step(std::chrono::milliseconds budget) {
  if (!export_) return std::nullopt;
  const auto until = std::chrono::steady_clock::now() + budget;
  bool more = true;
  do {
    more = export_->step();
  } while (more && std::chrono::steady_clock::now() < until);
  if (more) return std::nullopt;
  return finish();
}

void SequenceRunner::cancel() {
  if (export_) export_->cancel();
}

std::optional<exporting::SequenceProgress> SequenceRunner::progress() const {
  if (!export_) return std::nullopt;
  return export_->progress();
}

ExportOutcome SequenceRunner::finish() {
  auto written = export_->finish();
  const exporting::SequenceProgress p = export_->progress();
  const bool cancelled = export_->cancelled();
  const std::string frames = std::to_string(p.written) + " of " + std::to_string(p.total) + " frames";
  ExportOutcome outcome;
  if (!written)
    outcome = {"the sequence stopped after " + frames + ": " + written.error(), true};
  else if (cancelled)
    outcome = {"cancelled: " + frames + " written to " + absoluteText(written->file), false};
  else
    outcome = outcomeOf(std::move(written));
  export_.reset();
  return outcome;
}

}  // namespace ps::ui
