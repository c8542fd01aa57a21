#include "export/export_entry.h"

#include <system_error>

#include "export/output_names.h"
#include "export/still_export.h"
#include "io/image_format.h"
#include "render/camera.h"
#include "render/still_render.h"

namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

// The output as it will be written: the format the name asks for, and a
// transparent background only where that format keeps alpha.
Result<OutputSpec> outputFor(const std::string& out, OutputSpec output) {
  auto format = io::formatForPath(out);
  if (!format) return fail("cannot export " + out + ": " + format.error());
  output.format = *format;
  output.transparent = output.transparent && io::keepsAlpha(*format);
  return output;
}

// A file in a folder that is not there yet makes the folder: a new folder
// for the output is the usual case. The folder made (empty when it was
// there), or why it could not be.
Result<fs::path> makeFolderFor(const fs::path& file) {
  const fs::path dir = file.parent_path();
  std::error_code ec;
  if (dir.empty() || fs::is_directory(dir, ec)) return fs::path();
  if (fs::exists(dir, ec)) return fail("cannot write " + file.string() + ": " + dir.string() + " is not a directory");
  if (!fs::create_directories(dir, ec))
    return fail("cannot make the folder " + dir.string() + " for " + file.string() + ": " + ec.message());
  return dir;
}

// The objects after the first of a scene file (SceneObjects::drawsAfterFirst);
// empty without one. The vector must outlive the draw.
std::vector<render::ObjectDraw> moreObjects(const ExportSource& source, int frame, float time) {
  return source.scene == nullptr ? std::vector<render::ObjectDraw>{} : source.scene->drawsAfterFirst(time, frame);
}

render::FrameInputs inputsFor(const ExportSource& source, const SceneState& scene, const render::OrbitCamera& camera,
                              const render::SceneParams& params, const std::vector<render::ObjectDraw>& more) {
  if (source.scene == nullptr)
    return {source.session.shaders().program(), source.session.mesh(scene.mesh), camera, params,
            source.session.textures()};
  const live::ObjectSession& first = *source.scene->objects().front();
  render::FrameInputs in{source.session.shaders().program(), source.session.mesh(first.mesh), camera, params,
                         source.session.textures()};
  in.model = source.scene->modelAt(0, params.time);
  in.more = more;
  return in;
}

render::SceneParams paramsAt(const ExportSource& source, float time) {
  render::SceneParams params = source.params;
  params.time = time;
  return params;
}

Result<Written> writeStill(ps::Image image, const ExportSource& source, const StillRequest& request,
                           const OutputSpec& output) {
  auto folder = makeFolderFor(request.out);
  if (!folder) return fail(folder.error());
  const SceneRecord record = captureScene(source.session, source.program, request.scene, output, source.scene);
  auto file = writeExport(std::move(image), request.out, request.overwrite, record);
  if (!file) return fail(file.error());
  Written written;
  written.file = *file;
  written.output = output;
  written.madeFolder = *folder;
  return written;
}

std::string sizeText(const OutputSpec& o) { return std::to_string(o.width) + "x" + std::to_string(o.height); }

}  // namespace

std::string writtenLine(const Written& w) {
  const OutputSpec& o = w.output;
  std::string what = sizeText(o) + ", ";
  what += w.stream ? "raw 8-bit RGBA" : io::encodingText(o.format, o.bits, o.jpegQuality);
  if (o.supersample > 1) what += ", " + std::to_string(o.supersample) + "x supersampled";
  if (o.transparent) what += ", transparent";
  std::string line = "wrote ";
  if (w.stream)
    line += std::to_string(w.frames) + " frame" + (w.frames == 1 ? "" : "s") + " to the output stream";
  else if (w.frames > 0)
    line += std::to_string(w.frames) + " frame" + (w.frames == 1 ? "" : "s") + " to " + w.file.string();
  else
    line += w.file.string();
  line += " (" + what + ")";
  if (!w.madeFolder.empty()) line += "; made the folder " + w.madeFolder.string();
  return line;
}

Result<Written> exportStill(const ExportSource& source, const StillRequest& request) {
  auto output = outputFor(request.out.string(), request.output);
  if (!output) return fail(output.error());
  const render::OrbitCamera camera = render::cameraOf(request.scene);
  const render::SceneParams params = paramsAt(source, request.scene.time);
  const auto more = moreObjects(source, 0, params.time);
  auto image = render::renderStill(inputsFor(source, request.scene, camera, params, more), *output, source.uniforms);
  if (!image) return fail("cannot export " + request.out.string() + ": " + image.error());
  return writeStill(std::move(*image), source, request, *output);
}

Result<Written> exportPixels(ps::Image image, const ExportSource& source, const StillRequest& request) {
  auto output = outputFor(request.out.string(), request.output);
  if (!output) return fail(output.error());
  output->width = image.width;
  output->height = image.height;
  output->supersample = 1;
  output->transparent = false;
  return writeStill(std::move(image), source, request, *output);
}

SceneSequence::SceneSequence(const ExportSource& source, std::unique_ptr<SequenceExport> exporter, Written written)
    : source_(source), export_(std::move(exporter)), written_(std::move(written)) {}

Result<std::unique_ptr<SceneSequence>> SceneSequence::start(const ExportSource& source,
                                                            const SequenceRequest& request, std::ostream* stream) {
  const std::string& out = request.settings.out;
  const bool toStream = out == "-";
  OutputSpec output = request.output;
  if (!toStream) {
    auto chosen = outputFor(out, output);
    if (!chosen) return fail(chosen.error());
    output = *chosen;
  }
  auto exporter =
      SequenceExport::start(request.settings,
                            captureScene(source.session, source.program, request.scene, output, source.scene),
                            stream);
  if (!exporter) return fail(exporter.error());
  Written written;
  written.file = out;
  written.output = output;
  written.stream = toStream;
  if (!toStream) {
    // start() has read the pattern, so its first frame's name is sound.
    auto folder = makeFolderFor(FramePattern::parse(out)->format(0));
    if (!folder) return fail(folder.error());
    written.madeFolder = *folder;
  }
  return std::unique_ptr<SceneSequence>(new SceneSequence(source, std::move(*exporter), std::move(written)));
}

bool SceneSequence::step() {
  const SceneRecord& record = export_->record();
  const render::OrbitCamera camera = render::cameraOf(record.scene);
  const bool transparent = record.output.transparent;
  return export_->step([&](int index, float time, const render::RenderTarget& target) {
    const render::SceneParams params = paramsAt(source_, time);
    const auto more = moreObjects(source_, index, time);
    render::FrameInputs frame = inputsFor(source_, record.scene, camera, params, more);
    frame.frame = index;  // in a sequence, the contract's `frame` is the frame's index
    if (transparent) frame.clearColor.a = 0.0f;
    render::drawFrame(frame, target, source_.uniforms);
  });
}

Result<Written> SceneSequence::finish() {
  const Status finished = export_->finish();
  if (!finished) return fail(finished.error());
  Written written = written_;
  written.frames = export_->progress().written;
  return written;
}

}  // namespace ps::exporting
