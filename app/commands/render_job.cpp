#include "commands/render_job.h"

#include "commands/scene_files.h"
#include "export/scene_record.h"
#include "io/image_io.h"

namespace ps::commands {

Result<RenderJob> jobFromOptions(const cli::RenderOptions& options) {
  auto files = resolveSceneFiles(options.files);
  if (!files) return fail(files.error());
  RenderJob job;
  job.files = *files;
  job.overrides = options.uniforms;
  job.scene = cli::sceneOf(options);
  job.output = cli::outputOf(options);
  return job;
}

namespace {

Result<exporting::SceneRecord> readRecord(const std::string& image) {
  auto metadata = io::readImageMetadata(image);
  if (!metadata) return fail(metadata.error());
  const auto found = metadata->find(exporting::kSceneRecordKey);
  if (found == metadata->end())
    return fail(image + " holds no ProgrammableShading scene record (was it exported by this program, "
                        "in a format that keeps metadata: PNG, EXR or TIFF?)");
  auto record = exporting::sceneRecordFromJson(found->second);
  if (!record) return fail(image + ": " + record.error());
  return record;
}

}  // namespace

Result<RenderJob> jobFromImage(const cli::RenderOptions& options) {
  const std::string& image = options.fromImage;
  auto record = readRecord(image);
  if (!record) return fail(record.error());
  RenderJob job;
  std::string missing;
  auto file = [&](const char* role, std::filesystem::path& out) {
    const exporting::FileRecord* f = record->find(role);
    if (f == nullptr) {
      missing += std::string(missing.empty() ? "" : "\n") + image + ": the record names no " + role;
      return;
    }
    std::error_code ec;
    if (!std::filesystem::exists(f->path, ec))
      missing += std::string(missing.empty() ? "" : "\n") + "the " + role + " " + f->path + " is gone";
    out = f->path;
  };
  file("vertex shader", job.files.vertex);
  file("fragment shader", job.files.fragment);
  file("light probe", job.files.lightProbe);
  file("normal map", job.files.normalMap);
  if (!missing.empty()) return fail(missing);
  for (const auto& changed : exporting::changedSources(*record)) job.warnings.push_back(changed);

  job.scene = record->scene;
  job.output = record->output;
  job.output.bits = options.bits;
  job.output.jpegQuality = options.quality;
  job.uniforms = std::move(record->uniforms);
  job.uniformsWhere = image + " (metadata)";
  return job;
}

}  // namespace ps::commands
