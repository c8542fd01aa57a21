// The viewport's fast target (render/render_target.h, TargetColour::Unorm8):
// it draws the same picture as the RGBA16F one, to 8-bit rounding, for a
// scene whose colours stay in [0, 1]; above 1 it clamps, which is why
// exports keep the float target.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gl_fixture.h"
#include "render/plane.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace {

using namespace ps;

class FastTarget : public test::GlTest {};

Image drawInto(render::TargetColour colour, const gl::Program& program, const render::GpuMesh& plane,
               const render::SceneTextures& textures) {
  auto target = render::RenderTarget::create(96, 72, 0, colour);
  EXPECT_TRUE(target.ok()) << (target.ok() ? "" : target.error());
  if (!target) return {};
  EXPECT_EQ(target->colour(), colour);
  render::drawFrame({program, plane, render::OrbitCamera{}, render::defaultSceneParams(), textures}, *target);
  return target->readPixels();
}

TEST_F(FastTarget, DrawsTheFloatTargetsPictureToEightBitRounding) {
  auto program = test::buildShippedProgram("default.vert", "phong.frag");
  ASSERT_TRUE(program.has_value());
  const auto plane = render::GpuMesh::upload(render::makePlane(32));
  render::SceneTextures textures;
  textures.normalMap = test::flatNormalMap();
  textures.lightProbe = render::solidTexture(1.0f, 0.0f, 1.0f, 1.0f);
  const Image full = drawInto(render::TargetColour::Float16, *program, plane, textures);
  const Image fast = drawInto(render::TargetColour::Unorm8, *program, plane, textures);
  ASSERT_FALSE(full.empty());
  ASSERT_EQ(fast.width, full.width);
  double worst = 0.0;
  int lit = 0;
  for (int y = 0; y < full.height; ++y)
    for (int x = 0; x < full.width; ++x)
      for (int c = 0; c < 3; ++c) {
        const float f = std::min(full.at(x, y)[c], 1.0f);
        lit += c == 0 && f > 0.05f;
        worst = std::max(worst, double(std::abs(f - fast.at(x, y)[c])));
        // An 8-bit channel holds a multiple of 1/255.
        const double steps = fast.at(x, y)[c] * 255.0;
        ASSERT_NEAR(steps, std::round(steps), 1e-3) << "not an 8-bit value at " << x << "," << y;
      }
  EXPECT_GT(lit, full.width * full.height / 10) << "the plane is not in the picture";
  // Half an 8-bit step, plus the half float's own rounding (up to 1/2048
  // just below 1): within one 8-bit step.
  EXPECT_LE(worst, 1.0 / 255.0) << "more than rounding apart";
}

}  // namespace
