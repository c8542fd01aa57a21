#pragma once
// JPEG through libjpeg-turbo, linked in: the shipped light probe, `s`
// screenshots and JPEG exports need no OpenImageIO. Grey and colour
// (YCbCr or RGB) files decode as OpenImageIO 2.4 decoded them, with the same
// library and settings; CMYK and YCCK files are left to the OpenImageIO
// plugin. Metadata travels in Exif text tags (exif_text.h).
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "base/image.h"
#include "base/result.h"
#include "io/image_io.h"
#include "io/png_codec.h"

namespace ps::io::detail {

bool hasJpegSignature(const unsigned char* bytes, std::size_t size);

// The outcome when the file is a JPEG this codec does not decode.
inline constexpr const char* kJpegNeedsPlugin = "CMYK JPEG";

// Errors are what follows "cannot read <file>: ", or exactly
// kJpegNeedsPlugin for a file the plugin must read.
Result<ps::Image> readJpeg(const std::filesystem::path& file);
// Reads the markers up to the scan and checks the sizes they claim
// (header_limits.h), decoding no pixels; errors as readJpeg's, and a JPEG
// that only the plugin decodes (CMYK) passes.
Status checkJpegHeader(const std::filesystem::path& file);
// Exif's text tags, a comment as ImageDescription when Exif has none, and
// jpeg:subsampling and oiio:ColorSpace, as OpenImageIO reported them.
Result<std::map<std::string, std::string>> readJpegText(const std::filesystem::path& file);

// 1 or 3 channels of 8 bits (pixel_pack.h), at quality 1..100.
Status writeJpeg(const std::filesystem::path& file, const PackedPixels& pixels, int quality, const Metadata& metadata);

}  // namespace ps::io::detail
