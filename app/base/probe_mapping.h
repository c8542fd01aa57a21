#pragma once
// Direction <-> image-coordinate mappings for environment images.
//
// Conventions shared by both mappings:
//   * Directions are in the probe frame: y is up, the probe camera sits on +z
//     and looks down -z, so c = (0,0,1) is the direction to the camera.
//   * A direction d is the direction light arrives FROM (for a mirror, the
//     reflected view ray). It need not be normalised on input.
//   * uv = (0,0) is the bottom-left corner of the image, u grows to the right,
//     v grows UP; image row 0 (the top row) is v = 1. Pixel (x, y) of a WxH
//     image has its centre at u = (x+0.5)/W, v = 1 - (y+0.5)/H.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <optional>

namespace ps {

// Mirror-ball probe, photographed orthographically from +z. The direction d
// is reflected to the camera by the ball point whose normal is
// n = normalize(d + c); that point's image position is uv = n.xy*0.5 + 0.5.
// d = c lands at the centre (0.5, 0.5); d = -c is the whole rim, for which
// this returns the top of the rim (0.5, 1). The zero vector also gives that.
glm::vec2 directionToProbeUv(glm::vec3 d);

// Inverse of directionToProbeUv: the unit direction seen at uv, or nullopt
// outside the ball's disc (|2uv-1| > 1). On the rim it returns -c.
std::optional<glm::vec3> probeUvToDirection(glm::vec2 uv);

// Equirectangular (latitude-longitude) map:
//   u = longitude: u = 0.5 is the direction -z (where the probe camera looks),
//       u = 0.75 is +x, u = 0.25 is -x, and u = 0 and u = 1 are both +z (the
//       seam is behind the camera). Seen from the inside, the image is not
//       mirrored: turning right from -z (towards +x) moves right in the image.
//   v = latitude: v = 1 is straight up (+y), v = 0.5 the horizon, v = 0 down.
// The image centre (0.5, 0.5) is therefore -z. Returned u is in [0, 1).
glm::vec2 directionToEquirectUv(glm::vec3 d);

// Inverse of directionToEquirectUv; u wraps (any real u works), v is clamped
// to [0, 1]. The result is a unit vector.
glm::vec3 equirectUvToDirection(glm::vec2 uv);

}  // namespace ps
