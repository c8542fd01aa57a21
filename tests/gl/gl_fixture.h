#pragma once
// Shared by the GL tests: one headless context per test binary, created on
// first use, and the CPU-side helpers the rendering tests compare against.
//
// Policy: a test that needs GL derives from GlTest. When no context can be
// made the test is skipped with the reason, except under CI (CI=true), where
// llvmpipe is always there and a missing context is a failure.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "gl/gl.h"
#include "gl/program.h"
#include "gl/texture.h"
#include "gl/thread_context.h"
#include "render/camera.h"
#include "render/gpu_mesh.h"
#include "base/image.h"
#include "render/scene_params.h"
#include "render/scene_textures.h"

namespace ps::platform {
class EglContext;
}

namespace ps::test {

// True once a context is current on this thread; otherwise false, and
// *whyNot (if given) says why. The context lives until the process exits.
bool ensureGlContext(std::string* whyNot = nullptr);

// The context ensureGlContext() made, for what needs the EGL object itself
// (platform::OffscreenWindow); null when there is none.
platform::EglContext* testEglContext();

// Sets an environment variable for as long as it lives, and puts back what
// was there (or nothing) when it goes: a test's XDG_CONFIG_HOME.
class ScopedEnv {
 public:
  ScopedEnv(std::string name, const std::string& value);
  ~ScopedEnv();
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

// CI=true in the environment.
bool runningUnderCi();

// A second context in the share group of ensureGlContext()'s, for a thread
// of its own; null, with the reason in *whyNot, when none can be made.
std::unique_ptr<gl::ThreadContext> sharedGlContext(std::string* whyNot);

// In a test body or SetUp: returns from it, skipping (or, under CI, failing)
// the test, when no context can be made.
#define PS_REQUIRE_GL_CONTEXT()                                                                          \
  do {                                                                                                   \
    std::string psWhyNoContext_;                                                                         \
    if (!::ps::test::ensureGlContext(&psWhyNoContext_)) {                                                \
      if (::ps::test::runningUnderCi())                                                                  \
        FAIL() << "no headless OpenGL context under CI (CI=true, where llvmpipe must be available): "   \
               << psWhyNoContext_;                                                                       \
      GTEST_SKIP() << "no headless OpenGL context, so this GL test cannot run: " << psWhyNoContext_;    \
    }                                                                                                    \
  } while (false)

class GlTest : public ::testing::Test {
 protected:
  void SetUp() override;
};

// The plane (-1..1 in x and z) laid flat over clip space: every pixel is
// drawn, whatever the camera.
inline constexpr const char* kFullScreenVertex = R"(#version 330 core
in vec3 position;
void main() { gl_Position = vec4(position.x, position.z, 0.0, 1.0); }
)";

// PS_SOURCE_DIR / relative.
std::filesystem::path sourcePath(const std::string& relative);
// The whole file, or an empty string with a test failure recorded.
std::string readFileText(const std::filesystem::path& path);

// Builds PS_SOURCE_DIR/shaders/<vertex> + <fragment>; on failure records a
// test failure carrying the build report and returns nullopt.
std::optional<gl::Program> buildShippedProgram(const std::string& vertex, const std::string& fragment);

// A w x h image of one colour (alpha 1).
ps::Image solidImage(int width, int height, glm::vec3 rgb);
// A normal map whose every texel is (0.5, 0.5, 1.0): the mapped normal is the
// surface normal exactly (0.5 and 1.0 are exact in half floats).
gl::Texture2D flatNormalMap();

// Draws through render::drawFrame into a width x height target without
// multisampling, so each pixel is one sample at its centre, and reads it back
// (top row first). Records a failure and returns an empty image on error.
ps::Image renderFrame(const gl::Program& program, const render::GpuMesh& mesh, const render::OrbitCamera& camera,
                          const render::SceneParams& params, const render::SceneTextures& textures, int width,
                          int height);

// The camera's view-projection in double precision.
glm::dmat4 viewProjection(const render::OrbitCamera& camera, int width, int height);

// Image-space position (x right, y DOWN from the top edge, in pixels; a pixel
// (i, j) of readPixels has its centre at (i + 0.5, j + 0.5)) of a world point,
// or nullopt when the point is behind the camera.
std::optional<glm::dvec2> projectToImage(const glm::dmat4& viewProj, glm::dvec3 world, int width, int height);

struct Ray {
  glm::dvec3 origin;
  glm::dvec3 direction;  // unit
};

// The ray from the eye through image point (x, y) (same convention as above).
Ray rayThroughImagePoint(const render::OrbitCamera& camera, int width, int height, double x, double y);

// Where the ray meets the plane y = 0 going forwards, if it does.
std::optional<glm::dvec3> hitGround(const Ray& ray);

// The ground plane's outline (|x|, |z| <= kPlaneHalfSize at y = 0) in image
// space: a convex quadrilateral as long as the whole plane is in front of the
// camera, which the constructor asserts.
class ProjectedQuad {
 public:
  ProjectedQuad(const render::OrbitCamera& camera, int width, int height);
  // Distance (pixels) inside the outline: positive inside, negative outside,
  // a lower bound on the true distance to the edge outside.
  double insideDistance(glm::dvec2 p) const;
  bool valid() const { return valid_; }

 private:
  std::vector<glm::dvec2> corners_;
  bool valid_ = false;
};

// Pixel (i, j) of an RGBA image, as doubles.
glm::dvec4 pixel(const ps::Image& image, int x, int y);

// What sampling the plane's picture found off the plane: pixels that must
// be the clear colour, and how many of them were not black.
struct OffPlaneCounts {
  int offPlane = 0;
  int offPlaneLit = 0;
};

struct PlanePixel {
  int x, y;            // the pixel
  glm::dvec3 hit;      // where its centre's ray meets the plane
  glm::dvec4 rendered;
};

// Samples an image of the plane seen by `camera` on a grid (every `step`
// pixels, starting at step / 2): pixels more than `margin` pixels outside the
// plane's outline are counted in the result, pixels more than `margin`
// inside are handed to `visit` with their ground point, and the ones near
// the edge, which antialiasing blends, are skipped. An inside pixel whose
// ray misses the plane is a test failure (the test's geometry is wrong).
OffPlaneCounts samplePlane(const ps::Image& image, const render::OrbitCamera& camera, int step, double margin,
                           const std::function<void(const PlanePixel&)>& visit);

}  // namespace ps::test
