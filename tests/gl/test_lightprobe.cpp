// shaders/lightprobe.frag on a mirror-flat plane (flat normal map) against a
// CPU evaluation of the mirror-ball lookup: the eye-space reflected view ray R
// is seen on the ball where its normal is n = normalize(R + (0,0,1)), at probe
// uv = n.xy * 0.5 + 0.5.
//
// The probe is an analytic image, colour (u, v, u*v) at probe uv (u, v).
// Bilinear filtering reproduces a function a + b u + c v + d uv exactly, and
// so does each 2x2 mipmap average of one, so whichever mip levels the sampler
// blends the expected colour is the pattern at uv, except within half a texel
// (of the coarsest level used) of the image border, where clamping to the edge
// takes over: those samples are left out. u*v makes the colour depend on both
// coordinates at once, and the pattern is not symmetric, so a flipped row
// order or a swapped axis changes the colours.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>

#include "gl_fixture.h"
#include "render/plane.h"
#include "render/shapes.h"
#include "render/teapot.h"
#include "base/probe_mapping.h"

namespace {

using namespace ps;
using test::GlTest;

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kGridStep = 4;
constexpr int kProbeSize = 256;
constexpr double kEdgeMargin = 2.0;    // pixels from the plane's outline
constexpr double kBorderMargin = 0.03;  // probe uv from the probe image's border (8 level-0 texels)
// Per channel. The probe's texels and the target are both half floats
// (rounding up to 2.4e-4 each for values in [0.5, 1]); the rest is the GPU's
// float maths and the sampler's fixed-point texel weights. A colour error of
// 3e-3 is a probe uv error of 3e-3 (0.8 texel), a reflected direction off
// by under a degree; llvmpipe stays within 1e-3 (mipmaps are built in half
// floats too).
constexpr double kTolerance = 3e-3;

glm::dvec3 pattern(glm::dvec2 uv) { return {uv.x, uv.y, uv.x * uv.y}; }

// The probe image in the Image convention: row 0 is the top, v = 1.
ps::Image patternProbe() {
  ps::Image image(kProbeSize, kProbeSize, 4);
  for (int y = 0; y < kProbeSize; ++y) {
    for (int x = 0; x < kProbeSize; ++x) {
      const glm::dvec2 uv((x + 0.5) / kProbeSize, 1.0 - (y + 0.5) / kProbeSize);
      const glm::dvec3 c = pattern(uv);
      float* p = image.at(x, y);
      p[0] = float(c.r);
      p[1] = float(c.g);
      p[2] = float(c.b);
      p[3] = 1.0f;
    }
  }
  return image;
}

// The eye-space reflected view ray of a mirror at world point p with world
// normal N.
glm::dvec3 eyeReflection(const render::OrbitCamera& camera, glm::dvec3 p, glm::dvec3 N) {
  const glm::dmat3 toEye(glm::dmat4(camera.view()));
  const glm::dvec3 I = glm::normalize(toEye * glm::normalize(p - glm::dvec3(camera.position())));
  const glm::dvec3 Ne = glm::normalize(toEye * N);
  return I - 2.0 * glm::dot(Ne, I) * Ne;
}

// Where each probe layout shows the direction R (from the formulas, not from
// the shaders), and the probe converter's mapping (base/probe_mapping.h),
// which must agree, or a converted probe would show the wrong part of the
// scene.
struct ProbeLayout {
  const char* fragment;
  glm::dvec2 (*uv)(glm::dvec3 R);
  glm::dvec2 (*library)(glm::dvec3 R);
};

glm::dvec2 mirrorBallUv(glm::dvec3 R) {
  const glm::dvec3 n = glm::normalize(R + glm::dvec3(0.0, 0.0, 1.0));
  return glm::dvec2(n) * 0.5 + 0.5;
}

// Longitude from straight ahead (-z), latitude from the horizon.
glm::dvec2 equirectUv(glm::dvec3 R) {
  constexpr double kPi = 3.14159265358979323846;
  return {0.5 + std::atan2(R.x, -R.z) / (2.0 * kPi), 0.5 + std::atan2(R.y, std::hypot(R.x, R.z)) / kPi};
}

constexpr ProbeLayout kMirrorBall{"lightprobe.frag", mirrorBallUv,
                                  [](glm::dvec3 R) { return glm::dvec2(ps::directionToProbeUv(glm::vec3(R))); }};
constexpr ProbeLayout kEquirect{"lightprobe_equirect.frag", equirectUv,
                                [](glm::dvec3 R) { return glm::dvec2(ps::directionToEquirectUv(glm::vec3(R))); }};

struct Tally {
  int compared = 0;
  int offPlane = 0;
  int offPlaneLit = 0;
  double maxError = 0.0;
  double maxMappingDisagreement = 0.0;
  glm::dvec2 uvMin{1e9}, uvMax{-1e9};
  std::string worst;
};

class LightProbeTest : public GlTest {
 protected:
  explicit LightProbeTest(const ProbeLayout& layout = kMirrorBall) : layout_(layout) {}
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto built = test::buildShippedProgram("default.vert", layout_.fragment);
    ASSERT_TRUE(built.has_value());
    program_.emplace(std::move(*built));
    plane_.emplace(render::GpuMesh::upload(render::makePlane(32)));
    textures_.normalMap = test::flatNormalMap();
    // As SceneSession loads a probe: half floats, clamped at the edges.
    textures_.lightProbe = render::uploadTexture(patternProbe(), GL_CLAMP_TO_EDGE);
  }

