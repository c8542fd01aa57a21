#pragma once
// Window-system-neutral input, so the viewer logic (and its tests) never see
// GLFW types.
#include <string>
#include <vector>

namespace ps::platform {

enum class Key { Unknown, Left, Right, Up, Down, R, T, S, Escape };
enum class MouseButton { Left, Right, Middle };

struct InputHandler {
  virtual ~InputHandler() = default;
  virtual void onKey(Key key, bool pressed, bool repeat) = 0;
  virtual void onMouseButton(MouseButton button, bool pressed, double x, double y) = 0;
  // Cursor position in window coordinates (not framebuffer pixels).
  virtual void onCursor(double x, double y) = 0;
  virtual void onFramebufferResize(int width, int height) = 0;
  // Files dropped on the window (absolute paths), with where the pointer
  // was, in window coordinates.
  virtual void onDrop(const std::vector<std::string>& /*paths*/, double /*x*/, double /*y*/) {}
  // The window moved to a screen of another content scale (HiDPI), or the
  // desktop's scale changed.
  virtual void onContentScale(float /*x*/, float /*y*/) {}
};

}  // namespace ps::platform
