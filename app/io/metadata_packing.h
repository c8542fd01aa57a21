#pragma once
// How image_io keeps metadata that a format would lose. OpenImageIO 2.4
// (and the small codecs, which follow it) keeps some names as they are and
// drops, renames or reads as settings the rest, differently per format (image_io.h has the table); those travel
// packed, together, in ImageDescription, the one text every format here
// keeps, and come back out when the file is read.
#include <map>
#include <string>
#include <string_view>

#include "base/output_spec.h"
#include "base/result.h"
#include "io/image_io.h"

namespace ps::io::detail {

enum class Container { Png, Exr, Tiff, Jpeg, None };

// Where a format keeps text; HDR keeps none.
Container containerOf(ImageFormat format);

// The entries as the format will hold them: the ones it keeps as they are,
// plus the packing of the rest under ImageDescription. Fails in words when
// they cannot be stored whole (an empty or repeated name, a NUL byte, more
// than TIFF or JPEG can hold).
Result<Metadata> storedForm(Container c, const Metadata& metadata);

// True for a name OpenImageIO gives one of its formats ("openexr", "png",
// ...), in any case: such an owner's "name:x" is that format's own to it.
bool isOiioFormatName(std::string_view name);

// Replaces a packed ImageDescription, as read back, by the entries in it.
void unpackCarrier(std::map<std::string, std::string>& metadata);

}  // namespace ps::io::detail
