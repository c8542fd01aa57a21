#include "render/mesh_fit.h"

#include <limits>

#include <glm/common.hpp>

namespace ps::render {

bool fitToPlane(std::vector<Vertex>& vertices) {
  // In double: the extent of positions near the float limit (-3e38 to 3e38)
  // overflows a float, and an infinite extent scales everything to NaN.
  glm::dvec3 lo(std::numeric_limits<double>::max());
  glm::dvec3 hi(std::numeric_limits<double>::lowest());
  for (const Vertex& vertex : vertices) {
    lo = glm::min(lo, glm::dvec3(vertex.position));
    hi = glm::max(hi, glm::dvec3(vertex.position));
  }
  const glm::dvec3 size = hi - lo;
  const double largest = glm::max(size.x, glm::max(size.y, size.z));
  if (vertices.empty() || !(largest > 0.0)) return false;
  const glm::dvec3 centre = 0.5 * (lo + hi);
  const double scale = 2.0 * double(kPlaneHalfSize) / largest;
  for (Vertex& vertex : vertices) vertex.position = glm::vec3((glm::dvec3(vertex.position) - centre) * scale);
  return true;
}

}  // namespace ps::render
