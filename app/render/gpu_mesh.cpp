#include "render/gpu_mesh.h"

#include <cstddef>

#include "gl/loader.h"

namespace ps::render {

void bindContractLayout() {
  auto attribute = [](GLuint location, GLint size, std::size_t offset) {
    glEnableVertexAttribArray(location);
    glVertexAttribPointer(location, size, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<const void*>(offset));
  };
  attribute(kAttribPosition, 3, offsetof(Vertex, position));
  attribute(kAttribNormal, 3, offsetof(Vertex, normal));
  attribute(kAttribUv, 2, offsetof(Vertex, uv));
  attribute(kAttribTangent, 4, offsetof(Vertex, tangent));
  // A compatibility-profile context also gives the same data to a course
  // shader's gl_Vertex, gl_Normal and gl_MultiTexCoord0 (render/fixed_function.h);
  // a core one has no such arrays.
  if (gl::hasFixedFunctionState()) {
    const auto at = [](std::size_t offset) { return reinterpret_cast<const void*>(offset); };
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), at(offsetof(Vertex, position)));
    glEnableClientState(GL_NORMAL_ARRAY);
    glNormalPointer(GL_FLOAT, sizeof(Vertex), at(offsetof(Vertex, normal)));
    glClientActiveTexture(GL_TEXTURE0);
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, sizeof(Vertex), at(offsetof(Vertex, uv)));
  }
}

GpuMesh GpuMesh::upload(const MeshData& mesh) {
  GpuMesh m;
  m.vao_ = gl::VertexArray::create();
  m.vertices_ = gl::Buffer::create();
  m.indices_ = gl::Buffer::create();
  m.vertexCount_ = mesh.vertices.size();
  m.indexCount_ = mesh.indices.size();

  m.vao_.bind();
  m.vertices_.upload(GL_ARRAY_BUFFER, mesh.vertices.data(), mesh.vertices.size() * sizeof(Vertex), GL_STATIC_DRAW);
  // The element buffer binding is VAO state, so it is recorded here.
  m.indices_.upload(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.data(), mesh.indices.size() * sizeof(std::uint32_t),
                    GL_STATIC_DRAW);
  bindContractLayout();
  glBindVertexArray(0);
  return m;
}

void GpuMesh::draw(GLenum mode) const {
  vao_.bind();
  if (mode == GL_POINTS) {
    glDrawArrays(GL_POINTS, 0, GLsizei(vertexCount_));
  } else {
    glDrawElements(mode, GLsizei(indexCount_), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

}  // namespace ps::render
