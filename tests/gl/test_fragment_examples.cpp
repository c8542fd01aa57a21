// The fragment shaders alone in shaders/examples/, each drawn on the quad
// with shaders/quad.vert the way `ProgrammableShading shader.frag` draws it:
// the plasma pixel for pixel against its formula computed here, in one
// piece, in tiles and supersampled (gl_FragCoord / resolution must span the
// whole image in each); the ray-marched scene and the "CS148" text by what
// must be where.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <string>

#include <glm/vec3.hpp>

#include "gl_fixture.h"
#include "render/shapes.h"
#include "render/still_render.h"
#include "shader/program_builder.h"

namespace {

using namespace ps;

class FragmentExamples : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    quad_.emplace(render::GpuMesh::upload(render::makeQuad()));
  }

  // The example drawn at width x height (times supersample), without
  // multisampling, in tiles of at most maxTile drawn pixels.
  ps::Image draw(const std::string& example, int width, int height, float time, int supersample = 1,
                 int maxTile = render::kMaxTile) {
    auto program = test::buildShippedProgram("quad.vert", "examples/" + example);
    if (!program) return {};
    render::SceneParams params = render::defaultSceneParams();
    params.time = time;
    const render::FrameInputs in{*program, *quad_, camera_, params, textures_};
    OutputSpec output;
    output.width = width;
    output.height = height;
    output.samples = 0;
    output.supersample = supersample;
    auto image = render::renderStill(in, output, {}, maxTile);
    if (!image) ADD_FAILURE() << image.error();
    return image ? std::move(*image) : ps::Image{};
  }

  std::optional<render::GpuMesh> quad_;
  render::OrbitCamera camera_;
  render::SceneTextures textures_;
};

// plasma.frag's formula at gl_FragCoord (fx, fy), mouse not pressed.
glm::dvec3 plasma(double fx, double fy, double w, double h, double t) {
  const double pi = 3.14159265;
  const double px = (fx - 0.5 * w) / h, py = (fy - 0.5 * h) / h;
  const double cx = px - 0.5 * std::sin(t / 5.0), cy = py - 0.5 * std::cos(t / 3.0);
  double v = std::sin(10.0 * px + t);
  v += std::sin(10.0 * (px * std::sin(t / 2.0) + py * std::cos(t / 3.0)) + t);
  v += std::sin(std::sqrt(100.0 * (cx * cx + cy * cy) + 1.0) + t);
  v /= 3.0;
  return {0.5 + 0.5 * std::sin(pi * v), 0.5 + 0.5 * std::sin(pi * v + 2.0 * pi / 3.0),
          0.5 + 0.5 * std::sin(pi * v + 4.0 * pi / 3.0)};
}

// The largest difference between the image and the formula, each pixel the
// mean of its k x k samples at their centres (GL counts rows from the bottom).
double worstPlasmaError(const ps::Image& image, int k, double t) {
  double worst = 0.0;
  const double w = image.width * k, h = image.height * k;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      glm::dvec3 expected(0.0);
      for (int sy = 0; sy < k; ++sy)
        for (int sx = 0; sx < k; ++sx)
          expected += plasma(x * k + sx + 0.5, (image.height - 1 - y) * k + sy + 0.5, w, h, t) / double(k * k);
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(double(image.at(x, y)[c]) - expected[c]));
    }
  }
  return worst;
}

TEST_F(FragmentExamples, ThePlasmaIsItsFormulaInOnePieceInTilesAndSupersampled) {
  const float t = 1.3f;
  const ps::Image whole = draw("plasma.frag", 96, 64, t);
  ASSERT_FALSE(whole.empty());
  // Half floats hold about three decimal digits.
  EXPECT_LT(worstPlasmaError(whole, 1, t), 5e-3);
  // 3 x 2 tiles of 32 pixels: were gl_FragCoord the tile's own, each tile
  // would repeat the image's bottom-left corner.
  const ps::Image tiled = draw("plasma.frag", 96, 64, t, 1, 32);
  ASSERT_FALSE(tiled.empty());
  EXPECT_LT(worstPlasmaError(tiled, 1, t), 5e-3);
  const ps::Image supersampled = draw("plasma.frag", 48, 32, t, 2, 32);
  ASSERT_FALSE(supersampled.empty());
  EXPECT_LT(worstPlasmaError(supersampled, 2, t), 5e-3);
  // And the formula is no constant: the image holds a range of colours.
  float lo = 1.0f, hi = 0.0f;
  for (int y = 0; y < whole.height; ++y)
    for (int x = 0; x < whole.width; ++x) lo = std::min(lo, whole.at(x, y)[0]), hi = std::max(hi, whole.at(x, y)[0]);
  EXPECT_GT(hi - lo, 0.5f);
}

