// The teapot drawn with default.vert + phong.frag from the default camera: it
// must be a different picture from the plane, and it must appear where the
// camera puts it: every lit pixel inside the screen rectangle of the teapot's
// vertices projected on the CPU, filling a fair part of it and reaching its
// sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl_fixture.h"
#include "render/plane.h"
#include "render/teapot.h"

namespace {

using namespace ps;
using test::GlTest;

constexpr int kWidth = 320;
constexpr int kHeight = 240;

bool isLit(const glm::dvec4& c) { return c.r != 0.0 || c.g != 0.0 || c.b != 0.0; }

class TeapotRenderTest : public GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    auto built = test::buildShippedProgram("default.vert", "phong.frag");
    ASSERT_TRUE(built.has_value());
    program_.emplace(std::move(*built));
    auto teapot = render::makeTeapot();
    ASSERT_TRUE(teapot) << teapot.error();
    teapotData_ = std::move(*teapot);
    teapot_.emplace(render::GpuMesh::upload(teapotData_));
    plane_.emplace(render::GpuMesh::upload(render::makePlane(32)));
    textures_.normalMap = test::flatNormalMap();
    textures_.lightProbe = render::solidTexture(1.0f, 0.0f, 1.0f, 1.0f);
  }

  ps::Image render(const render::GpuMesh& mesh) {
    return test::renderFrame(*program_, mesh, camera_, render::defaultSceneParams(), textures_, kWidth, kHeight);
  }

  render::OrbitCamera camera_;
  std::optional<gl::Program> program_;
  render::MeshData teapotData_;
  std::optional<render::GpuMesh> teapot_;
  std::optional<render::GpuMesh> plane_;
  render::SceneTextures textures_;
};

TEST_F(TeapotRenderTest, DiffersFromThePlane) {
  const ps::Image teapot = render(*teapot_);
  const ps::Image plane = render(*plane_);
  ASSERT_FALSE(teapot.empty());
  ASSERT_FALSE(plane.empty());
  int differing = 0, teapotLit = 0, planeLit = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const glm::dvec4 a = test::pixel(teapot, x, y);
      const glm::dvec4 b = test::pixel(plane, x, y);
      teapotLit += isLit(a);
      planeLit += isLit(b);
      const double d = std::max({std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b)});
      differing += d > 2.0 / 255.0;
    }
  }
  const int total = kWidth * kHeight;
  EXPECT_GE(teapotLit, total / 10) << "the teapot covers too little of the image";
  EXPECT_GE(planeLit, total / 10) << "the plane covers too little of the image";
  // About a third of the pixels differ (the outlines overlap only in part).
  EXPECT_GE(differing, total / 4) << "the teapot and plane renders are too alike: " << differing << " of " << total
                                  << " pixels differ";
  RecordProperty("differingFraction", std::to_string(double(differing) / total));
}

TEST_F(TeapotRenderTest, LitPixelsLieInsideTheProjectedTeapot) {
  const glm::dmat4 vp = test::viewProjection(camera_, kWidth, kHeight);
  glm::dvec2 lo(1e300), hi(-1e300);
  for (const auto& v : teapotData_.vertices) {
    const auto p = test::projectToImage(vp, glm::dvec3(v.position), kWidth, kHeight);
    ASSERT_TRUE(p.has_value()) << "a teapot vertex is behind the camera";
    lo = glm::min(lo, *p);
    hi = glm::max(hi, *p);
  }
  // The default view frames the whole teapot.
  ASSERT_GE(lo.x, 0.0);
  ASSERT_GE(lo.y, 0.0);
  ASSERT_LE(hi.x, double(kWidth));
  ASSERT_LE(hi.y, double(kHeight));

  const ps::Image image = render(*teapot_);
  ASSERT_FALSE(image.empty());
  int lit = 0, outside = 0;
  glm::dvec2 litLo(1e300), litHi(-1e300);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (!isLit(test::pixel(image, x, y))) continue;
      ++lit;
      const glm::dvec2 c(x + 0.5, y + 0.5);
      litLo = glm::min(litLo, c);
      litHi = glm::max(litHi, c);
      if (c.x < lo.x - 1.0 || c.x > hi.x + 1.0 || c.y < lo.y - 1.0 || c.y > hi.y + 1.0) ++outside;
    }
  }
  EXPECT_EQ(outside, 0) << "lit pixels outside the projected rectangle x " << lo.x << ".." << hi.x << ", y " << lo.y
                        << ".." << hi.y;
  const double rectArea = (hi.x - lo.x) * (hi.y - lo.y);
  ASSERT_GT(rectArea, 0.0);
  // The teapot's outline (body, spout, handle, lid) fills about 54% of its
  // bounding rectangle seen from here.
  EXPECT_GE(lit / rectArea, 0.4) << lit << " lit pixels in a rectangle of " << rectArea;
  // The rectangle's sides are the outline's extremes, so lit pixels reach
  // them; a thin tip may fall between pixel centres, hence 3 px.
  EXPECT_NEAR(litLo.x, lo.x, 3.0);
  EXPECT_NEAR(litHi.x, hi.x, 3.0);
  EXPECT_NEAR(litLo.y, lo.y, 3.0);
  EXPECT_NEAR(litHi.y, hi.y, 3.0);
  RecordProperty("coverage", std::to_string(lit / rectArea));
}

}  // namespace
