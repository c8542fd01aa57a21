#pragma once
// The scene, shown as an image that fills the panel, and a banner over it
// when the picture is stale. A preview drawn smaller while dragging
// (ui/scene_view.h) is stretched over the same area. The handout's mouse and keys do not go through
// ImGui's per-frame state: IdeApp takes them from the window's own events
// and asks this panel where it was (ide_app.cpp says why).
#include <string>

#include <glm/vec2.hpp>

namespace ps::ui {

struct ViewportView {
  unsigned textureId = 0;  // the resolved scene texture (bottom-up, as GL stores it)
  std::string banner;      // empty: none
  bool bannerIsError = true;
  bool focusOnFirstFrame = true;
  // The viewport alone (F11): a window of its own over the whole of the
  // main window, without a title, instead of its place in the layout.
  bool alone = false;
};

struct ViewportFrame {
  int pixelWidth = 0;  // the panel's content size in framebuffer pixels
  int pixelHeight = 0;
  float minX = 0, minY = 0, maxX = 0, maxY = 0;  // the image, in window coordinates
  bool focused = false;
  // The pointer is over the panel and no other window covers it there (a
  // panel floated over the viewport takes its own clicks).
  bool hovered = false;
};

ViewportFrame drawViewportPanel(const ViewportView& view);

// A window position (x right, y down) as a pixel position in the scene's
// target, from its bottom-left corner as gl_FragCoord counts: what the
// contract's `mouse` holds. The image fills the frame, so the target's
// pixelWidth x pixelHeight spread over it evenly.
glm::vec2 targetPixel(const ViewportFrame& frame, double x, double y);

}  // namespace ps::ui
