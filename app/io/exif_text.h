#pragma once
// The text tags of a JPEG's Exif block (APP1): what the small JPEG codec
// writes and reads of the metadata. Only the first IFD's ASCII tags, the
// ones OpenImageIO 2.4 wrote there (ImageDescription, Make, Model, Software,
// Artist, Copyright) and those it read back by name (DateTime, DocumentName,
// HostComputer).
#include <cstddef>
#include <map>
#include <string>

#include "io/image_io.h"

namespace ps::io::detail {

// The APP1 payload: "Exif\0\0", then a little-endian TIFF structure with one
// IFD of ASCII tags, sorted by tag as TIFF asks. Names it cannot hold are left
// out (metadata_packing.h never sends any).
std::string exifSegment(const Metadata& metadata);

// The ASCII tags of the first IFD of an APP1 payload, each up to its first
// NUL as OpenImageIO read them (trailing spaces stay); nothing when it is no
// Exif block or is malformed.
std::map<std::string, std::string> exifText(const unsigned char* data, std::size_t size);

}  // namespace ps::io::detail
