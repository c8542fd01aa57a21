#include "render/scene_renderer.h"

#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

namespace ps::render {

void applyUniforms(const gl::Program& program, const OrbitCamera& camera, const SceneParams& params, float aspect,
                   const glm::mat4& clipTransform) {
  // Both meshes are modelled in world units already (the teapot is scaled to
  // the plane at load), so the model matrix is the identity.
  const glm::mat4 model(1.0f);
  const glm::mat4 view = camera.view();
  const glm::mat4 projection = clipTransform * camera.projection(aspect);
  const glm::mat4 modelView = view * model;

  program.set("modelMatrix", model);
  program.set("viewMatrix", view);
  program.set("projectionMatrix", projection);
  program.set("modelViewMatrix", modelView);
  // Eye-space normals, as gl_NormalMatrix was.
  program.set("normalMatrix", glm::transpose(glm::inverse(glm::mat3(modelView))));
  program.set("mvp", projection * modelView);
  program.set("cameraPosition", camera.position());

  program.set("lightPosition", params.light.position);
  program.set("lightAmbient", params.light.ambient);
  program.set("lightDiffuse", params.light.diffuse);
  program.set("lightSpecular", params.light.specular);
  program.set("materialAmbient", params.material.ambient);
  program.set("materialDiffuse", params.material.diffuse);
  program.set("materialSpecular", params.material.specular);
  program.set("shininess", params.material.shininess);
  program.set("heightAmplitude", params.height.amplitude);
  program.set("heightFrequency", params.height.frequency);
  program.set("time", params.time);
  program.set("normalMap", kNormalMapUnit);
  program.set("lightProbe", kLightProbeUnit);
}

void drawFrame(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms) {
  target.bindForDrawing();
  glClearColor(in.clearColor.r, in.clearColor.g, in.clearColor.b, in.clearColor.a);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  // The plane is seen from both sides and the teapot's lid leaves gaps, so
  // nothing is culled.
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  glDisable(GL_FRAMEBUFFER_SRGB);
  if (target.samples() > 0) glEnable(GL_MULTISAMPLE);

  in.program.use();
  const float aspect = in.aspect > 0.0f ? in.aspect : float(target.width()) / float(target.height());
  applyUniforms(in.program, in.camera, in.params, aspect, in.clipTransform);
  if (userUniforms) userUniforms(in.program);
  in.textures.normalMap.bind(kNormalMapUnit);
  in.textures.lightProbe.bind(kLightProbeUnit);
  in.mesh.draw();
  glUseProgram(0);
  target.resolve();
}

}  // namespace ps::render
