#include "render/obj_mesh.h"

#include <tiny_obj_loader.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>

#include <glm/geometric.hpp>

#include "render/mesh_fit.h"
#include "render/mesh_frames.h"

namespace ps::render {

namespace {

// tinyobjloader's messages end in newlines and sometimes in a stray '.'.
std::string firstLine(const std::string& message) {
  std::string out = message.substr(0, message.find('\n'));
  while (!out.empty() && (out.back() == ' ' || out.back() == '\r')) out.pop_back();
  return out;
}

// A corner's (position, uv, normal) indices; -1 where the corner has none.
struct CornerKey {
  int v, vt, vn;
  bool operator==(const CornerKey&) const = default;
};

struct CornerHash {
  std::size_t operator()(const CornerKey& k) const {
    std::uint64_t h = std::uint32_t(k.v);
    h = h * 0x9E3779B97F4A7C15ull ^ std::uint32_t(k.vt);
    h = h * 0x9E3779B97F4A7C15ull ^ std::uint32_t(k.vn);
    return std::size_t(h ^ (h >> 29));
  }
};

struct Builder {
  explicit Builder(const tinyobj::attrib_t& a) : attrib(a) {}
  const tinyobj::attrib_t& attrib;
  MeshData mesh;
  std::vector<std::size_t> positionOf;  // the OBJ position each vertex sits at
  std::vector<bool> needsNormal;
  std::unordered_map<CornerKey, std::uint32_t, CornerHash> seen;  // (v, vt, vn) -> vertex
  bool anyUv = false;

  // A corner's vertex, made once per distinct (position, uv, normal).
  bool corner(const tinyobj::index_t& i, std::uint32_t& out) {
    const auto in = [](int index, std::size_t size, int stride) {
      return index >= 0 && std::size_t(index) * std::size_t(stride) + std::size_t(stride) <= size;
    };
    if (!in(i.vertex_index, attrib.vertices.size(), 3)) return false;
    const bool hasUv = in(i.texcoord_index, attrib.texcoords.size(), 2);
    const bool hasNormal = in(i.normal_index, attrib.normals.size(), 3);
    const CornerKey key{i.vertex_index, hasUv ? i.texcoord_index : -1, hasNormal ? i.normal_index : -1};
    if (const auto it = seen.find(key); it != seen.end()) {
      out = it->second;
      return true;
    }
    Vertex v;
    const std::size_t p = std::size_t(i.vertex_index) * 3;
    v.position = {attrib.vertices[p], attrib.vertices[p + 1], attrib.vertices[p + 2]};
    if (hasUv) {
      const std::size_t t = std::size_t(i.texcoord_index) * 2;
      v.uv = {attrib.texcoords[t], attrib.texcoords[t + 1]};
      anyUv = true;
    }
    bool made = !hasNormal;
    if (hasNormal) {
      const std::size_t n = std::size_t(i.normal_index) * 3;
      const glm::vec3 normal(attrib.normals[n], attrib.normals[n + 1], attrib.normals[n + 2]);
      const float length = glm::length(normal);
      made = !(length > 0.0f && std::isfinite(length));  // a zero normal is made like a missing one
      if (!made) v.normal = normal / length;
    }
    out = std::uint32_t(mesh.vertices.size());
    mesh.vertices.push_back(v);
    positionOf.push_back(std::size_t(i.vertex_index));
    needsNormal.push_back(made);
    seen.emplace(key, out);
    return true;
  }
};

}  // namespace

Result<ObjMesh> parseObj(std::string_view text, const std::string& name, const ObjOptions& options) {
  auto counts = scanObj(text, name, options.limits);
  if (!counts) return fail(counts.error());

  tinyobj::attrib_t attrib;
  std::vector<tinyobj::shape_t> shapes;
  std::vector<tinyobj::material_t> materials;
  std::string warn, err;
  std::istringstream in{std::string(text)};
  // No material reader: an mtllib line opens no file.
  const bool ok = tinyobj::LoadObj(&attrib, &shapes, &materials, &warn, &err, &in, nullptr, true, false);
  if (!ok || !err.empty()) return fail(name + ": " + (err.empty() ? "tinyobjloader could not read it" : firstLine(err)));

  // The scan checked every number, but tinyobjloader tokenises on its own;
  // should the two ever read a line differently, no infinity gets through.
  const auto finite = [](const std::vector<tinyobj::real_t>& values) {
    return std::all_of(values.begin(), values.end(), [](tinyobj::real_t x) { return std::isfinite(x); });
  };
  if (!finite(attrib.vertices) || !finite(attrib.normals) || !finite(attrib.texcoords))
    return fail(name + ": tinyobjloader read a number that is not finite; check the v, vt and vn lines");

  Builder b(attrib);
  b.mesh.vertices.reserve(std::min<std::size_t>(counts->triangles * 3, counts->positions * 4 + 16));
  b.mesh.indices.reserve(counts->triangles * 3);
  for (const tinyobj::shape_t& shape : shapes) {
    for (std::size_t k = 0; k + 2 < shape.mesh.indices.size(); k += 3) {
      std::uint32_t v[3];
      for (int c = 0; c < 3; ++c)
        if (!b.corner(shape.mesh.indices[k + std::size_t(c)], v[c]))
          return fail(name + ": a face names a position the file does not have");
      b.mesh.indices.insert(b.mesh.indices.end(), {v[0], v[1], v[2]});
    }
  }
  if (b.mesh.indices.empty()) return fail(name + ": no face has three corners in different places");

  ObjMesh out;
  setSmoothNormals(b.mesh, b.positionOf, b.needsNormal);
  if (b.anyUv) {
    if (counts->cornersWithoutUv > 0)
      out.warnings.push_back(name + ": " + std::to_string(counts->cornersWithoutUv) +
                             " face corners have no uv (vt); they get uv (0, 0)");
    setUvTangents(b.mesh);
  } else {
    out.warnings.push_back(name + ": no uvs (vt lines): uv is (0, 0) everywhere and tangents come from a "
                                  "fallback frame, so normal maps will not line up");
    for (Vertex& v : b.mesh.vertices) v.tangent = fallbackTangent(v.normal);
  }
  if (options.fit && !fitToPlane(b.mesh.vertices))
    return fail(name + ": all its positions are in one place; there is nothing to scale to the plane's size");
  out.mesh = std::move(b.mesh);
  return out;
}

}  // namespace ps::render
