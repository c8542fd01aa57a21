#pragma once
// Where the scene is drawn: a multisampled RGBA16F colour buffer with depth,
// resolved into a single-sampled RGBA16F texture. Float colour keeps values
// above 1 for EXR output; nothing converts to sRGB, so what a shader writes
// is what the image file holds. RGBA8 is the cheaper choice for a viewport
// on a software renderer (bench/README.md: the format is what costs there).
#include <optional>

#include "base/result.h"
#include "gl/framebuffer.h"
#include "base/image.h"

namespace ps::render {

enum class TargetColour { Float16, Unorm8 };

class RenderTarget {
 public:
  // samples 0 or 1 means no multisampling. Fails with a message when the size
  // or sample count is beyond what the driver offers.
  static Result<RenderTarget> create(int width, int height, int samples,
                                     TargetColour colour = TargetColour::Float16);

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }
  TargetColour colour() const { return colour_; }

  // Binds the drawing framebuffer and sets the viewport to the whole target.
  void bindForDrawing() const;
  // Resolves multisampling into the texture; call after drawing, before reading.
  void resolve() const;
  // The same for rows [first, end) alone (GL's order, row 0 at the bottom).
  void resolveRows(int first, int end) const;
  // RGBA floats, top row first (image order, not GL's).
  Image readPixels() const;
  const gl::Texture2D& colorTexture() const { return resolved_; }

 private:
  int width_ = 0;
  int height_ = 0;
  int samples_ = 0;
  TargetColour colour_ = TargetColour::Float16;
  std::optional<gl::Framebuffer> msaaFbo_;  // absent without multisampling
  std::optional<gl::Renderbuffer> msaaColor_;
  gl::Renderbuffer depth_;
  gl::Framebuffer resolvedFbo_;
  gl::Texture2D resolved_;
};

}  // namespace ps::render
