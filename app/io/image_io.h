#pragma once
// Reading and writing image files. PNG and JPEG go through small codecs
// linked in (libpng, libjpeg-turbo: png_codec.h, jpeg_codec.h); every other
// format through OpenImageIO, in a plugin loaded on first need
// (oiio_plugin.h), so that starting the program maps no OpenImageIO. Which
// one reads a file is chosen by its first bytes, which one writes it by the
// name's extension. Where the plugin is needed and cannot be loaded, the
// error says so and names the format. Pixel values travel as stored: no
// colour-space conversion either way (an sRGB PNG reads as its encoded
// values; a linear EXR as linear floats).
#include "base/result.h"
#include "base/image.h"

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace ps::io {

// Any format OpenImageIO reads. Integer formats are normalised (8-bit v
// becomes v/255, 16-bit v/65535); float formats keep their values. Images with
// more than four channels keep the first four. A header that claims more than
// kMaxImageSide pixels on a side is refused before anything is allocated.
// Errors read "cannot read <file>: <the decoder's explanation>".
Result<ps::Image> loadImage(const std::filesystem::path& file);

// The cheap half of loadImage, for a file that may never be drawn: the
// file exists, can be opened, is not empty, and its header parses and
// claims sizes within kMaxImageSide, in loadImage's words; no pixels are
// decoded, so a damaged body passes. PNG and JPEG headers are read by the
// small codecs; any other format is read whole through the plugin, which
// offers no header-only read.
Status checkImage(const std::filesystem::path& file);

using Metadata = std::vector<std::pair<std::string, std::string>>;

struct WriteOptions {
  // 0 = the format's default: 8 for png/jpg/tif, half (16) for exr, 32 for
  // hdr. 8 and 16 mean integers for integer formats (png, tif); 16 and 32
  // mean half and float for exr; 32 means float for tif. A depth the format
  // cannot hold is an error.
  int bitsPerChannel = 0;
  int jpegQuality = 95;  // 1..100
  // Name/value text stored with the pixels; readImageMetadata returns the
  // same names and values for png, exr, tif and jpg. What OpenImageIO 2.4
  // kept under the name given, and the small PNG and JPEG codecs keep too (found by writing each name alone and reading
  // it back):
  //   png  a text chunk each; exr  a string attribute each: for "Owner:name"
  //        names whose owner is no format and no metadata block OpenImageIO
  //        claims (oiio:, png:, exr:, openexr:, tiff:, jpeg:, Exif:, IPTC:,
  //        XMP:, ...; exr drops "png:x", and "openexr:..." are settings),
  //        and for ImageDescription, Software, Artist, Copyright, Make,
  //        Model, Comment, DocumentName, HostComputer, Keywords.
  //   tif  only its own tags: ImageDescription, Software, Artist, Copyright,
  //        Make, Model, DocumentName, HostComputer; each at most 64 KiB.
  //   jpg  Exif and comment fields: ImageDescription, Software, Artist,
  //        Copyright, Make, Model; 60000 bytes in all (libjpeg cannot write
  //        a marker over 64 KiB).
  // Every other name (those a format drops, renames, as png does Title, or
  // reads as a setting, as all do "compression") is packed with its value
  // into ImageDescription, and readImageMetadata unpacks it. hdr gets no
  // metadata: it keeps none.
  // Names must be non-empty and distinct, and no name or value may hold a
  // NUL byte; a violation or a size limit fails the write.
  // (= {} so that designated initialisers may leave it out under -Wextra.)
  Metadata metadata = {};
  // False: fail with "... already exists" instead of replacing a file that
  // is there (the final rename refuses to replace, so no check-then-write
  // race); existsError() tells that failure from others.
  bool overwrite = true;
};

// Writes `image` in the format named by the file's extension (image_format.h;
// an extension it does not know is refused in its words). Integer outputs
// clamp to [0,1] and round (v*max + 0.5). JPEG cannot hold alpha, so a 2- or
// 4-channel image is written without its last channel there; Radiance .hdr
// holds RGB only, so alpha is dropped and grey repeated into RGB.
// The file appears complete or not at all: the data goes to a temporary file
// in the same directory (".<name>.tmp-<pid>-<n><ext>") that is then renamed
// over the target; on failure the temporary file is removed and an existing
// target is left untouched.
Status writeImage(const std::filesystem::path& file, const ps::Image& image,
                  const WriteOptions& options = {});

// True when a writeImage failure was only that the file exists and
// overwrite was false.
bool existsError(const Status& status);

// The string metadata of an image file, name -> value: what WriteOptions::
// metadata wrote (unpacked from ImageDescription where writeImage packed
// it), and whatever else the file says as text, as OpenImageIO 2.4 named it
// (oiio:ColorSpace, compression, DateTime, jpeg:subsampling). For JPEG that
// is Exif's text tags and the comment; its IPTC and XMP blocks are not read.
// Fails in words when the file cannot be opened as an image.
Result<std::map<std::string, std::string>> readImageMetadata(const std::filesystem::path& file);

// True for formats that keep linear floats (.exr, .hdr), where a renderer
// writes linear values rather than tone-mapped display values.
bool isFloatFormat(const std::filesystem::path& file);

}  // namespace ps::io
