#pragma once
// Draws one frame: clears to black, feeds the shader contract's uniforms
// (render/shader_contract.h, shaders/README.md) and draws the chosen mesh.
// The window, the headless renderer and the tests all draw through here, so
// they agree pixel for pixel.
#include <functional>
#include <span>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec4.hpp>

#include "gl/program.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "render/render_target.h"
#include "render/scene_params.h"
#include "render/scene_textures.h"
#include "render/shader_contract.h"

namespace ps::render {

using UniformHook = std::function<void(const gl::Program&)>;

// One more object of a scene (a scene file's), drawn into the same frame
// after the inputs' own, with its own program, mesh, textures, model matrix,
// `frame` and uniform values.
struct ObjectDraw {
  const gl::Program& program;
  const GpuMesh& mesh;
  const SceneTextures& textures;
  glm::mat4 model{1.0f};
  int frame = 0;
  UniformHook uniforms = {};
};

// A frame and its first object (the only one, but for a scene file's).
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
  // The contract's `frame`: frames drawn since the program was built (the
  // window counts them), a sequence frame's index, 0 for a still.
  int frame = 0;
  // The contract's `mouse` (render/shader_mouse.h), in target pixels.
  glm::vec4 mouse{0.0f};
  // The contract's `resolution`; 0 means the target's size. A tile passes the
  // whole image's.
  glm::vec2 resolution{0.0f};
  // The bottom-left corner of the target in the whole image, in pixels, for
  // gl_FragCoord (render/shader_contract.h, kTileOriginUniform); 0 unless a
  // tile of a larger image.
  glm::vec2 tileOrigin{0.0f};
  // The first object's model matrix: the identity for the command line's mesh.
  glm::mat4 model{1.0f};
  // The scene's further objects, drawn in order after the first; they must
  // outlive the draw.
  std::span<const ObjectDraw> more = {};
  // Called after each object's draw with its index (0: the first), for a
  // caller that times the objects one by one (the watchdog's frames).
  std::function<void(std::size_t)> afterObject = {};
};

// The Program rows' values for the camera at the given aspect ratio; the
// rest of FrameValues (frame, resolution, mouse) is the caller's.
FrameValues cameraFrameValues(const OrbitCamera& camera, float time, float aspect,
                              const glm::mat4& clipTransform = glm::mat4(1.0f));

// Binds the target, clears it and sets the state every object is drawn
// with (depth test, no culling, no blending). drawFrame starts here, and so
// does the warm-up draw (render/warm_up.h), so that the driver sees the
// state of a frame in both.
void prepareTarget(const RenderTarget& target, const glm::vec4& clearColor);

// Draws into the target and resolves it, ready to read or present: the
// first object, then in.more. For each object each uniform is set once: the contract's Program rows from the inputs, then
// the uniforms the user sets by userUniforms (the uniform table, with the
// program bound), or, without one, the contract's User rows from in.params.
void drawFrame(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms = {});

// Rows [first, end) of the target, GL's order (row 0 at the bottom).
struct RowRange {
  int first = 0, end = 0;
};

// drawFrame for those rows alone: the scissor holds the clear and the draw
// to them, and only they are resolved, so a frame drawn band by band equals
// the frame drawn whole, pixel for pixel. The window draws a slow scene so,
// a band a UI frame (ui/scene_view.h), where one whole frame would stall
// the UI. Every band draws the whole mesh: the scissor saves only the
// pixels' work.
void drawFrameRows(const FrameInputs& in, const RenderTarget& target, const UniformHook& userUniforms, RowRange rows);

}  // namespace ps::render
