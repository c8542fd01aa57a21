#pragma once
// A still at any size up to kMaxStillSize, with optional supersampling.
// The image is drawn at supersample times the size asked for and filtered
// down (downsample.h); when that is larger than one render target may be, it
// is drawn in tiles, each through the full image's projection cut to the
// tile, and the tiles are put together. What a tile cannot reproduce is a
// shader that reads gl_FragCoord as if it were the whole image: every tile
// sees the whole image's drawn size (width and height times supersample) as
// `resolution`, but gl_FragCoord counts from the tile's corner.
#include "base/result.h"
#include "base/image.h"
#include "render/scene_renderer.h"

namespace ps::render {

inline constexpr int kMaxStillSize = 8192;

struct StillSettings {
  int width = 0;
  int height = 0;
  int supersample = 1;   // 1, 2 or 4: samples per pixel along each axis
  int samples = 4;       // multisampling of each drawn tile (0 or 1: none)
  bool transparent = false;  // clear to alpha 0 instead of opaque black
  // Largest tile side drawn at once, in drawn pixels: 2048 keeps one
  // multisampled tile near 200 MB, which llvmpipe and any GPU can hold.
  int maxTile = 2048;
};

// RGBA floats, top row first, premultiplied by alpha as the GPU blends
// (only transparent images have alpha below 1). Fails in words on a size
// out of range, a supersample not in {1, 2, 4}, or a target the driver
// cannot make. in.clipTransform, in.aspect and in.resolution are set per tile and ignored.
Result<Image> renderStill(const FrameInputs& in, const StillSettings& settings,
                          const UniformHook& userUniforms = {});

}  // namespace ps::render
