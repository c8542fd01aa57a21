#pragma once
// The two images the shaders sample: the tangent-space normal map (unit 0) and
// the mirror-ball light probe (unit 1).
#include "gl/texture.h"
#include "base/image.h"

namespace ps::render {

inline constexpr int kNormalMapUnit = 0;
inline constexpr int kLightProbeUnit = 1;

// Uploads an image with mipmaps, flipping rows into GL's bottom-up order so
// that uv (0,0) is the image's bottom-left corner. Always RGBA16F: half floats
// keep an HDR probe's range and an 8-bit map's precision alike.
gl::Texture2D uploadTexture(const Image& image, GLenum wrap);

// A 1x1 texture of one colour, for a stage whose image is missing.
gl::Texture2D solidTexture(float r, float g, float b, float a);

struct SceneTextures {
  gl::Texture2D normalMap;
  gl::Texture2D lightProbe;
};

}  // namespace ps::render
