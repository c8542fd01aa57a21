#pragma once
// Draws one frame: clears to black, feeds the shader contract's uniforms
// (shaders/README.md) and draws the chosen mesh. The window, the headless
// renderer and the tests all draw through here, so they agree pixel for pixel.
#include <functional>

#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "gl/program.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "render/render_target.h"
#include "render/scene_params.h"
#include "render/scene_textures.h"

namespace ps::render {

struct FrameInputs {
  const gl::Program& program;
  const GpuMesh& mesh;
  const OrbitCamera& camera;
  const SceneParams& params;
  const SceneTextures& textures;
  // Applied after the projection: a tile of a larger image (still_render.h)
  // scales and shifts clip space so that the tile fills the target.
  glm::mat4 clipTransform{1.0f};
  // The projection's aspect ratio; 0 means the target's width / height.
  float aspect = 0.0f;
  // Alpha 0 gives a transparent background for PNG and EXR exports.
  glm::vec4 clearColor{0.0f, 0.0f, 0.0f, 1.0f};
};

// Sets every uniform the contract names; ones the program lacks are skipped.
void applyUniforms(const gl::Program& program, const OrbitCamera& camera, const SceneParams& params, float aspect,
                   const glm::mat4& clipTransform = glm::mat4(1.0f));

using UniformHook = std::function<void(const gl::Program&)>;

// Draws into the target and resolves it, ready to read or present.
// userUniforms, if set, runs after the contract's uniforms (with the program
// bound), so the user's values from the Uniforms panel win.
void drawFrame(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms = {});

}  // namespace ps::render
