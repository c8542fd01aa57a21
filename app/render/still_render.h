#pragma once
// A still at any size up to kMaxStillSize, with optional supersampling.
// The image is drawn at supersample times the size asked for and filtered
// down (downsample.h); when that is larger than one render target may be, it
// is drawn in tiles, each through the full image's projection cut to the
// tile, and the tiles are put together. Every tile sees the whole image's
// drawn size (width and height times supersample) as `resolution`, and
// gl_FragCoord counts from the whole image's corner (FrameInputs::tileOrigin,
// shader/tile_origin.h), so a shader of gl_FragCoord / resolution draws the
// same image in tiles as in one piece.
#include "base/output_spec.h"
#include "base/result.h"
#include "base/image.h"
#include "render/scene_renderer.h"

namespace ps::render {

inline constexpr int kMaxStillSize = ps::kMaxImageSide;
// Largest tile side drawn at once, in drawn pixels: 2048 keeps one
// multisampled tile near 200 MB, which llvmpipe and any GPU can hold.
inline constexpr int kMaxTile = 2048;

// RGBA floats, top row first, premultiplied by alpha as the GPU blends
// (only transparent images have alpha below 1). Of the output spec it reads
// the size, samples, supersampling and transparency; the format is the
// writer's business. Fails in words on a size out of range, a supersample
// not in {1, 2, 4}, or a target the driver cannot make. in.clipTransform,
// in.aspect and in.resolution are set per tile and ignored.
Result<Image> renderStill(const FrameInputs& in, const OutputSpec& output, const UniformHook& userUniforms = {},
                          int maxTile = kMaxTile);

}  // namespace ps::render