  Tally renderAndCompare(const render::OrbitCamera& camera) {
    Tally t;
    const ps::Image image = test::renderFrame(*program_, *plane_, camera, render::defaultSceneParams(), textures_,
                                                  kWidth, kHeight);
    if (image.empty()) return t;
    const test::OffPlaneCounts off = test::samplePlane(image, camera, kGridStep, kEdgeMargin, [&](const test::PlanePixel& p) {
      const glm::dvec3 R = eyeReflection(camera, p.hit, {0.0, 1.0, 0.0});
      const glm::dvec2 uv = layout_.uv(R);
      const glm::dvec2 library = layout_.library(R);
      t.maxMappingDisagreement = std::max(t.maxMappingDisagreement, glm::length(library - uv));
      if (std::min({uv.x, uv.y, 1.0 - uv.x, 1.0 - uv.y}) < kBorderMargin) return;
      t.uvMin = glm::min(t.uvMin, uv);
      t.uvMax = glm::max(t.uvMax, uv);
      const glm::dvec3 expected = pattern(uv) * scale_;
      ++t.compared;
      for (int c = 0; c < 3; ++c) {
        const double error = std::abs(p.rendered[c] - expected[c]);
        if (error > t.maxError) {
          t.maxError = error;
          std::ostringstream s;
          s << "pixel (" << p.x << ", " << p.y << ") world (" << p.hit.x << ", " << p.hit.z << ") probe uv (" << uv.x
            << ", " << uv.y << ") channel " << c << ": rendered " << p.rendered[c] << ", expected " << expected[c];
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
    EXPECT_GE(t.offPlane, 100) << "too few background pixels were checked";
    EXPECT_EQ(t.offPlaneLit, 0) << "pixels off the plane must stay black (the clear colour)";
    // The reflections must sweep a real part of the probe, or a mapping that
    // ignored position would pass.
    EXPECT_GE(t.uvMax.x - t.uvMin.x, 0.05) << "probe u hardly varies over the plane";
    EXPECT_GE(t.uvMax.y - t.uvMin.y, 0.05) << "probe v hardly varies over the plane";
    EXPECT_LE(t.maxMappingDisagreement, 1e-5) << "base/probe_mapping disagrees with the formula of " << layout_.fragment;
    EXPECT_LE(t.maxError, kTolerance) << "worst: " << t.worst;
    RecordProperty("compared", t.compared);
    RecordProperty("maxError", std::to_string(t.maxError));
    RecordProperty("worst", t.worst);
    RecordProperty("uvRange", std::to_string(t.uvMin.x) + ".." + std::to_string(t.uvMax.x) + " x " +
                                  std::to_string(t.uvMin.y) + ".." + std::to_string(t.uvMax.y));
  }

  const ProbeLayout& layout_;
  double scale_ = 1.0;  // 2^exposure
  std::optional<gl::Program> program_;
  std::optional<render::GpuMesh> plane_;
  render::SceneTextures textures_;
};

TEST_F(LightProbeTest, DefaultViewReflectsTheProbeLikeAMirrorBall) {
  const render::OrbitCamera camera;
  expectMatches(renderAndCompare(camera));
}

// Another yaw and a steeper pitch: the eye-space transform of I and N must
// follow the camera, so the same plane point shows a different probe point.
TEST_F(LightProbeTest, SecondCameraPoseStillMatches) {
  render::OrbitCamera camera;
  camera.orbit(-0.9f, 0.45f);
  expectMatches(renderAndCompare(camera));
}

// A low camera, looking across the plane: reflections go towards the
// horizon, further out on the ball.
TEST_F(LightProbeTest, LowCameraPoseStillMatches) {
  render::OrbitCamera camera;
  camera.orbit(2.3f, -0.35f);
  expectMatches(renderAndCompare(camera));
}

// On the curved teapot no CPU ray cast is needed to check that each pixel
// is a probe lookup: the pattern's colours satisfy b = r * g with (r, g) in
// the ball's disc, and any other colour (shading on top, a lookup outside the
// ball, a wrong channel) breaks that. Where the reflection turns fast from
// one pixel to the next (silhouettes, the knob) the sampler blends coarse
// mip levels whose clamped borders differ, which leaves the pattern's
// surface by up to ~0.02; only pixels whose neighbours show nearby probe
// points (under 0.02 in uv, so mip level 2 at most) and that stay clear of
// the probe border are checked. The normals vary, so the teapot must show
// much of the probe.
TEST_F(LightProbeTest, TeapotPixelsAreProbeLookups) {
  auto teapot = render::makeTeapot(8);
  ASSERT_TRUE(teapot) << teapot.error();
  const auto mesh = render::GpuMesh::upload(*teapot);
  const render::OrbitCamera camera;
  const ps::Image image =
      test::renderFrame(*program_, mesh, camera, render::defaultSceneParams(), textures_, kWidth, kHeight);
  ASSERT_FALSE(image.empty());
  auto isLit = [](glm::dvec4 c) { return c.r != 0.0 || c.g != 0.0 || c.b != 0.0; };
  int lit = 0;
  int checked = 0;
  int offPattern = 0;
  double worst = 0.0;
  std::string worstAt;
  glm::dvec2 rgMin(1e9), rgMax(-1e9);
  for (int y = 1; y + 1 < kHeight; ++y) {
    for (int x = 1; x + 1 < kWidth; ++x) {
      const glm::dvec4 c = test::pixel(image, x, y);
      if (!isLit(c)) continue;
      ++lit;
      const glm::dvec2 rg(c.r, c.g);
      rgMin = glm::min(rgMin, rg);
      rgMax = glm::max(rgMax, rg);
      bool smooth = std::min({rg.x, rg.y, 1.0 - rg.x, 1.0 - rg.y}) >= kBorderMargin;
      for (int dy = -1; dy <= 1 && smooth; ++dy) {
        for (int dx = -1; dx <= 1 && smooth; ++dx) {
          const glm::dvec4 n = test::pixel(image, x + dx, y + dy);
          smooth = isLit(n) && glm::length(glm::dvec2(n) - rg) < 0.02;
        }
      }
      if (!smooth) continue;
      ++checked;
      const double error = std::max(std::abs(c.b - c.r * c.g), glm::length(rg - 0.5) - 0.5);
      if (error > kTolerance) ++offPattern;
      if (error > worst) {
        worst = error;
        worstAt = "(" + std::to_string(x) + ", " + std::to_string(y) + ")";
      }
    }
  }
  EXPECT_GE(lit, kWidth * kHeight / 10) << "the teapot covers too little of the image";
  EXPECT_GE(checked, lit / 3) << "too few teapot pixels have a smooth reflection to check";
  EXPECT_EQ(offPattern, 0) << "of " << checked << " teapot pixels checked, these are not the probe's colours; worst "
                           << worst << " at " << worstAt;
  EXPECT_GE(rgMax.x - rgMin.x, 0.5) << "the teapot should reflect most of the probe's width";
  EXPECT_GE(rgMax.y - rgMin.y, 0.5) << "the teapot should reflect most of the probe's height";
  RecordProperty("lit", lit);
  RecordProperty("checked", checked);
  RecordProperty("worst", std::to_string(worst));
}

// The exposure uniform scales the probe by 2^stops: +1 doubles it, with the
// values above 1 kept (the target is RGBA16F, as in the window and EXR).
TEST_F(LightProbeTest, ExposureScalesTheProbeByTwoToTheStops) {
  program_->use();
  program_->set("exposure", 1.0f);
  scale_ = 2.0;
  expectMatches(renderAndCompare(render::OrbitCamera()));
  program_->use();
  program_->set("exposure", -2.0f);
  scale_ = 0.25;
  expectMatches(renderAndCompare(render::OrbitCamera()));
}

// lightprobe_equirect.frag: the same mirror, the probe in the
// latitude-longitude layout, in the same eye-space frame.
class EquirectProbeTest : public LightProbeTest {
 protected:
  EquirectProbeTest() : LightProbeTest(kEquirect) {}
};

TEST_F(EquirectProbeTest, DefaultViewReflectsTheProbeByLongitudeAndLatitude) {
  expectMatches(renderAndCompare(render::OrbitCamera()));
}

TEST_F(EquirectProbeTest, OtherCameraPosesStillMatch) {
  render::OrbitCamera second;
  second.orbit(-0.9f, 0.45f);
  expectMatches(renderAndCompare(second));
  render::OrbitCamera low;
  low.orbit(2.3f, -0.35f);
  expectMatches(renderAndCompare(low));
}

}  // namespace

namespace {

// A curved mirror does not sparkle: on a sphere, where one pixel's
// reflection spans many probe texels, the sampler's mip level (from
// texture()'s implicit derivatives of the probe uv) averages them. The
// probe is a checkerboard of single black and white texels, whose average
// is grey; neighbouring sphere pixels must then differ little. The same
// frame with the probe's mipmaps turned off (GL_LINEAR) shows the sparkle
// the test is about, so the test can tell the two apart.
class ProbeSparkle : public GlTest {
 protected:
  static constexpr int kSize = 1024, kW = 160, kH = 120;
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto built = test::buildShippedProgram("default.vert", "lightprobe.frag");
    ASSERT_TRUE(built.has_value());
    program_.emplace(std::move(*built));
    sphere_.emplace(render::GpuMesh::upload(render::makeSphere()));
    textures_.normalMap = test::flatNormalMap();
    ps::Image checks(kSize, kSize, 4);
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        float* p = checks.at(x, y);
        p[0] = p[1] = p[2] = float((x + y) % 2);
        p[3] = 1.0f;
      }
    textures_.lightProbe = render::uploadTexture(checks, GL_CLAMP_TO_EDGE);
  }
  // The mean difference between horizontally neighbouring sphere pixels
  // (both lit: the background is black), and how many pairs there were;
  // meanGrey_ is the mean of those pixels (the probe's average is 0.5).
  std::pair<double, int> neighbourDifference() {
    render::OrbitCamera camera;
    const ps::Image image =
        test::renderFrame(*program_, *sphere_, camera, render::defaultSceneParams(), textures_, kW, kH);
    double sum = 0.0, grey = 0.0;
    int pairs = 0;
    for (int y = 0; y < image.height; ++y)
      for (int x = 0; x + 1 < image.width; ++x) {
        const glm::dvec4 a = test::pixel(image, x, y), b = test::pixel(image, x + 1, y);
        if (a.r + a.g + a.b < 0.05 || b.r + b.g + b.b < 0.05) continue;
        sum += std::abs(a.g - b.g);
        grey += a.g;
        ++pairs;
      }
    meanGrey_ = pairs > 0 ? grey / pairs : 0.0;
    return {pairs > 0 ? sum / pairs : 1.0, pairs};
  }
  double meanGrey_ = 0.0;
  std::optional<gl::Program> program_;
  std::optional<render::GpuMesh> sphere_;
  render::SceneTextures textures_;
};

TEST_F(ProbeSparkle, AMirrorSphereBlursAFineProbeInsteadOfSparkling) {
  const auto [mipmapped, pairs] = neighbourDifference();
  EXPECT_GT(pairs, 1000) << "too little of the sphere is on screen";
  EXPECT_LT(mipmapped, 0.06) << "neighbouring pixels of the mirror differ: it sparkles";
  EXPECT_NEAR(meanGrey_, 0.5, 0.1) << "the sphere does not show the probe's average";
  // The control: the same probe without its mipmaps.
  glBindTexture(GL_TEXTURE_2D, textures_.lightProbe.id());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glBindTexture(GL_TEXTURE_2D, 0);
  const auto [plain, plainPairs] = neighbourDifference();
  EXPECT_GT(plain, 0.2) << "without mipmaps the sphere should sparkle; the measure cannot tell";
  RecordProperty("mipmapped", std::to_string(mipmapped));
  RecordProperty("withoutMipmaps", std::to_string(plain));
}

}  // namespace
