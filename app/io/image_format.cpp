#include "io/image_format.h"

#include <algorithm>
#include <cctype>

namespace ps::io {

Result<ImageFormat> formatForPath(const std::filesystem::path& file) {
  const std::string given = file.extension().string();
  std::string ext = given;
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext == ".png") return ImageFormat::Png;
  if (ext == ".jpg" || ext == ".jpeg") return ImageFormat::Jpeg;
  if (ext == ".exr") return ImageFormat::Exr;
  if (ext == ".tif" || ext == ".tiff") return ImageFormat::Tiff;
  if (ext == ".hdr") return ImageFormat::Hdr;
  constexpr const char* kKnown = ".png, .jpg, .jpeg, .exr, .tif, .tiff or .hdr";
  if (given.empty() || given == ".")
    return fail("no extension to choose an image format by: end the name in " + std::string(kKnown));
  return fail("unknown image format '" + given + "': use " + kKnown);
}

std::string formatName(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "PNG";
    case ImageFormat::Jpeg: return "JPEG";
    case ImageFormat::Exr: return "OpenEXR";
    case ImageFormat::Tiff: return "TIFF";
    case ImageFormat::Hdr: return "Radiance HDR";
  }
  return "?";
}

bool keepsAlpha(ImageFormat format) {
  return format == ImageFormat::Png || format == ImageFormat::Exr || format == ImageFormat::Tiff;
}

bool holdsFloats(ImageFormat format) { return format == ImageFormat::Exr || format == ImageFormat::Hdr; }

int defaultBits(ImageFormat format) {
  if (format == ImageFormat::Exr) return 16;
  if (format == ImageFormat::Hdr) return 32;
  return 8;
}

std::string encodingText(ImageFormat format, int bits, int jpegQuality) {
  if (format == ImageFormat::Jpeg) return "8-bit JPEG, quality " + std::to_string(jpegQuality);
  const int depth = bits == 0 ? defaultBits(format) : bits;
  std::string kind = std::to_string(depth) + "-bit";
  if (format == ImageFormat::Exr) kind = depth == 16 ? "half-float" : "32-bit float";
  else if (depth == 32) kind = "32-bit float";
  return kind + " " + formatName(format);
}

}  // namespace ps::io
