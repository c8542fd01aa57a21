#pragma once
// The image behind a user's sampler2D (a texture slot, live/user_textures.h)
// as a GL texture, and what a frame binds for each slot.
#include <string>

#include "base/image.h"
#include "base/texture_sampling.h"
#include "gl/texture.h"

namespace ps::render {

// Uploads with rows flipped into GL's bottom-up order, so that uv (0,0) is
// the image's bottom-left corner, as OpenGL has it. A float file (EXR, HDR)
// stays float (RGBA32F, its range kept); an integer file is RGBA16F, its
// values as stored unless sampling.srgb asks to decode them from sRGB
// (alpha is never decoded). The filter and wrap mode are sampling's.
gl::Texture2D uploadUserTexture(const Image& image, const TextureSampling& sampling);

// The pixel values the shader reads from an image uploaded with those
// settings (before filtering): srgb decoding where it applies. The GL tests'
// CPU reference uses it, so it is the one definition.
Image shaderValues(Image image, const TextureSampling& sampling);

// One slot as a frame binds it: the sampler2D's name and its texture (an
// unbound slot's is a 1x1 black one). drawFrame binds slot i at unit
// kFirstUserTextureUnit + i and points the sampler there.
struct BoundTexture {
  std::string uniform;
  const gl::Texture2D* texture = nullptr;
};

}  // namespace ps::render
