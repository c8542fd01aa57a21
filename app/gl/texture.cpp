#include "gl/texture.h"

#include <cassert>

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
    glGenerateMipmap(GL_TEXTURE_2D);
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
