#include "render/scene_renderer.h"

#include <cassert>

#include "render/fixed_function.h"

namespace ps::render {

FrameValues cameraFrameValues(const OrbitCamera& camera, float time, float aspect, const glm::mat4& clipTransform) {
  FrameValues v;
  // Every mesh is modelled in world units already (the teapot and an OBJ
  // file are scaled to the plane at load), so the model matrix is the
  // identity; drawFrame sets each scene object's own.
  v.model = glm::mat4(1.0f);
  v.view = camera.view();
  v.projection = clipTransform * camera.projection(aspect);
  v.cameraPosition = camera.position();
  v.time = time;
  return v;
}

namespace {

// One object: the contract's Program rows with its model matrix and frame,
// the user's values (or the contract's defaults), then the textures.
void drawObject(const ObjectDraw& o, FrameValues values, const SceneParams& params) {
  o.program.use();
  values.model = o.model;
  values.frame = o.frame;
  setProgramUniforms(o.program, values);
  if (o.uniforms) {
    o.uniforms(o.program);
  } else {
    setUserUniformsFromParams(o.program, params);
  }
  o.textures.normalMap.bind(kNormalMapUnit);
  o.textures.lightProbe.bind(kLightProbeUnit);
  // After the user's values, so that a sampler always reads its own slot.
  for (std::size_t i = 0; i < o.textures.user.size(); ++i) {
    const BoundTexture& slot = o.textures.user[i];
    const int unit = kFirstUserTextureUnit + int(i);
    if (slot.texture != nullptr) slot.texture->bind(unit);
    o.program.set(slot.uniform, unit);
  }
  if (o.program.readsFixedFunctionState()) feedFixedFunctionState(values, params);
  o.mesh.draw();
}

}  // namespace

void prepareTarget(const RenderTarget& target, const glm::vec4& clearColor) {
  target.bindForDrawing();
  glClearColor(clearColor.r, clearColor.g, clearColor.b, clearColor.a);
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
}

namespace {

void drawObjects(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms) {
  const glm::vec2 targetSize(float(target.width()), float(target.height()));
  const float aspect = in.aspect > 0.0f ? in.aspect : targetSize.x / targetSize.y;
  FrameValues values = cameraFrameValues(in.camera, in.params.time, aspect, in.clipTransform);
  values.mouse = in.mouse;
  values.tileOrigin = in.tileOrigin;
  values.resolution = in.resolution.x > 0.0f && in.resolution.y > 0.0f ? in.resolution : targetSize;
  drawObject({in.program, in.mesh, in.textures, in.model, in.frame, userUniforms}, values, in.params);
  if (in.afterObject) in.afterObject(0);
  for (std::size_t i = 0; i < in.more.size(); ++i) {
    drawObject(in.more[i], values, in.params);
    if (in.afterObject) in.afterObject(i + 1);
  }
  glUseProgram(0);
}

}  // namespace

void drawFrame(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms) {
  prepareTarget(target, in.clearColor);
  drawObjects(in, target, userUniforms);
  target.resolve();
}

void drawFrameRows(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms, RowRange rows) {
  assert(rows.first >= 0 && rows.first < rows.end && rows.end <= target.height());
  glEnable(GL_SCISSOR_TEST);
  glScissor(0, rows.first, target.width(), rows.end - rows.first);
  prepareTarget(target, in.clearColor);
  drawObjects(in, target, userUniforms);
  glDisable(GL_SCISSOR_TEST);
  target.resolveRows(rows.first, rows.end);
}

}  // namespace ps::render
