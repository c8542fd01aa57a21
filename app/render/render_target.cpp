#include "render/render_target.h"

#include <algorithm>
#include <string>
#include <vector>

namespace ps::render {

Result<RenderTarget> RenderTarget::create(int width, int height, int samples, TargetColour colour) {
  if (width <= 0 || height <= 0) return fail("render size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  GLint maxSize = 0, maxSamples = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &maxSize);
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  if (width > maxSize || height > maxSize) {
    return fail("render size " + std::to_string(width) + "x" + std::to_string(height) +
                " exceeds this driver's limit of " + std::to_string(maxSize));
  }
  if (samples > maxSamples) {
    return fail(std::to_string(samples) + "x multisampling asked for, this driver offers at most " +
                std::to_string(maxSamples) + "x");
  }

  RenderTarget t;
  t.width_ = width;
  t.height_ = height;
  t.samples_ = samples > 1 ? samples : 0;
  t.colour_ = colour;
  const GLenum format = colour == TargetColour::Float16 ? GL_RGBA16F : GL_RGBA8;
  t.resolved_ = gl::Texture2D::create({width, height, format, false, GL_CLAMP_TO_EDGE}, 4, nullptr);
  t.resolvedFbo_ = gl::Framebuffer::create();
  t.resolvedFbo_.attach(GL_COLOR_ATTACHMENT0, t.resolved_);
  t.depth_ = gl::Renderbuffer::create(GL_DEPTH_COMPONENT24, width, height, t.samples_);
  if (t.samples_ > 0) {
    t.msaaColor_ = gl::Renderbuffer::create(format, width, height, t.samples_);
    t.msaaFbo_ = gl::Framebuffer::create();
    t.msaaFbo_->attach(GL_COLOR_ATTACHMENT0, *t.msaaColor_);
    t.msaaFbo_->attach(GL_DEPTH_ATTACHMENT, t.depth_);
    if (GLenum s = t.msaaFbo_->status(); s != GL_FRAMEBUFFER_COMPLETE) {
      return fail(std::string("multisampled framebuffer is ") + gl::framebufferStatusName(s));
    }
  } else {
    t.resolvedFbo_.attach(GL_DEPTH_ATTACHMENT, t.depth_);
  }
  if (GLenum s = t.resolvedFbo_.status(); s != GL_FRAMEBUFFER_COMPLETE) {
    return fail(std::string("framebuffer is ") + gl::framebufferStatusName(s));
  }
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return t;
}

void RenderTarget::bindForDrawing() const {
  (msaaFbo_ ? *msaaFbo_ : resolvedFbo_).bind();
  glViewport(0, 0, width_, height_);
}

void RenderTarget::resolve() const { resolveRows(0, height_); }

void RenderTarget::resolveRows(int first, int end) const {
  if (!msaaFbo_) return;
  msaaFbo_->bind(GL_READ_FRAMEBUFFER);
  resolvedFbo_.bind(GL_DRAW_FRAMEBUFFER);
  glBlitFramebuffer(0, first, width_, end, 0, first, width_, end, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Image RenderTarget::readPixels() const {
  Image image(width_, height_, 4);
  resolvedFbo_.bind(GL_READ_FRAMEBUFFER);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<float> bottomUp(image.pixels.size());
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_FLOAT, bottomUp.data());
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  copyRowsFlipped(bottomUp.data(), image.pixels.data(), width_, height_, 4);
  return image;
}

}  // namespace ps::render
