#include "render/scene_textures.h"

#include <algorithm>
#include <vector>

namespace ps::render {

gl::Texture2D uploadTexture(const Image& image, GLenum wrap) {
  std::vector<float> bottomUp(image.pixels.size());
  copyRowsFlipped(image.pixels.data(), bottomUp.data(), image.width, image.height, image.channels);
  return gl::Texture2D::create({image.width, image.height, GL_RGBA16F, true, wrap}, image.channels, bottomUp.data());
}

gl::Texture2D solidTexture(float r, float g, float b, float a) {
  const float pixel[4] = {r, g, b, a};
  return gl::Texture2D::create({1, 1, GL_RGBA8, false, GL_REPEAT}, 4, pixel);
}

}  // namespace ps::render
