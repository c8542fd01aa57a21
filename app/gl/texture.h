#pragma once
// 2D textures. Pixels arrive as floats with rows bottom to top (GL's order);
// the caller chooses the internal format, so an 8-bit image can live in
// GL_RGBA8 and an HDR one in GL_RGBA16F.
#include "gl/handle.h"

namespace ps::gl {

namespace detail {
void deleteTexture(GLuint id);
}

struct TextureDesc {
  int width = 0;
  int height = 0;
  GLenum internalFormat = GL_RGBA8;
  bool mipmaps = true;
  GLenum wrap = GL_REPEAT;
  // Nearest texel for both magnification and minification (and no
  // mip-maps); otherwise linear, trilinear where there are mip-maps.
  bool nearest = false;
};

class Texture2D {
 public:
  // channels is 1..4; pixels may be null to allocate without contents.
  static Texture2D create(const TextureDesc& desc, int channels, const float* pixels);

  void bind(int unit) const;
  GLuint id() const { return handle_.id(); }
  int width() const { return width_; }
  int height() const { return height_; }
  explicit operator bool() const { return bool(handle_); }

 private:
  Handle<detail::deleteTexture> handle_;
  int width_ = 0;
  int height_ = 0;
};

}  // namespace ps::gl
