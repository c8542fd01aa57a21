#include "render/downsample.h"

#include <vector>

namespace ps::render {

Image downsample(const Image& in, int factor) {
  assert(factor >= 1 && in.width % factor == 0 && in.height % factor == 0);
  if (factor == 1) return in;
  Image out(in.width / factor, in.height / factor, in.channels);
  const int c = in.channels;
  // Sum in double: 16 samples of values near 1 lose nothing, but a float sum
  // of large HDR values next to small ones would.
  std::vector<double> row(std::size_t(out.width) * c);
  const double weight = 1.0 / double(factor * factor);
  for (int y = 0; y < out.height; ++y) {
    std::fill(row.begin(), row.end(), 0.0);
    for (int sy = 0; sy < factor; ++sy) {
      const float* src = in.at(0, y * factor + sy);
      for (int x = 0; x < out.width; ++x) {
        double* dst = &row[std::size_t(x) * c];
        for (int sx = 0; sx < factor; ++sx) {
          for (int ch = 0; ch < c; ++ch) dst[ch] += src[ch];
          src += c;
        }
      }
    }
    float* o = out.at(0, y);
    for (std::size_t i = 0; i < row.size(); ++i) o[i] = float(row[i] * weight);
  }
  return out;
}

}  // namespace ps::render
