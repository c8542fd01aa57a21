#include "render/camera.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace ps::render {

void OrbitCamera::orbit(float deltaYaw, float deltaPitch) {
  pose_.yaw = std::remainder(pose_.yaw + deltaYaw, 2.0f * 3.14159265f);
  pose_.pitch = std::clamp(pose_.pitch + deltaPitch, -kMaxPitch, kMaxPitch);
}

void OrbitCamera::zoom(float factor) {
  if (!(factor > 0.0f)) return;  // also rejects NaN from a degenerate drag
  pose_.distance = std::clamp(pose_.distance * factor, kMinDistance, kMaxDistance);
}

void OrbitCamera::pan(float r, float u) { pose_.target += right() * r + up() * u; }

glm::vec3 OrbitCamera::forward() const {
  // yaw 0, pitch p: the camera sits on +z, raised by p, looking back at the target.
  const float c = std::cos(pose_.pitch);
  return -glm::vec3(std::sin(pose_.yaw) * c, std::sin(pose_.pitch), std::cos(pose_.yaw) * c);
}

glm::vec3 OrbitCamera::position() const { return pose_.target - forward() * pose_.distance; }

glm::vec3 OrbitCamera::right() const { return glm::normalize(glm::cross(forward(), glm::vec3(0, 1, 0))); }

glm::vec3 OrbitCamera::up() const { return glm::cross(right(), forward()); }

glm::mat4 OrbitCamera::view() const { return glm::lookAt(position(), pose_.target, up()); }

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(fovY, aspect > 0.0f ? aspect : 1.0f, nearPlane, farPlane);
}

OrbitCamera cameraOf(const SceneState& scene) {
  OrbitCamera camera(scene.camera);
  camera.fovY = scene.lens.fovY;
  camera.nearPlane = scene.lens.nearPlane;
  camera.farPlane = scene.lens.farPlane;
  return camera;
}

void storeCamera(SceneState& scene, const OrbitCamera& camera) {
  scene.camera = camera.pose();
  scene.lens = {camera.fovY, camera.nearPlane, camera.farPlane};
}

}  // namespace ps::render
