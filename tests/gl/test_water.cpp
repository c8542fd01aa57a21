// shaders/water.vert and water.frag against the CPU (issue 12, the
// handout's extensions 1 and 2).
// - The vertex stage, read back through transform feedback, must move every
//   plane vertex where render/water_waves.h says and give its normal: the
//   shader's wave table and the CPU's are one definition only while this
//   holds (a floating object reads the CPU's).
// - The fragment stage on flat water (amplitude 0, so the normal is +y)
//   against Schlick's Fresnel mix of the deep colour and a one-colour probe,
//   plus the Phong highlight, written here from the formulas, at pixel
//   centres found by casting the camera's ray.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <sstream>

#include <glm/geometric.hpp>

#include "gl_fixture.h"
#include "phong_reference.h"
#include "render/plane.h"
#include "render/scene_renderer.h"
#include "render/water_waves.h"
#include "vertex_capture.h"

namespace {

using namespace ps;
using test::GlTest;

// Float evaluation of sines of arguments up to ~400 radians (the shortest
// wave at the frequency slider's end, 11 s in), times amplitudes of at most
// 0.1; slopes up to ~4 there make the normal's error some 10x the
// position's (1e-3 is 0.06 degree).
constexpr double kPositionTolerance = 2e-5;
constexpr double kNormalTolerance = 1e-3;

class WaterVertexTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    program_ = test::buildCaptureProgram("water.vert");
    ASSERT_TRUE(program_.has_value());
    planeData_ = render::makePlane(64);
    plane_.emplace(render::GpuMesh::upload(planeData_));
  }

  void check(const render::WaterSettings& s) {
    SCOPED_TRACE(::testing::Message() << "amplitude " << s.amplitude << ", frequency " << s.frequency << ", time "
                                      << s.time << ", wind " << s.windDegrees << ", choppiness " << s.choppiness);
    render::SceneParams params = render::defaultSceneParams();
    params.height = {float(s.amplitude), float(s.frequency)};
    params.time = float(s.time);
    program_->use();
    render::setProgramUniforms(*program_, render::cameraFrameValues(render::OrbitCamera(), params.time, 4.0f / 3.0f));
    render::setUserUniformsFromParams(*program_, params);
    program_->set("windAngle", float(s.windDegrees));
    program_->set("choppiness", float(s.choppiness));
    const auto got = test::captureVertices(*program_, *plane_);
    if (HasFailure()) return;

    double worstPosition = 0.0, worstNormal = 0.0, sideways = 0.0;
    std::string at;
    for (std::size_t i = 0; i < got.size(); ++i) {
      const glm::vec3 rest = planeData_.vertices[i].position;
      const render::WaterPoint expected = render::waterAt(s, {rest.x, rest.z});
      const glm::dvec3 p(got[i].position[0], got[i].position[1], got[i].position[2]);
      const glm::dvec3 n(got[i].normal[0], got[i].normal[1], got[i].normal[2]);
      const double dp = glm::length(p - expected.position), dn = glm::length(n - expected.normal);
      if (dp > worstPosition) {
        std::ostringstream where;
        where << "rest (" << rest.x << ", " << rest.z << "): shader (" << p.x << ", " << p.y << ", " << p.z
              << "), CPU (" << expected.position.x << ", " << expected.position.y << ", " << expected.position.z << ")";
        at = where.str();
      }
      worstPosition = std::max(worstPosition, dp);
      worstNormal = std::max(worstNormal, dn);
      sideways = std::max(sideways, std::abs(p.x - rest.x));
    }
    EXPECT_LE(worstPosition, kPositionTolerance) << "worst at " << at;
    EXPECT_LE(worstNormal, kNormalTolerance);
    if (s.choppiness > 0.0 && s.amplitude > 0.0) {
      EXPECT_GT(sideways, 0.2 * s.amplitude * render::effectiveChoppiness(s)) << "choppiness should move points sideways";
    }
  }

  std::optional<gl::Program> program_;
  render::MeshData planeData_;
  std::optional<render::GpuMesh> plane_;
};

