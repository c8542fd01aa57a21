#include "render/fixed_function.h"

#include <algorithm>

#include <glm/gtc/type_ptr.hpp>
#include <glm/vec4.hpp>

#include "gl/loader.h"

namespace ps::render {

void feedFixedFunctionState(const FrameValues& values, const SceneParams& params) {
  if (!gl::hasFixedFunctionState()) return;
  glMatrixMode(GL_PROJECTION);
  glLoadMatrixf(glm::value_ptr(values.projection));
  glMatrixMode(GL_MODELVIEW);
  glLoadMatrixf(glm::value_ptr(values.view));
  const auto rgba = [](const glm::vec3& c) { return glm::vec4(c, 1.0f); };
  const glm::vec4 position(params.light.position, 1.0f);
  glLightfv(GL_LIGHT0, GL_POSITION, glm::value_ptr(position));
  glLightfv(GL_LIGHT0, GL_AMBIENT, glm::value_ptr(rgba(params.light.ambient)));
  glLightfv(GL_LIGHT0, GL_DIFFUSE, glm::value_ptr(rgba(params.light.diffuse)));
  glLightfv(GL_LIGHT0, GL_SPECULAR, glm::value_ptr(rgba(params.light.specular)));
  const glm::vec4 none(0.0f, 0.0f, 0.0f, 1.0f);
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, glm::value_ptr(none));
  glLoadMatrixf(glm::value_ptr(values.view * values.model));
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, glm::value_ptr(rgba(params.material.ambient)));
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, glm::value_ptr(rgba(params.material.diffuse)));
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, glm::value_ptr(rgba(params.material.specular)));
  glMaterialfv(GL_FRONT_AND_BACK, GL_EMISSION, glm::value_ptr(none));
  // GL keeps a shininess within [0, 128] and refuses one outside it.
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, std::clamp(params.material.shininess, 0.0f, 128.0f));
}

}  // namespace ps::render
