#pragma once
// A MeshData uploaded to the GPU, with the attribute layout of the shader
// contract (0 position, 1 normal, 2 uv, 3 tangent).
#include <cstdint>

#include "gl/buffer.h"
#include "render/mesh_data.h"

namespace ps::render {

inline constexpr GLuint kAttribPosition = 0;
inline constexpr GLuint kAttribNormal = 1;
inline constexpr GLuint kAttribUv = 2;
inline constexpr GLuint kAttribTangent = 3;

// Points the bound vertex array's attributes at the bound GL_ARRAY_BUFFER,
// laid out as MeshData's Vertex. Each GpuMesh does it for its own vertex
// array; a context that shares the buffers but not the vertex array (a
// worker's, render/warm_up.h) does it for one of its own.
void bindContractLayout();

class GpuMesh {
 public:
  static GpuMesh upload(const MeshData& mesh);
  // mode GL_TRIANGLES for shading; GL_POINTS draws each vertex once, which
  // transform-feedback tests use to read back per-vertex results.
  void draw(GLenum mode = GL_TRIANGLES) const;
  std::size_t vertexCount() const { return vertexCount_; }
  std::size_t indexCount() const { return indexCount_; }
  // The buffers' GL names (the indices are GL_UNSIGNED_INT), for a context
  // of the same share group.
  GLuint vertexBuffer() const { return vertices_.id(); }
  GLuint indexBuffer() const { return indices_.id(); }

 private:
  gl::VertexArray vao_;
  gl::Buffer vertices_;
  gl::Buffer indices_;
  std::size_t vertexCount_ = 0;
  std::size_t indexCount_ = 0;
};

}  // namespace ps::render
