#pragma once
// A decoded image as the render core sees it: rows top to bottom, channels
// interleaved, values as stored (no colour-space conversion), 8-bit files
// scaled to [0,1]. The core never decodes files itself; app/io does that, so
// the core links no image library.
#include <algorithm>
#include <cassert>
#include <cstddef>
#include <vector>

namespace ps {

// The largest image side the program renders or accepts on its command line.
// One number, so that the parser's --size and --window-size checks, their
// message and the renderer's own check can never disagree. 8192 keeps a
// still's float RGBA copy at 1 GiB (16384 would be 4 GiB).
inline constexpr int kMaxImageSide = 8192;

struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;  // 1..4
  std::vector<float> pixels;
  // The file stored floating-point values (EXR, HDR, a float TIFF): linear
  // light, possibly beyond 1. False for integer files (PNG, JPEG), whose
  // values were scaled to [0,1].
  bool floats = false;

  Image() = default;
  Image(int w, int h, int c) : width(w), height(h), channels(c), pixels(std::size_t(w) * h * c, 0.0f) {
    assert(w >= 0 && h >= 0 && c >= 1 && c <= 4);
  }

  bool empty() const { return width == 0 || height == 0; }
  float* at(int x, int y) { return &pixels[(std::size_t(y) * width + x) * channels]; }
  const float* at(int x, int y) const { return &pixels[(std::size_t(y) * width + x) * channels]; }
};

// GL keeps rows bottom first and an Image top first; the same swap goes
// either way. Copies `height` rows of `width * channels` floats from src to
// dst in reverse row order (src and dst must not overlap).
inline void copyRowsFlipped(const float* src, float* dst, int width, int height, int channels) {
  const std::size_t row = std::size_t(width) * std::size_t(channels);
  for (int y = 0; y < height; ++y) std::copy_n(src + std::size_t(height - 1 - y) * row, row, dst + std::size_t(y) * row);
}

}  // namespace ps
