#pragma once
// A vertex shader's outputs read back through transform feedback: the
// program runs once per vertex of a mesh, drawn as points with
// rasterisation off, and what it wrote to vWorldPosition, vNormal and vUv
// comes back per vertex. The tests of displacement.vert and water.vert
// compare that with their CPU evaluations.
#include <optional>
#include <string>
#include <vector>

#include "gl/program.h"
#include "render/gpu_mesh.h"

namespace ps::test {

// What transform feedback captures per vertex, interleaved in this order.
struct CapturedVertex {
  float position[3];  // vWorldPosition
  float normal[3];    // vNormal
  float uv[2];        // vUv
};
static_assert(sizeof(CapturedVertex) == 8 * sizeof(float));

// The varyings to name in gl::LinkOptions::feedbackVaryings, in
// CapturedVertex's order, and a fragment stage to link with.
inline const std::vector<std::string> kCapturedVaryings = {"vWorldPosition", "vNormal", "vUv"};
inline constexpr const char* kCaptureFragment = R"(#version 330 core
out vec4 fragColor;
void main() { fragColor = vec4(1.0); }
)";

// shaders/<vertexFile> linked with kCaptureFragment for capture; on failure
// records a test failure with the build's report and returns nullopt.
std::optional<gl::Program> buildCaptureProgram(const std::string& vertexFile);

// The program must be in use, with its uniforms set. Records a test failure
// (and returns what it has) if not every vertex was captured or GL reported
// an error.
std::vector<CapturedVertex> captureVertices(const gl::Program& program, const render::GpuMesh& mesh);

}  // namespace ps::test
