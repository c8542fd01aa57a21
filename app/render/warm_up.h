#pragma once
// One small draw with a program that was just linked, on a worker's context
// (shader/build_worker.h), before the window draws with it.
//
// Why: a driver does part of its compiling at the first draw, for the state
// it draws with. llvmpipe generates the machine code of both stages there
// (80 to 100 ms for phong.frag, bench/README.md), and its code is per
// context. Drawn once on the worker with the window's state (the same target
// format and samples, the same textures on the same units, the same vertex
// layout), that code lands in Mesa's shader cache under the key the window's
// draw looks up, so the window's first frame with the program loads it
// instead of generating it. Without the cache (turned off, or no HOME) the
// warm-up does nothing for llvmpipe and costs the worker one draw.
//
// The state is plain GL names, taken on the render thread when the build is
// queued: the worker reads no object of the render thread's.
#include <functional>
#include <string>
#include <vector>

#include "gl/program.h"
#include "render/gpu_mesh.h"
#include "render/render_target.h"
#include "render/scene_textures.h"

namespace ps::render {

struct WarmUpState {
  TargetColour colour = TargetColour::Float16;
  int samples = 0;
  // The mesh's buffers (GpuMesh); 0 draws nothing and only binds the rest.
  GLuint vertices = 0;
  GLuint indices = 0;
  std::size_t indexCount = 0;
  struct Unit {
    int unit = 0;
    GLuint texture = 0;
    std::string sampler;  // a user texture slot's uniform; empty for the contract's two
  };
  std::vector<Unit> textures;
};

// What drawFrame binds for an object with this mesh and these textures, into
// a target of this format.
WarmUpState warmUpStateOf(const GpuMesh& mesh, const SceneTextures& textures, TargetColour colour, int samples);

// Draws one triangle of the mesh with the program into a small target of its
// own, and waits for it. On a context of the render thread's share group;
// false (and nothing drawn) when the target cannot be made.
bool warmUpDraw(const gl::Program& program, const WarmUpState& state);

// warmUpDraw with this state, as a build worker's warm-up
// (live::BuildWorker::WarmUp). A target it cannot make only costs the
// window's first frame the code generation, as without a warm-up.
std::function<void(const gl::Program&)> warmUpWith(WarmUpState state);

}  // namespace ps::render
