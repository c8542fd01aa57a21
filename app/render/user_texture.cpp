#include "render/user_texture.h"

#include <vector>

namespace ps::render {

namespace {

GLenum wrapMode(TextureWrap wrap) {
  switch (wrap) {
    case TextureWrap::Repeat: return GL_REPEAT;
    case TextureWrap::Clamp: return GL_CLAMP_TO_EDGE;
    case TextureWrap::Mirror: return GL_MIRRORED_REPEAT;
  }
  return GL_REPEAT;
}

}  // namespace

Image shaderValues(Image image, const TextureSampling& sampling) {
  if (!sampling.srgb || image.floats) return image;
  // Grey and grey+alpha keep their grey in channel 0; alpha is linear.
  const int colour = image.channels >= 3 ? 3 : 1;
  for (std::size_t i = 0; i < image.pixels.size(); i += std::size_t(image.channels))
    for (int c = 0; c < colour; ++c) image.pixels[i + std::size_t(c)] = srgbToLinear(image.pixels[i + std::size_t(c)]);
  return image;
}

gl::Texture2D uploadUserTexture(const Image& source, const TextureSampling& sampling) {
  const Image image = shaderValues(source, sampling);
  std::vector<float> bottomUp(image.pixels.size());
  copyRowsFlipped(image.pixels.data(), bottomUp.data(), image.width, image.height, image.channels);
  gl::TextureDesc desc;
  desc.width = image.width;
  desc.height = image.height;
  desc.internalFormat = image.floats ? GL_RGBA32F : GL_RGBA16F;
  desc.mipmaps = sampling.filter == TextureFilter::Mipmap;
  desc.nearest = sampling.filter == TextureFilter::Nearest;
  desc.wrap = wrapMode(sampling.wrap);
  return gl::Texture2D::create(desc, image.channels, bottomUp.data());
}

}  // namespace ps::render
