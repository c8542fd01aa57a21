#pragma once
// The pixels as a file stores them: which of the image's channels a format
// keeps, and the values clamped and rounded to its integers. Done here, once,
// so that the rule is the same for the small codecs and the OpenImageIO
// plugin (a test checks the two agree pixel for pixel).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>
#include <vector>

#include "base/image.h"
#include "base/output_spec.h"

namespace ps::io::detail {

// The channels a format can hold, as indices into the image's: JPEG keeps
// grey or RGB and drops alpha; Radiance HDR holds RGB only, so grey is
// repeated into it.
inline std::vector<int> channelsFor(ImageFormat format, int channels) {
  const bool hasAlpha = channels == 2 || channels == 4;
  if (format == ImageFormat::Hdr) return channels >= 3 ? std::vector<int>{0, 1, 2} : std::vector<int>{0, 0, 0};
  if (format == ImageFormat::Jpeg && hasAlpha) channels -= 1;
  std::vector<int> map(channels);
  for (int c = 0; c < channels; ++c) map[c] = c;
  return map;
}

// The selected channels in the storage type T; integers are clamped to
// [0,1] (NaN as 0) and rounded (v*max + 0.5).
template <class T>
std::vector<T> pack(const ps::Image& image, const std::vector<int>& map) {
  std::vector<T> out(std::size_t(image.width) * image.height * map.size());
  std::size_t o = 0;
  for (std::size_t p = 0; p < std::size_t(image.width) * image.height; ++p)
    for (int c : map) {
      const float v = image.pixels[p * image.channels + c];
      if constexpr (std::is_same_v<T, float>) {
        out[o++] = v;
      } else {
        constexpr float kMax = float(std::numeric_limits<T>::max());
        out[o++] = T(std::clamp(std::isnan(v) ? 0.0f : v, 0.0f, 1.0f) * kMax + 0.5f);
      }
    }
  return out;
}

}  // namespace ps::io::detail
