#include "render/mesh_fit.h"

#include <limits>

#include <glm/common.hpp>

namespace ps::render {

bool fitToPlane(std::vector<Vertex>& vertices) {
  glm::vec3 lo(std::numeric_limits<float>::max());
  glm::vec3 hi(std::numeric_limits<float>::lowest());
  for (const Vertex& vertex : vertices) {
    lo = glm::min(lo, vertex.position);
    hi = glm::max(hi, vertex.position);
  }
  const glm::vec3 size = hi - lo;
  const float largest = glm::max(size.x, glm::max(size.y, size.z));
  if (vertices.empty() || !(largest > 0.0f)) return false;
  const glm::vec3 centre = 0.5f * (lo + hi);
  const float scale = 2.0f * kPlaneHalfSize / largest;
  for (Vertex& vertex : vertices) vertex.position = (vertex.position - centre) * scale;
  return true;
}

}  // namespace ps::render
