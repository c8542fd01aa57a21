#pragma once
// Supersampling's filter: each output pixel is the mean of the factor x
// factor block of drawn pixels it covers, which is the integral of the
// drawn picture over the pixel's square (a box filter matched to the pixel,
// so nothing aliases back in from the drawn resolution). Colours are
// expected premultiplied by alpha, as the GPU leaves them, so transparent
// edges average correctly.
#include "base/image.h"

namespace ps::render {

// in's size must be a multiple of factor (>= 1) in both directions.
Image downsample(const Image& in, int factor);

}  // namespace ps::render
