#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/scene_file.h"

namespace ps::scene {

glm::mat4 modelMatrix(const Transform& t) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), t.translate);
  m = glm::rotate(m, glm::radians(t.rotateDegrees.z), glm::vec3(0.0f, 0.0f, 1.0f));
  m = glm::rotate(m, glm::radians(t.rotateDegrees.y), glm::vec3(0.0f, 1.0f, 0.0f));
  m = glm::rotate(m, glm::radians(t.rotateDegrees.x), glm::vec3(1.0f, 0.0f, 0.0f));
  return glm::scale(m, t.scale);
}

namespace {
constexpr double kRadiansPerDegree = 0.017453292519943295;
}

CameraPose cameraPose(const SceneCamera& c) {
  return {c.target, c.distance, float(c.yawDegrees * kRadiansPerDegree), float(c.pitchDegrees * kRadiansPerDegree)};
}

Lens lensOf(const SceneCamera& c) { return {float(c.fovDegrees * kRadiansPerDegree), c.nearPlane, c.farPlane}; }

// Degrees kept to four decimals where that is the same angle to a float, so
// a camera at 30 degrees is saved as 30 and not 29.9999992.
SceneCamera sceneCameraOf(const CameraPose& pose, const Lens& lens) {
  const auto degrees = [](float radians) {
    const double d = double(radians) / kRadiansPerDegree;
    const float rounded = float(std::round(d * 1e4) / 1e4);
    return float(rounded * kRadiansPerDegree) == radians ? rounded : float(d);
  };
  return {pose.target, pose.distance, degrees(pose.yaw), degrees(pose.pitch), degrees(lens.fovY), lens.nearPlane,
          lens.farPlane};
}

const SceneObject* SceneFile::find(std::string_view name) const {
  for (const SceneObject& o : objects)
    if (o.name == name) return &o;
  return nullptr;
}

}  // namespace ps::scene
