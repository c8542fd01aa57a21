#include "ui/export_runner.h"

#include <string>
#include <system_error>

#include "cli/options.h"
#include "export/still_export.h"
#include "render/window_frame.h"

namespace ps::ui {

namespace fs = std::filesystem;

namespace {

render::FrameInputs inputsFor(const ExportScene& scene, const render::SceneParams& params) {
  return {scene.session.shaders().program(), scene.session.mesh(scene.mesh), scene.camera, params,
          scene.session.textures()};
}

std::string sizeText(PixelSize size) { return std::to_string(size.width) + "x" + std::to_string(size.height); }

std::string absoluteText(const fs::path& file) {
  std::error_code ec;
  const fs::path absolute = fs::absolute(file, ec);
  return (ec ? file : absolute).string();
}

// A still into a folder that is not there yet makes the folder, as a
// sequence does; the folder made (for the message), or why it could not be.
Result<std::string> makeFolderFor(const fs::path& file) {
  const fs::path dir = file.parent_path();
  std::error_code ec;
  if (dir.empty() || fs::is_directory(dir, ec)) return std::string();
  if (!fs::create_directories(dir, ec))
    return fail("cannot make the folder " + dir.string() + " for " + file.string() + ": " + ec.message());
  return dir.string();
}

ExportOutcome written(const fs::path& file, PixelSize size, int supersample, const std::string& madeFolder) {
  std::string text = "wrote " + absoluteText(file) + ", " + sizeText(size);
  if (supersample > 1) text += " (" + std::to_string(supersample) + "x supersampled)";
  if (!madeFolder.empty()) text += "; made the folder " + madeFolder;
  return {text, false};
}

exporting::StillRequest requestFor(const ExportSettings& settings, ImageFormat format, PixelSize size,
                                   int supersample, bool transparent, int samples) {
  exporting::StillRequest request;
  request.out = settings.file;
  request.settings.width = size.width;
  request.settings.height = size.height;
  request.settings.supersample = supersample;
  request.settings.samples = samples;
  request.settings.transparent = transparent;
  request.write = writeOptionsFor(settings, format);
  request.overwrite = settings.overwrite;
  return request;
}

}  // namespace

exporting::SceneRecord recordScene(const ExportScene& scene) {
  exporting::SceneRecord record = exporting::captureScene(scene.session, cli::versionString());
  exporting::recordCamera(record, scene.camera);
  record.mesh = scene.mesh;
  record.time = scene.params.time;
  record.samples = scene.samples;
  return record;
}

ExportOutcome exportSceneStill(const ExportScene& scene, const ExportSettings& settings, PixelSize viewport) {
  const ImageFormat format = formatOf(settings.file);
  if (format == ImageFormat::Unknown) return {"cannot export: " + describeFormat(format, settings.file), true};
  auto folder = makeFolderFor(settings.file);
  if (!folder) return {folder.error(), true};
  const PixelSize size = exportSize(settings, viewport);
  const auto request = requestFor(settings, format, size, settings.supersample, wantsTransparency(settings, format),
                                  scene.samples);
  auto file = exporting::exportStill(inputsFor(scene, scene.params), scene.uniforms, request, recordScene(scene));
  if (!file) return {file.error(), true};
  return written(*file, size, settings.supersample, *folder);
}

ExportOutcome exportWindow(const ExportScene& scene, const ExportSettings& settings, PixelSize window) {
  const ImageFormat format = formatOf(settings.file);
  if (format == ImageFormat::Unknown) return {"cannot export: " + describeFormat(format, settings.file), true};
  auto folder = makeFolderFor(settings.file);
  if (!folder) return {folder.error(), true};
  auto image = render::readWindowPixels(window.width, window.height);
  if (!image) return {"cannot export the window: " + image.error(), true};
  exporting::SceneRecord record = recordScene(scene);
  record.width = window.width;
  record.height = window.height;
  record.supersample = 1;
  record.transparent = false;
  const auto request = requestFor(settings, format, window, 1, false, scene.samples);
  auto file = exporting::writeExport(std::move(*image), request, record);
  if (!file) return {file.error(), true};
  return written(*file, window, 1, *folder);
}

Result<fs::path> exportScreenshot(const ExportScene& scene, PixelSize framebuffer) {
  exporting::StillRequest request;
  request.out = "screenshot.jpg";
  request.settings.width = std::max(1, framebuffer.width);
  request.settings.height = std::max(1, framebuffer.height);
  request.settings.samples = scene.samples;
  request.overwrite = true;
  return exporting::exportStill(inputsFor(scene, scene.params), scene.uniforms, request, recordScene(scene));
}

Status SequenceRunner::start(const ExportScene& scene, const ExportSettings& settings, PixelSize viewport) {
  if (running()) return fail("a sequence is already being exported");
  const ImageFormat format = formatOf(settings.pattern);
  if (format == ImageFormat::Unknown) return fail("cannot export the sequence: " + describeFormat(format, settings.pattern));
  const PixelSize size = exportSize(settings, viewport);
  exporting::SequenceSettings s;
  s.out = settings.pattern;
  s.frames = sequenceFrames(settings);
  s.fps = settings.fps;
  s.startTime = settings.startTime;
  s.width = size.width;
  s.height = size.height;
  s.samples = scene.samples;
  s.supersample = settings.supersample;
  // With UI is for stills; a sequence is always the scene alone.
  s.transparent = settings.transparent && formatKeepsAlpha(format);
  s.write = writeOptionsFor(settings, format);
  auto started = exporting::SequenceExport::start(s, recordScene(scene));
  if (!started) return fail("cannot export the sequence: " + started.error());
  export_ = std::move(*started);
  return {};
}

std::optional<ExportOutcome> SequenceRunner::step(const ExportScene& scene, std::chrono::milliseconds budget) {
  if (!export_) return std::nullopt;
  const bool transparent = export_->settings().transparent;
  auto draw = [&scene, transparent](int index, float time, const render::RenderTarget& target) {
    render::SceneParams params = scene.params;
    params.time = time;
    render::FrameInputs in = inputsFor(scene, params);
    in.frame = index;
    if (transparent) in.clearColor.a = 0.0f;
    render::drawFrame(in, target, scene.uniforms);
  };
  const auto until = std::chrono::steady_clock::now() + budget;
  bool more = true;
  do {
    more = export_->step(draw);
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
  const Status finished = export_->finish();
  const exporting::SequenceProgress p = export_->progress();
  const exporting::SequenceSettings& s = export_->settings();
  const bool cancelled = export_->cancelled();
  const std::string frames = std::to_string(p.written) + " of " + std::to_string(p.total) + " frames";
  const std::string where = absoluteText(s.out);
  ExportOutcome outcome;
  if (!finished)
    outcome = {"the sequence stopped after " + frames + ": " + finished.error(), true};
  else if (cancelled)
    outcome = {"cancelled: " + frames + " written to " + where, false};
  else
    outcome = {"wrote " + std::to_string(p.written) + " frames, " + sizeText({s.width, s.height}) + ", to " + where,
               false};
  export_.reset();
  return outcome;
}

}  // namespace ps::ui
