#pragma once
// Writing one exported image, already drawn: alpha as the format expects
// it, the scene record in its metadata, an atomic write under the name
// asked for or the next free counter name. The export entry point
// (export_entry.h) and each frame of a sequence write through here.
#include <filesystem>

#include "base/output_spec.h"
#include "base/result.h"
#include "export/scene_record.h"
#include "io/image_io.h"

namespace ps::exporting {

// Divides colour by alpha where 0 < alpha < 1: straight alpha, what PNG,
// TIFF and raw RGBA streams mean by RGBA.
void unpremultiply(ps::Image& image);

// Turns premultiplied colour into what the file format expects: straight
// alpha for PNG, TIFF and the rest, premultiplied for EXR (its convention).
// Opaque images are left alone.
void prepareAlpha(ps::Image& image, ImageFormat format);

// The metadata entries for a record in an image in imageDir: kSceneRecordKey
// with its JSON, its paths stored at record.output.record's level
// (record_paths.h), and "Software" with the program's version; only the
// latter at RecordLevel::None.
io::Metadata metadataFor(const SceneRecord& record, const std::filesystem::path& imageDir);

// The output spec's depth and JPEG quality as io's write options.
io::WriteOptions writeOptionsFor(const OutputSpec& output);

// Writes `image` (premultiplied, as drawn) in record.output's format and
// encoding with the record in its metadata. overwrite false never replaces
// a file: the name gets the next free counter (output_names.h). Returns the
// path actually written.
Result<std::filesystem::path> writeExport(ps::Image image, const std::filesystem::path& out, bool overwrite,
                                          const SceneRecord& record);

}  // namespace ps::exporting
