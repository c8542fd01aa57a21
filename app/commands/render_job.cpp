#include "commands/render_job.h"

#include <cstdlib>

#include "cli/data_paths.h"
#include "commands/scene_files.h"
#include "export/record_paths.h"
#include "export/scene_record.h"
#include "shader/glsl_sniff.h"
#include "watch/text_file.h"
#include "io/image_io.h"

namespace ps::commands {

Result<RenderJob> jobFromOptions(const cli::RenderOptions& options) {
  auto streams = std::make_shared<StreamCopies>(StreamCopies::temporary());
  auto files = resolveSceneFiles(options.files, *streams);
  if (!files) return fail(files.error());
  RenderJob job;
  job.files = *files;
  job.streams = std::move(streams);
  job.overrides = options.uniforms;
  job.scene = cli::sceneOf(options);
  job.output = cli::outputOf(options);
  if (!options.scene.empty()) {
    auto found = cli::resolveDataPath(options.scene, cli::defaultDataDirs());
    if (!found) return fail(found.error());
    job.sceneFile = *found;
  }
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

namespace {

std::filesystem::path homeFolder() {
  const char* home = std::getenv("HOME");
  return home != nullptr ? std::filesystem::path(home) : std::filesystem::path();
}

std::filesystem::path absoluteFolderOf(const std::string& image) {
  std::error_code ec;
  return std::filesystem::absolute(image, ec).parent_path().lexically_normal();
}

// The shader reader for a record's files: inside the allowed folders (or
// anywhere with --allow-outside-paths), text, and GLSL by its look. Its
// messages name the file and never quote it.
live::FileReader recordShaderReader(std::filesystem::path imageDir, std::filesystem::path currentDir, bool allowOutside) {
  return [imageDir, currentDir, allowOutside](const std::filesystem::path& file) -> Result<std::string> {
    if (!allowOutside && !exporting::isWithin(file, imageDir) && !exporting::isWithin(file, currentDir))
      return fail(file.string() + " is outside the image's folder and the current folder; not read (the record "
                                  "is the image maker's choice: --allow-outside-paths reads it)");
    auto text = live::readTextFileAs(file, "GLSL text");
    if (!text) return text;
    if (!live::looksLikeGlsl(*text)) return fail(file.string() + " does not look like GLSL source; not compiled");
    return text;
  };
}

}  // namespace

namespace {

// Each recorded object's values and the images in its texture slots.
void recordedObjects(const exporting::SceneRecord& record, std::vector<live::RecordedObject>& out) {
  for (const exporting::ObjectRecord& o : record.objects) out.push_back({o.name, o.uniforms, {}});
  for (const exporting::FileRecord& f : record.files) {
    const auto role = exporting::objectRoleOf(f.role);
    if (!role || role->first >= out.size()) continue;
    if (const auto uniform = exporting::textureUniformOf(role->second); !uniform.empty())
      out[role->first].textures.push_back({uniform, f.path, {}});
  }
}

}  // namespace

Result<RenderJob> jobFromImage(const cli::RenderOptions& options) {
  const std::string& image = options.fromImage;
  auto record = readRecord(image);
  if (!record) return fail(record.error());
  const std::filesystem::path imageDir = absoluteFolderOf(image);
  std::error_code ec;
  const std::filesystem::path currentDir = std::filesystem::current_path(ec);
  const std::filesystem::path home = homeFolder();
  RenderJob job;
  std::string missing, outside;
  const auto add = [](std::string& list, const std::string& line) { list += (list.empty() ? "" : "\n") + line; };
  // Every recorded file, found and checked before anything is read: the
  // record's own paths become the ones found, for the hash check after.
  for (exporting::FileRecord& f : record->files) {
    const exporting::FoundFile found = exporting::findRecordedFile(f.path, imageDir, currentDir, home);
    if (found.path.empty()) {
      add(missing, "the " + f.role + " " + f.path + " is gone");
      continue;
    }
    if (found.outside && !options.allowOutsidePaths) add(outside, "  " + f.role + " " + found.path.string());
    job.notes.push_back(f.role + " " + found.path.string() + " (" + found.how + ")");
    f.path = found.path.string();
  }
  if (const exporting::FileRecord* scene = record->find("scene"); scene != nullptr) {
    // The images the scene file names come from it; where it names none,
    // the program's defaults were drawn, and are again.
    job.sceneFile = scene->path;
    const cli::SceneFiles defaults;
    if (auto probe = cli::resolveDataPath(defaults.lightProbe, cli::defaultDataDirs())) job.files.lightProbe = *probe;
    if (auto map = cli::resolveDataPath(defaults.normalMap, cli::defaultDataDirs())) job.files.normalMap = *map;
    recordedObjects(*record, job.recorded);
  }
  auto file = [&](const char* role, std::filesystem::path& out) {
    if (!job.sceneFile.empty()) return;  // each object's files are the scene file's
    const exporting::FileRecord* f = record->find(role);
    if (f == nullptr) add(missing, image + ": the record names no " + role);
    else out = f->path;
  };
  file("vertex shader", job.files.vertex);
  file("fragment shader", job.files.fragment);
  file("light probe", job.files.lightProbe);
  file("normal map", job.files.normalMap);
  if (record->scene.mesh == MeshKind::Obj && job.sceneFile.empty()) file("mesh", job.files.mesh);
  for (const exporting::FileRecord& f : record->files)
    if (const auto uniform = exporting::textureUniformOf(f.role); !uniform.empty())
      job.textures.push_back({uniform, f.path, {}});  // changedSources already says when it changed
  if (!missing.empty()) return fail(missing);
  if (!outside.empty())
    return fail(image + " names files outside its own folder and the current folder; none was read:\n" + outside +
                "\nA record is the image maker's choice. If you trust it, run again with --allow-outside-paths.");
  for (const auto& changed : exporting::changedSources(*record)) job.warnings.push_back(changed);

  job.scene = record->scene;
  job.output = record->output;
  job.output.bits = options.bits;
  job.output.jpegQuality = options.quality;
  job.output.record = options.record;
  job.uniforms = std::move(record->uniforms);
  job.uniformsWhere = image + " (metadata)";
  job.shaderReader = recordShaderReader(imageDir, currentDir, options.allowOutsidePaths);
  job.untrustedSources = true;
  job.textureDefaults = false;
  return job;
}

}  // namespace ps::commands
