#include "gl/texture.h"

#include <algorithm>
#include <cassert>
#include <cstddef>
#include <vector>

namespace ps::gl {

namespace detail {
void deleteTexture(GLuint id) { glDeleteTextures(1, &id); }
}  // namespace detail

namespace {
GLenum formatForChannels(int channels) {
  switch (channels) {
    case 1: return GL_RED;
    case 2: return GL_RG;
    case 3: return GL_RGB;
    default: return GL_RGBA;
  }
}
// The next mipmap level down: each texel the mean of the 2x2 block above it
// (an odd last row or column is averaged with the one before it), which is
// what glGenerateMipmap's linear blit gives for even sizes.
std::vector<float> halve(const float* src, int width, int height, int channels, int& outW, int& outH) {
  outW = std::max(1, width / 2);
  outH = std::max(1, height / 2);
  std::vector<float> out(std::size_t(outW) * outH * channels);
  const auto at = [&](int x, int y, int c) {
    return src[(std::size_t(std::min(y, height - 1)) * width + std::min(x, width - 1)) * channels + c];
  };
  for (int y = 0; y < outH; ++y)
    for (int x = 0; x < outW; ++x)
      for (int c = 0; c < channels; ++c)
        out[(std::size_t(y) * outW + x) * channels + c] =
            0.25f * (at(2 * x, 2 * y, c) + at(2 * x + 1, 2 * y, c) + at(2 * x, 2 * y + 1, c) + at(2 * x + 1, 2 * y + 1, c));
  return out;
}

// The levels below 0, made here rather than by glGenerateMipmap: a software
// driver (llvmpipe) compiles a blit shader for that on first use, which cost
// `render` a tenth of its start.
void uploadMipmaps(const TextureDesc& desc, int channels, const float* pixels) {
  std::vector<float> level;
  const float* src = pixels;
  int w = desc.width, h = desc.height, n = 0;
  while (w > 1 || h > 1) {
    int nw = 0, nh = 0;
    level = halve(src, w, h, channels, nw, nh);
    glTexImage2D(GL_TEXTURE_2D, ++n, GLint(desc.internalFormat), nw, nh, 0, formatForChannels(channels), GL_FLOAT,
                 level.data());
    src = level.data();
    w = nw;
    h = nh;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAX_LEVEL, n);
}

}  // namespace

Texture2D Texture2D::create(const TextureDesc& desc, int channels, const float* pixels) {
  assert(desc.width > 0 && desc.height > 0 && channels >= 1 && channels <= 4);
  GLuint id = 0;
  glGenTextures(1, &id);
  Texture2D t;
  t.handle_ = Handle<detail::deleteTexture>(id);
  t.width_ = desc.width;
  t.height_ = desc.height;

  glBindTexture(GL_TEXTURE_2D, id);
  // Rows of 1- and 3-channel float images need not be 4-byte aligned in
  // general; 1-byte alignment is always right for tightly packed data.
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GLint(desc.internalFormat), desc.width, desc.height, 0,
               formatForChannels(channels), GL_FLOAT, pixels);
  // A grey or grey+alpha image should read as grey, not red.
  if (channels == 1) {
    const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_ONE};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  } else if (channels == 2) {
    const GLint swizzle[] = {GL_RED, GL_RED, GL_RED, GL_GREEN};
    glTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_SWIZZLE_RGBA, swizzle);
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GLint(desc.wrap));
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GLint(desc.wrap));
  if (desc.nearest) {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    return t;
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  if (desc.mipmaps && pixels) {
    uploadMipmaps(desc, channels, pixels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
  } else {
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  }
  return t;
}

void Texture2D::bind(int unit) const {
  glActiveTexture(GLenum(GL_TEXTURE0 + unit));
  glBindTexture(GL_TEXTURE_2D, handle_.id());
}

}  // namespace ps::gl
