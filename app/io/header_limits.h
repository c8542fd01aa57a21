#pragma once
// The one check every decoder makes on the sizes a file's header claims,
// before it allocates anything for them: a corrupt or hostile header must
// not make the program try to allocate gigabytes. Header-only, so that the
// OpenImageIO plugin (app/oiio) applies the same rule and words.
#include <string>

#include "base/image.h"
#include "base/result.h"

namespace ps::io {

// Width and height from 1 to kMaxImageSide (base/image.h), the largest side
// the program renders; at least one channel (more than four are cut to four
// by the readers). The message follows "cannot read <file>: ".
inline Status checkHeaderSize(int width, int height, int channels) {
  const std::string claimed = std::to_string(width) + "x" + std::to_string(height) + " pixels with " +
                              std::to_string(channels) + (channels == 1 ? " channel" : " channels");
  if (width < 1 || height < 1 || channels < 1)
    return fail("its header says " + claimed + ", which is no image");
  if (width > kMaxImageSide || height > kMaxImageSide)
    return fail("its header says " + claimed + "; images may be at most " + std::to_string(kMaxImageSide) +
                " pixels on each side (checked before allocating)");
  return {};
}

}  // namespace ps::io
