#pragma once
// PNG through libpng, linked in: the shipped normal map, the default export
// and --from-image of a PNG need no OpenImageIO. It reads and writes what
// OpenImageIO 2.4 did (tests/unit/test_small_codecs.cpp compares the two):
// palette, low bit depths and tRNS expand to 8-bit channels, 16 bits stay 16,
// values are normalised (v/255, v/65535), alpha stays straight, and text
// chunks are the metadata, with PNG's Description, Author and Title read as
// ImageDescription, Artist and DocumentName (and written back so).
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>

#include "base/image.h"
#include "base/result.h"
#include "io/image_io.h"

namespace ps::io::detail {

bool hasPngSignature(const unsigned char* bytes, std::size_t size);

// Errors are what follows "cannot read <file>: ".
Result<ps::Image> readPng(const std::filesystem::path& file);
// Reads up to the pixel data and checks the sizes it claims (header_limits.h),
// decoding no pixels; errors as readPng's.
Status checkPngHeader(const std::filesystem::path& file);
// The text chunks before the pixel data (where writers put them, and all
// OpenImageIO looked at), and what the header says as text.
Result<std::map<std::string, std::string>> readPngText(const std::filesystem::path& file);

// Pixels already packed (pixel_pack.h): 1 to 4 channels of 8- or 16-bit
// integers in native byte order. `metadata` is in its stored form.
struct PackedPixels {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bits = 8;
  const void* data = nullptr;
};
// Writes the whole file; errors are the reason alone.
Status writePng(const std::filesystem::path& file, const PackedPixels& pixels, const Metadata& metadata);

}  // namespace ps::io::detail
