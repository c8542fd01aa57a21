#include "render/still_render.h"

#include <algorithm>
#include <optional>
#include <string>

#include "render/downsample.h"

namespace ps::render {

namespace {

struct Tile {
  int x0, y0;  // drawn pixels, image order (top row 0)
  int width, height;
};

// The clip-space transform that makes the tile's part of the full image's
// view volume fill [-1, 1]: scale by how many tiles fit, then shift the
// tile's centre to the origin. Applied after the projection, it keeps every
// sample where it would have been in one large target.
glm::mat4 tileTransform(const Tile& t, int fullWidth, int fullHeight) {
  // NDC of the tile's edges; GL's y grows upwards, image rows downwards.
  const double left = 2.0 * t.x0 / fullWidth - 1.0;
  const double right = 2.0 * (t.x0 + t.width) / fullWidth - 1.0;
  const double top = 1.0 - 2.0 * t.y0 / fullHeight;
  const double bottom = 1.0 - 2.0 * (t.y0 + t.height) / fullHeight;
  glm::mat4 m(1.0f);
  m[0][0] = float(2.0 / (right - left));
  m[1][1] = float(2.0 / (top - bottom));
  m[3][0] = float(-(right + left) / (right - left));
  m[3][1] = float(-(top + bottom) / (top - bottom));
  return m;
}

Status checkSettings(const OutputSpec& s) {
  const std::string limit = std::to_string(kMaxStillSize);
  if (s.width < 1 || s.height < 1 || s.width > kMaxStillSize || s.height > kMaxStillSize)
    return fail("the image size " + std::to_string(s.width) + "x" + std::to_string(s.height) +
                " is outside 1x1 .. " + limit + "x" + limit);
  if (s.supersample != 1 && s.supersample != 2 && s.supersample != 4)
    return fail("supersampling is 1, 2 or 4, not " + std::to_string(s.supersample));
  return {};
}

void paste(const Image& tile, Image& into, int x0, int y0) {
  for (int y = 0; y < tile.height; ++y) std::copy_n(tile.at(0, y), tile.width * 4, into.at(x0, y0 + y));
}

}  // namespace

Result<Image> renderStill(const FrameInputs& in, const OutputSpec& settings, const UniformHook& userUniforms,
                          int maxTile) {
  if (auto ok = checkSettings(settings); !ok) return fail(ok.error());
  assert(maxTile >= settings.supersample);
  const int k = settings.supersample;
  const int fullW = settings.width * k, fullH = settings.height * k;
  // Tiles are whole blocks of k x k samples, so each filters down on its own.
  const int step = std::max(k, maxTile / k * k);
  Image out(settings.width, settings.height, 4);

  FrameInputs tileIn = in;
  tileIn.aspect = float(fullW) / float(fullH);
  // Every tile is part of one image, so it sees that image's size: anything
  // derived from it (aspect, pixel size) agrees across the seams, and
  // gl_FragCoord counts from the image's corner (tileOrigin).
  tileIn.resolution = {float(fullW), float(fullH)};
  if (settings.transparent) tileIn.clearColor.a = 0.0f;
  std::optional<RenderTarget> target;
  for (int y0 = 0; y0 < fullH; y0 += step) {
    for (int x0 = 0; x0 < fullW; x0 += step) {
      const Tile tile{x0, y0, std::min(step, fullW - x0), std::min(step, fullH - y0)};
      if (!target || target->width() != tile.width || target->height() != tile.height) {
        target.reset();  // free the old one first: large targets are most of the memory
        auto made = RenderTarget::create(tile.width, tile.height, settings.samples);
        if (!made) return fail(made.error());
        target = std::move(*made);
      }
      tileIn.clipTransform = tileTransform(tile, fullW, fullH);
      // GL counts rows from the bottom, the tiles from the top.
      tileIn.tileOrigin = {float(x0), float(fullH - (y0 + tile.height))};
      drawFrame(tileIn, *target, userUniforms);
      paste(downsample(target->readPixels(), k), out, x0 / k, y0 / k);
    }
  }
  return out;
}

}  // namespace ps::render
