#pragma once
// The built-in meshes besides the plane and the teapot, each sized like
// them: its largest extent is 2 * kPlaneHalfSize, centred on the origin.
// Every one has unit normals, uvs in [0, 1] and tangents along +u with
// w = +1 (B = cross(N, T.xyz) * T.w points along +v); triangles are
// counter-clockwise seen from outside.
#include "render/mesh_data.h"

namespace ps::render {

// The quad of a fragment shader alone: (x, y, 0) for x, y in [-1, 1], so
// that shaders/quad.vert can take the positions as clip space. Normal
// (0, 0, 1), uv = (position.xy + 1) / 2, tangent (1, 0, 0, 1). With an
// ordinary vertex shader it is a square in the xy plane facing +z.
MeshData makeQuad();

// A uv sphere of radius kPlaneHalfSize: u = longitude (0 at +x, growing
// towards -z, i.e. counter-clockwise seen from above), v = 0 at the south
// pole to 1 at the north pole. Normals are exactly radial; the seam at
// u = 0 / 1 has two vertices at each place, one for each uv. The poles'
// degenerate triangles are left out.
MeshData makeSphere(int longitudeSegments = 64, int latitudeSegments = 32);

// A cube of side 2 * kPlaneHalfSize, each face its own segments x segments
// grid with a flat normal and its own 0..1 uv square, upright (v along +y)
// on the four sides; the top's v runs towards -z as the plane's does.
MeshData makeCube(int segments = 16);

// A torus around the y axis, its tube radius 0.3 and ring radius 0.7 times
// kPlaneHalfSize (1 across the outside): u around the ring (as the
// sphere's longitude), v around the tube starting outwards.
MeshData makeTorus(int ringSegments = 64, int tubeSegments = 32);

}  // namespace ps::render