TEST_F(WaterVertexTest, EveryVertexIsWhereTheCpuWavesPutIt) {
  check({0.05, 4.0, 0.0, 30.0, 0.5});   // the defaults
  check({0.12, 2.5, 3.7, -120.0, 1.0});  // high, choppy, later
  check({0.2, 16.0, 11.0, 75.0, 1.0});   // the sliders' ends: choppiness limited
  check({0.08, 6.0, 1.0, 0.0, 0.0});    // plain sines
}

class WaterFragmentTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto built = test::buildShippedProgram("water.vert", "water.frag");
    ASSERT_TRUE(built.has_value());
    program_.emplace(std::move(*built));
    plane_.emplace(render::GpuMesh::upload(render::makePlane(16)));
    textures_.normalMap = test::flatNormalMap();
    textures_.lightProbe = render::solidTexture(kProbe.r, kProbe.g, kProbe.b, 1.0f);
  }
  static constexpr glm::dvec3 kProbe{0.75, 0.5, 0.25};  // exact in half floats
  static constexpr glm::dvec3 kDeep{0.0, 0.125, 0.25};
  std::optional<gl::Program> program_;
  std::optional<render::GpuMesh> plane_;
  render::SceneTextures textures_;
};

TEST_F(WaterFragmentTest, FlatWaterIsFresnelsMixOfDeepColourAndProbePlusTheHighlight) {
  render::SceneParams params = render::defaultSceneParams();
  params.height.amplitude = 0.0f;
  params.material.shininess = 64.0f;
  program_->use();
  program_->set("deepColour", glm::vec3(kDeep));
  // Low over the water, so the far side is seen at grazing angles where
  // Fresnel's term grows; the light beyond it puts its glint on the water.
  render::OrbitCamera camera;
  camera.orbit(0.0f, -0.3f);
  params.light.position = {0.2f, 0.6f, -2.0f};
  const int width = 320, height = 240;
  const ps::Image image = test::renderFrame(*program_, *plane_, camera, params, textures_, width, height);
  ASSERT_FALSE(image.empty());
  const glm::dvec3 eye(camera.position()), N(0.0, 1.0, 0.0);
  int compared = 0, reflective = 0, highlit = 0;
  double worst = 0.0;
  std::string at;
  test::samplePlane(image, camera, 4, 2.0, [&](const test::PlanePixel& p) {
    const glm::dvec3 V = glm::normalize(eye - p.hit);
    const double fresnel = 0.02 + 0.98 * std::pow(1.0 - glm::dot(N, V), 5.0);
    const glm::dvec3 specular = test::phongReference(p.hit, N, eye, params).specular;
    const glm::dvec3 expected = kDeep * (1.0 - fresnel) + kProbe * fresnel + specular;
    ++compared;
    reflective += fresnel > 0.1;
    highlit += specular.r > 0.1;
    for (int c = 0; c < 3; ++c) {
      const double e = std::abs(p.rendered[c] - expected[c]);
      if (e > worst) {
        worst = e;
        std::ostringstream where;
        where << "pixel (" << p.x << ", " << p.y << ") channel " << c << ": rendered " << p.rendered[c]
              << ", expected " << expected[c] << " (Fresnel " << fresnel << ")";
        at = where.str();
      }
    }
  });
  std::cout << compared << " pixels compared, " << reflective << " with Fresnel over 0.1, " << highlit
            << " with a highlight over 0.1\n";
  EXPECT_GE(compared, 100);
  EXPECT_GE(reflective, 5) << "no pixel sees enough of the probe: the mix is untested";
  EXPECT_GE(highlit, 5) << "no pixel sees the highlight: the specular term is untested";
  EXPECT_LE(worst, 2.0 / 255.0) << "worst: " << at;
}

}  // namespace
