#pragma once
// The viewer's orbit camera: it circles a target point at a distance, so the
// object seems to turn under a left-drag while the light stays put in the
// world. Right-drag changes the distance, the arrow keys slide the target
// (and the camera with it) across the view plane.
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include "base/scene_state.h"

namespace ps::render {

// The pose is plain data shared with the scene value (base/scene_state.h).
using CameraPose = ps::CameraPose;

class OrbitCamera {
 public:
  static constexpr float kMinDistance = 0.2f;
  static constexpr float kMaxDistance = 50.0f;
  static constexpr float kMaxPitch = 1.55f;  // just short of straight down/up, where yaw degenerates

  OrbitCamera() = default;
  explicit OrbitCamera(const CameraPose& home) : home_(home), pose_(home) {}

  void reset() { pose_ = home_; }
  void orbit(float deltaYaw, float deltaPitch);
  // factor > 1 moves away; the distance stays within [kMinDistance, kMaxDistance].
  void zoom(float factor);
  // Moves the target along the camera's right and up axes, in world units.
  void pan(float right, float up);

  const CameraPose& pose() const { return pose_; }
  glm::vec3 position() const;
  glm::vec3 forward() const;  // unit, from the camera to the target
  glm::vec3 right() const;
  glm::vec3 up() const;
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  float fovY = Lens{}.fovY;  // 45 degrees
  float nearPlane = Lens{}.nearPlane;
  float farPlane = Lens{}.farPlane;

 private:
  CameraPose home_;
  CameraPose pose_;
};

// The scene value's camera as an OrbitCamera (its pose is also the home
// that reset() returns to), and an OrbitCamera's pose and lens back into it.
OrbitCamera cameraOf(const SceneState& scene);
void storeCamera(SceneState& scene, const OrbitCamera& camera);

}  // namespace ps::render
