#include "export/still_export.h"

#include <cstdlib>

#include "export/output_names.h"
#include "export/record_paths.h"

namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

// Writes under the wanted name, or with overwrite off under the next free
// counter name; a name taken between the check and the rename is retried
// with the next one, so two exports at once both land.
Result<fs::path> writeNamed(const ps::Image& image, const fs::path& out, bool overwrite, io::WriteOptions write) {
  write.overwrite = overwrite;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path name = overwrite ? out : nextFreeName(out);
    Status written = io::writeImage(name, image, write);
    if (written) return name;
    if (overwrite || !io::existsError(written)) return fail(written.error());
  }
  return fail("cannot write " + out.string() + ": every counter name is being taken");
}

}  // namespace

void unpremultiply(ps::Image& image) {
  if (image.channels != 4) return;
  for (std::size_t p = 0; p < image.pixels.size(); p += 4) {
    const float a = image.pixels[p + 3];
    // Fully transparent pixels have no colour to recover.
    if (a <= 0.0f || a >= 1.0f) continue;
    for (int c = 0; c < 3; ++c) image.pixels[p + c] /= a;
  }
}

void prepareAlpha(ps::Image& image, ImageFormat format) {
  if (format != ImageFormat::Exr) unpremultiply(image);
}

io::Metadata metadataFor(const SceneRecord& record, const fs::path& imageDir) {
  const RecordLevel level = record.output.record;
  if (level == RecordLevel::None) return {{"Software", record.program}};
  const char* home = std::getenv("HOME");
  std::error_code ec;
  const fs::path dir = fs::absolute(imageDir, ec).lexically_normal();
  const SceneRecord stored = recordForImage(record, dir, level, home != nullptr ? fs::path(home) : fs::path());
  return {{kSceneRecordKey, toJson(stored)}, {"Software", record.program}};
}

io::WriteOptions writeOptionsFor(const OutputSpec& output) {
  io::WriteOptions write;
  write.bitsPerChannel = output.bits;
  write.jpegQuality = output.jpegQuality;
  return write;
}

Result<fs::path> writeExport(ps::Image image, const fs::path& out, bool overwrite, const SceneRecord& record) {
  prepareAlpha(image, record.output.format);
  io::WriteOptions write = writeOptionsFor(record.output);
  for (auto& entry : metadataFor(record, out.parent_path())) write.metadata.push_back(std::move(entry));
  return writeNamed(image, out, overwrite, std::move(write));
}

}  // namespace ps::exporting