TEST_F(FragmentExamples, TheRayMarchedBallSitsUnderTheSkyAndTheCameraMoves) {
  const ps::Image now = draw("raymarch.frag", 64, 48, 0.0f);
  ASSERT_FALSE(now.empty());
  const float* ball = now.at(32, 22);
  EXPECT_GT(ball[0], 2.0f * ball[1]) << "the centre is not the red ball";
  EXPECT_GT(ball[0], 2.0f * ball[2]);
  const float* sky = now.at(32, 0);
  EXPECT_GT(sky[2], sky[0]) << "the top is not the blue sky";
  const float* floorPixel = now.at(32, 47);
  EXPECT_NEAR(floorPixel[0], floorPixel[2], 0.05f) << "the bottom is not the grey floor";
  // The same picture in tiles of 16 pixels.
  const ps::Image tiled = draw("raymarch.frag", 64, 48, 0.0f, 1, 16);
  ASSERT_FALSE(tiled.empty());
  float worst = 0.0f;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(tiled.at(x, y)[c] - now.at(x, y)[c]));
  EXPECT_LT(worst, 2e-3f);
  // The camera circles with time: most of the picture changes.
  const ps::Image later = draw("raymarch.frag", 64, 48, 2.0f);
  ASSERT_FALSE(later.empty());
  int changed = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) changed += std::abs(later.at(x, y)[0] - now.at(x, y)[0]) > 0.02f;
  EXPECT_GT(changed, 64 * 48 / 10);
}

TEST_F(FragmentExamples, TheTextHasItsFiveGlyphsWithGapsBetween) {
  // One text unit is min(260 / 5.2, 100 / 2) = 50 pixels; the letters are
  // centred at x = 130 + 47.5 * k for k = -2..2, y = 50.
  const ps::Image image = draw("cs148.frag", 260, 100, 0.0f);
  ASSERT_FALSE(image.empty());
  const auto ink = [&](double x, double y) {  // text units from the image's centre, y up
    const float* p = image.at(int(130.0 + 50.0 * x), int(50.0 - 50.0 * y));
    return p[0] > 0.9f && p[1] > 0.9f && p[2] > 0.8f;
  };
  EXPECT_TRUE(ink(0.0, 0.0)) << "the 1's stem";
  EXPECT_TRUE(ink(0.95 + 0.12, 0.3)) << "the 4's stem";
  EXPECT_TRUE(ink(-1.9 - 0.35, 0.0)) << "the C's back";
  EXPECT_TRUE(ink(1.9, 0.47)) << "the top of the 8";
  EXPECT_FALSE(ink(1.9, 0.25)) << "the hole of the 8";
  EXPECT_FALSE(ink(-1.9 + 0.35, 0.0)) << "the C's opening";
  // Columns between letters hold no ink at any height.
  for (double gap : {-1.425, -0.45, 0.55, 1.44}) {
    bool any = false;
    for (int y = 0; y < 100; ++y) any = any || ink(gap, (50.0 - y) / 50.0);
    EXPECT_FALSE(any) << "ink in the gap at x = " << gap;
  }
  EXPECT_LT(image.at(0, 0)[0], 0.3f) << "the corner is not the background";
}

}  // namespace

namespace {

// The lines added for tiles (shader/tile_origin.h) move no message: an error
// after them is still reported at its own line.
TEST_F(FragmentExamples, AnErrorInAShaderThatReadsGlFragCoordKeepsItsLine) {
  const std::string fragment =
      "#version 330 core\n"
      "uniform vec2 resolution;\n"
      "out vec4 c;\n"
      "void main() {\n"
      "    vec2 p = gl_FragCoord.xy / resolution;\n"
      "    c = vec4(p, undeclaredName, 1.0);\n"
      "}\n";
  const auto outcome = ps::live::buildProgramFromText(test::readFileText(test::sourcePath("shaders/quad.vert")),
                                                      "quad.vert", fragment, "t.frag");
  EXPECT_FALSE(outcome.ok());
  bool found = false;
  for (const auto& d : outcome.diagnostics) found = found || (d.file == "t.frag" && d.line == 6);
  EXPECT_TRUE(found) << outcome.report();
}

}  // namespace
