// A frame drawn in bands (render::drawFrameRows, as the window draws a slow
// scene) equals the frame drawn whole, pixel for pixel, with and without
// multisampling; a band leaves the rows outside it as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <optional>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/scene_session.h"
#include "render/render_target.h"
#include "render/scene_renderer.h"

namespace {

using namespace ps;

class BandedFrameTest : public test::GlTest {
 protected:
  void SetUp() override {
    GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    live::SceneFiles files{test::sourcePath("shaders/displacement.vert"), test::sourcePath("shaders/phong.frag"),
                           test::sourcePath("images/lightprobe.jpg"), test::sourcePath("images/normalmap.png")};
    auto loaded = live::SceneSession::load({files, 64}, io::loadImage);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    session_.emplace(std::move(*loaded));
    session_->finishTextures();
  }

  // only: the whole frame on a red background first, then that band on black.
  Image draw(int samples, int bands, std::optional<render::RowRange> only = std::nullopt, bool redOnly = false) {
    auto target = render::RenderTarget::create(160, 97, samples);
    EXPECT_TRUE(target.ok()) << target.error();
    const render::OrbitCamera camera;
    render::SceneParams params = render::defaultSceneParams();
    params.time = 0.7f;
    const render::FrameInputs in{session_->shaders().program(), session_->mesh(MeshKind::Plane), camera, params,
                                 session_->textures()};
    const render::UniformHook hook = [this](const gl::Program& p) { session_->shaders().uniforms().apply(p); };
    render::FrameInputs red = in;
    red.clearColor = {1.0f, 0.0f, 0.0f, 1.0f};
    if (redOnly) {
      render::drawFrame(red, *target, hook);
    } else if (only) {
      // What was there before the band: the frame on another background.
      render::drawFrame(red, *target, hook);
      render::drawFrameRows(in, *target, hook, *only);
    } else if (bands == 1) {
      render::drawFrame(in, *target, hook);
    } else {
      const int h = target->height();
      for (int b = 0; b < bands; ++b) render::drawFrameRows(in, *target, hook, {b * h / bands, (b + 1) * h / bands});
    }
    return target->readPixels();
  }

  std::optional<live::SceneSession> session_;
};

double largestDifference(const Image& a, const Image& b) {
  double most = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) most = std::max(most, double(std::abs(a.pixels[i] - b.pixels[i])));
  return most;
}

TEST_F(BandedFrameTest, ThreeBandsMakeTheWholeFrameWithAndWithoutMultisampling) {
  for (const int samples : {0, 4}) {
    const Image whole = draw(samples, 1);
    const Image banded = draw(samples, 3);
    ASSERT_EQ(whole.pixels.size(), banded.pixels.size());
    EXPECT_EQ(largestDifference(whole, banded), 0.0) << samples << "x multisampling";
    // The comparison would pass on two empty pictures: the plane is there.
    EXPECT_TRUE(std::any_of(whole.pixels.begin(), whole.pixels.end(), [](float v) { return v > 0.05f && v < 1.0f; }));
  }
}

TEST_F(BandedFrameTest, ABandTouchesOnlyItsRows) {
  const Image whole = draw(4, 1);
  const Image before = draw(4, 1, std::nullopt, true);
  // GL rows 30..60 from the bottom are image rows 97-60 .. 97-30.
  const Image band = draw(4, 1, render::RowRange{30, 60});
  ASSERT_GT(largestDifference(whole, before), 0.5) << "the two backgrounds must tell the rows apart";
  for (int y = 0; y < band.height; ++y) {
    const bool inside = y >= band.height - 60 && y < band.height - 30;
    for (int x = 0; x < band.width; ++x) {
      const std::size_t i = (std::size_t(y) * band.width + x) * 4;
      for (int c = 0; c < 4; ++c)
        ASSERT_EQ(band.pixels[i + c], (inside ? whole : before).pixels[i + c])
            << x << ", " << y << (inside ? ": inside the band, the new frame" : ": outside it, the frame before");
    }
  }
}

}  // namespace
