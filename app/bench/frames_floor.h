#pragma once
// The floor `bench frames` divides our frame time by: the plainest raw-GL
// renderer of the same draw. It is given the draw as plain data (the two
// shaders' text as the files hold it, the vertex and index data our mesh was
// uploaded from, every uniform's value as our program held it after a frame,
// the texels our textures hold) and draws it with GL calls alone, into the
// same target: an RGBA16F colour buffer and 24-bit depth, multisampled and
// resolved by a blit when samples > 1, drawn straight into the RGBA16F
// texture's framebuffer otherwise. No class of ours touches GL here.
//
// createFloor makes the objects once; drawFloorFrame is the frame, one
// function from binding the framebuffer to the resolve, so that timing it
// beside our drawFrame compares a frame with a frame.
#include <cstdint>
#include <string>
#include <vector>

#include "base/result.h"
#include "bench/uniform_snapshot.h"
#include "gl/gl.h"
#include "render/mesh_data.h"

namespace ps::bench {

struct FloorScene {
  std::string vertexSource;
  std::string fragmentSource;
  const render::MeshData* mesh = nullptr;
  std::vector<UniformValue> uniforms;
  // RGBA float texels, rows bottom first, for texture units 0 (the normal
  // map: repeat) and 1 (the light probe: clamp to edge), each textureSize
  // square, trilinear with mipmaps, as our scene's textures are.
  std::vector<float> texels;
  int textureSize = 0;
  int width = 0;
  int height = 0;
  int samples = 0;  // 0 or 1: no multisampling
};

struct FloorUniform {
  GLint location;
  GLenum type;
  const UniformValue* value;
};

struct FloorGl {
  GLuint program = 0, vao = 0, vertexBuffer = 0, indexBuffer = 0;
  GLuint textures[2] = {0, 0};
  GLuint msaaFbo = 0, msaaColor = 0, depth = 0, resolvedFbo = 0, resolvedColor = 0;
  GLsizei indexCount = 0;
  int width = 0, height = 0, samples = 0;
  std::vector<UniformValue> values;
  std::vector<FloorUniform> uniforms;  // pointing into values
};

// Fails with the driver's log when a shader does not compile or link, or
// with the framebuffer's status. Leaves nothing bound.
Result<FloorGl> createFloor(const FloorScene& scene);
void drawFloorFrame(const FloorGl& floor);
// The resolved image: RGBA floats, top row first (as RenderTarget::readPixels).
std::vector<float> readFloorPixels(const FloorGl& floor);
void destroyFloor(FloorGl& floor);

}  // namespace ps::bench
