#pragma once
// Normals and tangents for meshes that come without them (OBJ files).
//
// Tangents follow MikkTSpace's idea, per vertex: every triangle's dP/du and
// dP/dv (from its positions and uvs) are added to its three corners,
// weighted by the corner's angle; at each vertex the sum of dP/du is made
// perpendicular to the normal (Gram-Schmidt) and unit, and w is the sign of
// the frame: +1 when cross(N, T) points along the summed dP/dv, -1 where the
// uvs are mirrored. So B = cross(N, T.xyz) * T.w points along +v, as the
// shader contract says. Unlike MikkTSpace, vertices are not split where
// their triangles disagree; a vertex the OBJ file shares between mirrored
// halves gets an average.
#include <cstddef>
#include <vector>

#include "render/mesh_data.h"

namespace ps::render {

// Area-weighted smooth normals: each triangle's cross product (twice its
// area, in the direction its counter-clockwise winding faces) added to the
// positions of its corners. `positionOf[i]` says which position vertex i
// shares (OBJ's position index), so that vertices with different uvs at one
// place get one normal. Sets the normal of every vertex with needsNormal[i];
// a vertex of no triangle with area gets (0, 1, 0).
void setSmoothNormals(MeshData& mesh, const std::vector<std::size_t>& positionOf,
                      const std::vector<bool>& needsNormal);

// Tangents from the uv layout, as above; a vertex whose triangles have no uv
// area gets fallbackTangent's.
void setUvTangents(MeshData& mesh);

// A unit tangent perpendicular to n, w = +1, for meshes without uvs: +x made
// perpendicular to n, or +z where n is (nearly) along x.
glm::vec4 fallbackTangent(const glm::vec3& n);

}  // namespace ps::render
