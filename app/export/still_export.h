#pragma once
// One exported still: rendered offscreen at the size asked for (never cut
// out of the window), given its metadata, and written in the format its
// extension names. The IDE's Export panel and `render --out` both end here.
#include <filesystem>
#include <string>

#include "base/result.h"
#include "export/scene_record.h"
#include "io/image_io.h"
#include "render/still_render.h"

namespace ps::exporting {

struct StillRequest {
  std::filesystem::path out;
  render::StillSettings settings;
  io::WriteOptions write;      // depth, JPEG quality; metadata is added here
  // False: never replace an existing file; the name gets the next free
  // counter (output_names.h) instead.
  bool overwrite = true;
};

// Divides colour by alpha where 0 < alpha < 1: straight alpha, what PNG,
// TIFF and raw RGBA streams mean by RGBA.
void unpremultiply(ps::Image& image);

// Turns premultiplied colour into what the file format expects: straight
// alpha for PNG, TIFF and the rest, premultiplied for EXR (its convention).
// Opaque images are left alone.
void prepareAlpha(ps::Image& image, const std::filesystem::path& file);

// The metadata entries for a record: kSceneRecordKey with its JSON, and
// "Software" with the program's version.
io::Metadata metadataFor(const SceneRecord& record);

// Renders and writes; returns the path actually written (with a counter
// when overwrite is false and the name was taken). `record` describes the
// scene; its size and settings fields are filled in from the request.
Result<std::filesystem::path> exportStill(const render::FrameInputs& in, const render::UniformHook& userUniforms,
                                          const StillRequest& request, SceneRecord record);

// Writes an image that was already rendered (the window with its UI): the
// same naming, alpha and atomic write as exportStill.
Result<std::filesystem::path> writeExport(ps::Image image, const StillRequest& request,
                                          const SceneRecord& record);

}  // namespace ps::exporting
