#pragma once
// The handout's mouse and keys, as logic on the camera with no window behind
// it: left-drag orbits, right-drag zooms, the arrows pan, r resets, t swaps
// the mesh, s asks for a screenshot.
#include "platform/input.h"
#include "render/camera.h"

namespace ps::ui {

enum class ViewerAction { None, Redraw, ToggleMesh, Screenshot, Quit };

class ViewerControls {
 public:
  static constexpr float kRadiansPerPoint = 0.01f;
  static constexpr float kZoomPerPoint = 0.01f;  // e^(0.01) per point dragged down
  static constexpr float kPanStep = 0.05f;       // fraction of the distance per key press

  explicit ViewerControls(render::OrbitCamera& camera) : camera_(camera) {}

  ViewerAction key(platform::Key key, bool pressed);
  ViewerAction mouseButton(platform::MouseButton button, bool pressed, double x, double y);
  ViewerAction cursor(double x, double y);
  // A button is held from a press on the picture: the camera follows the pointer.
  bool dragging() const { return rotating_ || zooming_; }

 private:
  render::OrbitCamera& camera_;
  bool rotating_ = false;
  bool zooming_ = false;
  double lastX_ = 0.0;
  double lastY_ = 0.0;
};

}  // namespace ps::ui
