#pragma once
// The two images the shaders sample: the tangent-space normal map (unit 0) and
// the mirror-ball light probe (unit 1).
#include <vector>

#include "base/image.h"
#include "gl/texture.h"
#include "render/user_texture.h"

namespace ps::render {

inline constexpr int kNormalMapUnit = 0;
inline constexpr int kLightProbeUnit = 1;
// The user's sampler2D uniforms take the units from here on, one each, in the
// Uniforms panel's order (uniforms/uniform_table.h).
inline constexpr int kFirstUserTextureUnit = 2;

// Uploads an image with mipmaps, flipping rows into GL's bottom-up order so
// that uv (0,0) is the image's bottom-left corner. Always RGBA16F: half floats
// keep an HDR probe's range and an 8-bit map's precision alike.
gl::Texture2D uploadTexture(const Image& image, GLenum wrap);

// A 1x1 texture of one colour, for a stage whose image is missing.
gl::Texture2D solidTexture(float r, float g, float b, float a);

struct SceneTextures {
  gl::Texture2D normalMap;
  gl::Texture2D lightProbe;
  // The user's sampler2D slots, in the Uniforms panel's order; the textures
  // are their owner's (live::UserTextures).
  std::vector<BoundTexture> user;
};

}  // namespace ps::render
