#include "render/window_frame.h"

#include <algorithm>
#include <string>
#include <vector>

#include "gl/gl.h"

namespace ps::render {

void clearWindowFramebuffer(unsigned framebuffer, int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, width, height);
  // ImGui's dark WindowBg, which no window draws under the panels (their
  // layout, ui/panel_window.h, leaves 2-pixel gaps): the gaps look as if
  // one did, without a second fill of the whole window.
  glClearColor(0.06f, 0.06f, 0.06f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

void finishGpuWork() { glFinish(); }

void flushGpuWork() { glFlush(); }

Result<Image> readWindowPixels(unsigned framebuffer, int width, int height) {
  if (width <= 0 || height <= 0)
    return fail("the window has no pixels to read (" + std::to_string(width) + "x" + std::to_string(height) + ")");
  while (glGetError() != GL_NO_ERROR) {
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer);
  glReadBuffer(framebuffer == 0 ? GL_BACK : GL_COLOR_ATTACHMENT0);
  // A sequence export may have left a pixel buffer bound, which would turn
  // the read into a copy into that buffer.
  glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  std::vector<float> bottomUp(std::size_t(width) * height * 4);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_FLOAT, bottomUp.data());
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    return fail("cannot read the window back: GL error " + std::to_string(error));
  Image image(width, height, 4);
  copyRowsFlipped(bottomUp.data(), image.pixels.data(), width, height, 4);
  for (std::size_t p = 3; p < image.pixels.size(); p += 4) image.pixels[p] = 1.0f;
  return image;
}

}  // namespace ps::render
