#pragma once
// The water normal map: ripples from a few drops, from an analytic height
// field so that the normals are exact rather than finite differences.
//
// Coordinates: u to the right, v UP the image, both in tile widths; pixel
// (col, row) samples u = (col+0.5)/size, v = 1 - (row+0.5)/size. The height
// field is periodic with period 1 in u and v, so the map tiles seamlessly.
#include "base/result.h"
#include "base/image.h"

#include <glm/vec2.hpp>

#include <filesystem>

namespace ps::io {

struct NormalMapSettings {
  int size = 512;         // width and height in pixels, 1..16384
  int rings = 10;         // wave crests between the main drop and the tile's edge
  float strength = 0.5f;  // peak slope of the main drop's ripples (tan of the tilt)
  int sources = 3;        // drops: 1 is a single centred one, up to 4
  float falloff = 0.35f;  // distance (tile widths) over which ripples die down to 1/e
};

// Height H(u, v) in tile widths, and its gradient (dH/du, dH/dv).
float rippleHeight(const NormalMapSettings& settings, glm::vec2 uv);
glm::vec2 rippleGradient(const NormalMapSettings& settings, glm::vec2 uv);

// A size x size RGB tangent-space normal map, RGB = n*0.5 + 0.5 with
// n = normalize(-dH/du, -dH/dv, 1): blue is up, and green is +v, i.e. up the
// image (the OpenGL convention). Settings out of range are asserted.
ps::Image makeRippleNormalMap(const NormalMapSettings& settings);

// Writes the map in the format of `out`'s extension (8-bit for png), after
// checking the settings; errors name the file.
Status writeNormalMapFile(const std::filesystem::path& out, const NormalMapSettings& settings);

}  // namespace ps::io
