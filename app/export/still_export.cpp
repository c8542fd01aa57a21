#include "export/still_export.h"

#include <algorithm>
#include <cctype>

#include "export/output_names.h"

namespace ps::exporting {

namespace fs = std::filesystem;

namespace {

bool isExr(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext == ".exr";
}

// Writes under the wanted name, or with overwrite off under the next free
// counter name; a name taken between the check and the rename is retried
// with the next one, so two exports at once both land.
Result<fs::path> writeNamed(const ps::Image& image, const StillRequest& request, io::WriteOptions write) {
  write.overwrite = request.overwrite;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const fs::path name = request.overwrite ? request.out : nextFreeName(request.out);
    Status written = io::writeImage(name, image, write);
    if (written) return name;
    if (request.overwrite || !io::existsError(written)) return fail(written.error());
  }
  return fail("cannot write " + request.out.string() + ": every counter name is being taken");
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

void prepareAlpha(ps::Image& image, const fs::path& file) {
  if (!isExr(file)) unpremultiply(image);
}

io::Metadata metadataFor(const SceneRecord& record) {
  return {{kSceneRecordKey, toJson(record)}, {"Software", record.program}};
}

Result<fs::path> writeExport(ps::Image image, const StillRequest& request, const SceneRecord& record) {
  prepareAlpha(image, request.out);
  io::WriteOptions write = request.write;
  for (auto& entry : metadataFor(record)) write.metadata.push_back(std::move(entry));
  return writeNamed(image, request, std::move(write));
}

Result<fs::path> exportStill(const render::FrameInputs& in, const render::UniformHook& userUniforms,
                             const StillRequest& request, SceneRecord record) {
  auto image = render::renderStill(in, request.settings, userUniforms);
  if (!image) return fail("cannot export " + request.out.string() + ": " + image.error());
  record.width = request.settings.width;
  record.height = request.settings.height;
  record.samples = request.settings.samples;
  record.supersample = request.settings.supersample;
  record.transparent = request.settings.transparent;
  return writeExport(std::move(*image), request, record);
}

}  // namespace ps::exporting
