// shaders/default.vert + shaders/phong.frag on the plane, with a flat normal
// map, against a CPU evaluation of the handout's equation (1):
//   I = Ma Ia + max(L.N, 0) Md Id + max(R.V, 0)^shine Ms Is
// at pixel centres, found by casting the camera's ray through each pixel.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "phong_reference.h"
#include "render/plane.h"

namespace {

using namespace ps;
using test::GlTest;

// Per channel. The target is RGBA16F: values up to ~2 quantise to within
// 1e-3; the GPU's float maths (pow of a dot near 1 included) adds ~1e-4.
constexpr double kTolerance = 2.0 / 255.0;
// Pixels this close (in pixels) to the plane's outline are not compared: the
// outline is where rasterisation rules, not the shader, decide a pixel.
constexpr double kEdgeMargin = 2.0;
constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kGridStep = 4;

using test::PhongTerms;
using test::phongReference;

struct Tally {
  int compared = 0;
  int withSpecular = 0;  // pixels whose specular term is at least 0.1 in some channel
  int offPlane = 0;
  int offPlaneLit = 0;
  double maxError = 0.0;
  std::string worst;
};

class PhongTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto built = test::buildShippedProgram("default.vert", "phong.frag");
    ASSERT_TRUE(built.has_value());
    program_.emplace(std::move(*built));
    plane_.emplace(render::GpuMesh::upload(render::makePlane(32)));
    textures_.normalMap = test::flatNormalMap();
    // phong.frag samples no probe; a loud colour would show if it did.
    textures_.lightProbe = render::solidTexture(1.0f, 0.0f, 1.0f, 1.0f);
  }

  Tally renderAndCompare(const render::OrbitCamera& camera, const render::SceneParams& params) {
    Tally t;
    const ps::Image image = test::renderFrame(*program_, *plane_, camera, params, textures_, kWidth, kHeight);
    if (image.empty()) return t;
    const glm::dvec3 eye(camera.position());
    const glm::dvec3 N(0.0, 1.0, 0.0);
    const test::OffPlaneCounts off = test::samplePlane(image, camera, kGridStep, kEdgeMargin, [&](const test::PlanePixel& p) {
      const PhongTerms expected = phongReference(p.hit, N, eye, params);
      ++t.compared;
      if (std::max({expected.specular.r, expected.specular.g, expected.specular.b}) >= 0.1) ++t.withSpecular;
      for (int c = 0; c < 3; ++c) {
        const double error = std::abs(p.rendered[c] - expected.total[c]);
        if (error > t.maxError) {
          t.maxError = error;
          std::ostringstream s;
          s << "pixel (" << p.x << ", " << p.y << ") world (" << p.hit.x << ", " << p.hit.z << ") channel " << c
            << ": rendered " << p.rendered[c] << ", equation (1) gives " << expected.total[c];
          t.worst = s.str();
        }
      }
    });
    t.offPlane = off.offPlane;
    t.offPlaneLit = off.offPlaneLit;
    return t;
  }

  void expectMatches(const Tally& t) {
    EXPECT_GE(t.compared, 100) << "too few plane pixels were compared";
    EXPECT_GE(t.withSpecular, 5) << "the compared pixels hardly see the highlight, so the specular term is untested";
    EXPECT_GE(t.offPlane, 100) << "too few background pixels were checked";
    EXPECT_EQ(t.offPlaneLit, 0) << "pixels off the plane must stay black (the clear colour)";
    EXPECT_LE(t.maxError, kTolerance) << "worst: " << t.worst;
    RecordProperty("compared", t.compared);
    RecordProperty("withSpecular", t.withSpecular);
    RecordProperty("offPlane", t.offPlane);
    RecordProperty("maxError", std::to_string(t.maxError));
  }

  std::optional<gl::Program> program_;
  std::optional<render::GpuMesh> plane_;
  render::SceneTextures textures_;
};

TEST_F(PhongTest, DefaultSceneMatchesEquationOne) {
  const render::OrbitCamera camera;
  const Tally t = renderAndCompare(camera, render::defaultSceneParams());
  expectMatches(t);
}

TEST_F(PhongTest, OtherMaterialLightAndViewMatchEquationOne) {
  render::SceneParams params = render::defaultSceneParams();
  params.material = {{0.2f, 0.1f, 0.05f}, {0.7f, 0.4f, 0.2f}, {0.6f, 0.8f, 1.0f}, 12.0f};
  params.light = {{-0.8f, 1.2f, 0.6f}, {0.2f, 0.25f, 0.3f}, {0.9f, 0.8f, 0.7f}, {1.0f, 0.9f, 0.8f}};
  render::OrbitCamera camera;
  camera.orbit(0.6f, 0.25f);
  const Tally t = renderAndCompare(camera, params);
  expectMatches(t);
}

// A low light across the plane from a low camera: L.N runs from large near
// the light to small far from it, and the highlight is a long grazing glint.
TEST_F(PhongTest, LowLightAndLowViewMatchEquationOne) {
  render::SceneParams params = render::defaultSceneParams();
  params.material = {{0.05f, 0.05f, 0.05f}, {0.8f, 0.8f, 0.8f}, {0.9f, 0.6f, 0.3f}, 64.0f};
  params.light = {{1.5f, 0.3f, 1.0f}, {0.1f, 0.1f, 0.1f}, {1.0f, 1.0f, 1.0f}, {2.0f, 2.0f, 2.0f}};
  render::OrbitCamera camera;
  camera.orbit(-2.4f, -0.3f);
  const Tally t = renderAndCompare(camera, params);
  expectMatches(t);
}

// The light under the plane: L.N < 0 at every pixel, so equation (1)'s
// max(L.N, 0) leaves the ambient term (and whatever R.V gives) and nothing
// of the diffuse; a shader without the clamp subtracts light and shows it.
TEST_F(PhongTest, LightBelowThePlaneLeavesNoDiffuse) {
  render::SceneParams params = render::defaultSceneParams();
  params.material = {{0.2f, 0.2f, 0.2f}, {0.9f, 0.9f, 0.9f}, {0.0f, 0.0f, 0.0f}, 16.0f};
  params.light.position = {0.3f, -0.8f, 0.2f};
  const render::OrbitCamera camera;
  const Tally t = renderAndCompare(camera, params);
  EXPECT_GE(t.compared, 100);
  EXPECT_LE(t.maxError, kTolerance) << "worst: " << t.worst;
}

// A light just above the plane, far to the side: L.N is small and positive
// everywhere, the case where a clamp at the wrong place or a sign slip in L
// shows least and matters most.
TEST_F(PhongTest, GrazingLightMatchesEquationOne) {
  render::SceneParams params = render::defaultSceneParams();
  params.light.position = {4.0f, 0.05f, 0.0f};
  params.light.diffuse = {3.0f, 3.0f, 3.0f};
  render::OrbitCamera camera;
  camera.orbit(1.2f, 0.0f);
  const Tally t = renderAndCompare(camera, params);
  EXPECT_GE(t.compared, 100);
  EXPECT_LE(t.maxError, kTolerance) << "worst: " << t.worst;
}

// Only the specular term: no ambient, no diffuse, so every error in R, V or
// the exponent is the whole difference.
TEST_F(PhongTest, SpecularTermAloneMatchesEquationOne) {
  render::SceneParams params = render::defaultSceneParams();
  params.material = {{0.0f, 0.0f, 0.0f}, {0.0f, 0.0f, 0.0f}, {1.0f, 0.8f, 0.6f}, 24.0f};
  const render::OrbitCamera camera;
  const Tally t = renderAndCompare(camera, params);
  expectMatches(t);
}

}  // namespace
