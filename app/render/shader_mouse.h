#pragma once
// The contract's `mouse` uniform, as Shadertoy's iMouse: positions in
// target pixels from the bottom-left corner (where gl_FragCoord counts from).
//   held:     (x, y, px, py): xy the cursor, pxy where the button went down
//   released: (x, y, -px, -py): xy where it last was while held
//   never pressed: all 0
// The window feeds it the left button over the viewport; headless draws
// leave it at 0. No window or GL here.
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

namespace ps::render {

class ShaderMouse {
 public:
  void press(glm::vec2 at);
  // Counts only while the button is held.
  void move(glm::vec2 to);
  void release();

  bool held() const { return held_; }
  glm::vec4 value() const;

 private:
  bool held_ = false;
  glm::vec2 position_{0.0f};
  glm::vec2 pressedAt_{0.0f};
};

}  // namespace ps::render
