#include "render/warm_up.h"

#include <algorithm>

#include "render/scene_renderer.h"
#include "render/shader_contract.h"

namespace ps::render {

WarmUpState warmUpStateOf(const GpuMesh& mesh, const SceneTextures& textures, TargetColour colour, int samples) {
  WarmUpState s;
  s.colour = colour;
  s.samples = samples;
  s.vertices = mesh.vertexBuffer();
  s.indices = mesh.indexBuffer();
  s.indexCount = mesh.indexCount();
  s.textures.push_back({kNormalMapUnit, textures.normalMap.id(), {}});
  s.textures.push_back({kLightProbeUnit, textures.lightProbe.id(), {}});
  for (std::size_t i = 0; i < textures.user.size(); ++i) {
    const BoundTexture& slot = textures.user[i];
    s.textures.push_back({kFirstUserTextureUnit + int(i), slot.texture != nullptr ? slot.texture->id() : 0u,
                          slot.uniform});
  }
  return s;
}

bool warmUpDraw(const gl::Program& program, const WarmUpState& state) {
  // The driver's code does not depend on the size: 4x4 costs least.
  auto target = RenderTarget::create(4, 4, state.samples, state.colour);
  if (!target) return false;
  prepareTarget(*target, glm::vec4(0.0f));
  program.use();
  // The contract's samplers get their units here, as in every frame.
  setProgramUniforms(program, cameraFrameValues(OrbitCamera{}, 0.0f, 1.0f));
  for (const WarmUpState::Unit& u : state.textures) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u.unit));
    // A name the render thread deleted meanwhile is not bound: the warm-up
    // then misses the window's key, and the window compiles as before.
    glBindTexture(GL_TEXTURE_2D, glIsTexture(u.texture) == GL_TRUE ? u.texture : 0u);
    if (!u.sampler.empty()) program.set(u.sampler, u.unit);
  }
  // Vertex arrays are not shared: one of this context's own, over the shared buffers.
  auto vao = gl::VertexArray::create();
  vao.bind();
  if (state.vertices != 0 && glIsBuffer(state.vertices) == GL_TRUE && glIsBuffer(state.indices) == GL_TRUE) {
    glBindBuffer(GL_ARRAY_BUFFER, state.vertices);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, state.indices);
    bindContractLayout();
    glDrawElements(GL_TRIANGLES, GLsizei(std::min<std::size_t>(3, state.indexCount)), GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
  glBindBuffer(GL_ARRAY_BUFFER, 0);
  glUseProgram(0);
  // A binding here would keep the render thread's texture alive after it
  // deletes it (a reloaded image), until the next warm-up.
  for (const WarmUpState::Unit& u : state.textures) {
    glActiveTexture(GLenum(GL_TEXTURE0 + u.unit));
    glBindTexture(GL_TEXTURE_2D, 0);
  }
  glActiveTexture(GL_TEXTURE0);
  glFinish();
  return true;
}

std::function<void(const gl::Program&)> warmUpWith(WarmUpState state) {
  return [state = std::move(state)](const gl::Program& program) { (void)warmUpDraw(program, state); };
}

}  // namespace ps::render
