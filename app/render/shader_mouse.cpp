#include "render/shader_mouse.h"

namespace ps::render {

void ShaderMouse::press(glm::vec2 at) {
  held_ = true;
  position_ = at;
  pressedAt_ = at;
}

void ShaderMouse::move(glm::vec2 to) {
  if (held_) position_ = to;
}

void ShaderMouse::release() { held_ = false; }

glm::vec4 ShaderMouse::value() const {
  // The sign of zw is how a shader tells a held button from a released one.
  const glm::vec2 pressed = held_ ? pressedAt_ : -pressedAt_;
  return {position_.x, position_.y, pressed.x, pressed.y};
}

}  // namespace ps::render
