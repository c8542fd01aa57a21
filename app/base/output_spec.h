#pragma once
// How a picture is made into pixels and written: its size, multisampling,
// supersampling, background, and the file's format and encoding. Plain
// values, like SceneState (scene_state.h); the export entry point
// (export/export_entry.h) fills in the format from the file name through
// io::formatForPath, the one place that reads extensions.
namespace ps {

// The formats the program writes; io/image_format.h says which extension
// names which, and what each keeps.
enum class ImageFormat { Png, Jpeg, Exr, Tiff, Hdr };

// How much of the scene record (export/scene_record.h) an image carries:
// every path as it is on this machine, the paths relative to the image (or
// to the home folder, as ~), or no record at all.
enum class RecordLevel { Full, Relative, None };

struct OutputSpec {
  int width = 0;
  int height = 0;
  int samples = 4;           // multisampling of each drawn target (0 or 1: none)
  int supersample = 1;       // 1, 2 or 4: drawn this many times larger along each axis, filtered down
  bool transparent = false;  // clear to alpha 0 instead of opaque black
  ImageFormat format = ImageFormat::Png;
  int bits = 0;              // bits per channel; 0: the format's default (io::WriteOptions)
  int jpegQuality = 95;      // 1..100
  RecordLevel record = RecordLevel::Relative;  // what the image's metadata tells of the files
};

}  // namespace ps
