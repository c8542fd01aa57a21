#include "render/scene_renderer.h"

namespace ps::render {

FrameValues cameraFrameValues(const OrbitCamera& camera, float time, float aspect, const glm::mat4& clipTransform) {
  FrameValues v;
  // Every mesh is modelled in world units already (the teapot and an OBJ
  // file are scaled to the plane at load), so the model matrix is the identity.
  v.model = glm::mat4(1.0f);
  v.view = camera.view();
  v.projection = clipTransform * camera.projection(aspect);
  v.cameraPosition = camera.position();
  v.time = time;
  return v;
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
  const glm::vec2 targetSize(float(target.width()), float(target.height()));
  const float aspect = in.aspect > 0.0f ? in.aspect : targetSize.x / targetSize.y;
  FrameValues values = cameraFrameValues(in.camera, in.params.time, aspect, in.clipTransform);
  values.frame = in.frame;
  values.mouse = in.mouse;
  values.tileOrigin = in.tileOrigin;
  values.resolution = in.resolution.x > 0.0f && in.resolution.y > 0.0f ? in.resolution : targetSize;
  setProgramUniforms(in.program, values);
  if (userUniforms) {
    userUniforms(in.program);
  } else {
    setUserUniformsFromParams(in.program, in.params);
  }
  in.textures.normalMap.bind(kNormalMapUnit);
  in.textures.lightProbe.bind(kLightProbeUnit);
  // After the user's values, so that a sampler always reads its own slot.
  for (std::size_t i = 0; i < in.textures.user.size(); ++i) {
    const BoundTexture& slot = in.textures.user[i];
    const int unit = kFirstUserTextureUnit + int(i);
    if (slot.texture != nullptr) slot.texture->bind(unit);
    in.program.set(slot.uniform, unit);
  }
  in.mesh.draw();
  glUseProgram(0);
  target.resolve();
}

}  // namespace ps::render
