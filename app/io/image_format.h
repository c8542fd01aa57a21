#pragma once
// The one place that reads a file name's extension to choose its image
// format. Writing (image_io.cpp), metadata packing, the export entry point
// and the Export tab all ask here, so they cannot disagree about a name.
#include <filesystem>
#include <string>

#include "base/output_spec.h"
#include "base/result.h"

namespace ps::io {

// From the extension, in any case: .png, .jpg/.jpeg, .exr, .tif/.tiff, .hdr.
// Anything else, or no extension, fails in words that name the extension
// and list the ones that work.
Result<ImageFormat> formatForPath(const std::filesystem::path& file);

// "PNG", "JPEG", "OpenEXR", "TIFF", "Radiance HDR".
std::string formatName(ImageFormat format);
// PNG, EXR and TIFF keep an alpha channel, so a transparent background.
bool keepsAlpha(ImageFormat format);
// EXR and HDR hold linear floats, not display values.
bool holdsFloats(ImageFormat format);
// The depth a bits-per-channel of 0 means: 16 (half) for EXR, 32 for HDR, else 8.
int defaultBits(ImageFormat format);
// The encoding in words: "8-bit PNG", "half-float OpenEXR", "32-bit float
// TIFF", "8-bit JPEG, quality 95". bits 0 is the format's default.
std::string encodingText(ImageFormat format, int bits, int jpegQuality);

}  // namespace ps::io
