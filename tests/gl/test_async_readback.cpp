// Readback through pixel buffer objects (render/async_readback.h) and the
// fences behind it (gl/fence.h): every frame collected must be exactly what
// the synchronous RenderTarget::readPixels gives for the same content, in
// the order the frames were started, although the target is drawn over
// while their copies are in flight.
#include <gtest/gtest.h>

#include <chrono>
#include <climits>
#include <cstdint>
#include <optional>
#include <vector>

#include "gl/fence.h"
#include "gl_fixture.h"
#include "render/async_readback.h"
#include "render/render_target.h"

namespace {

using namespace ps;
using test::GlTest;
using namespace std::chrono_literals;

// Odd, unequal sides, so that a wrong row length or a transposed copy shows.
constexpr int kWidth = 37;
constexpr int kHeight = 23;
constexpr int kBandRows = 5;  // the top rows of each frame

// Frame f: one colour everywhere and another in the top kBandRows rows, so
// that a copy with its rows the wrong way up differs. The values are exact
// in half floats, and some exceed 1, which the RGBA16F target keeps.
glm::vec4 baseColour(int f) { return {0.125f * float(f), 0.5f, 2.5f - 0.25f * float(f), 1.0f}; }
glm::vec4 bandColour(int f) { return {1.0f, 0.0625f * float(f), 0.75f, 0.5f}; }

void drawFrame(const render::RenderTarget& target, int f) {
  target.bindForDrawing();
  const glm::vec4 base = baseColour(f);
  glClearColor(base.r, base.g, base.b, base.a);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_SCISSOR_TEST);
  // GL counts rows from the bottom: the image's top rows are the last ones.
  glScissor(0, target.height() - kBandRows, target.width(), kBandRows);
  const glm::vec4 band = bandColour(f);
  glClearColor(band.r, band.g, band.b, band.a);
  glClear(GL_COLOR_BUFFER_BIT);
  glDisable(GL_SCISSOR_TEST);
  target.resolve();
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

void expectSameImage(const ps::Image& got, const ps::Image& want, std::int64_t tag) {
  ASSERT_EQ(got.width, want.width) << "frame " << tag;
  ASSERT_EQ(got.height, want.height) << "frame " << tag;
  ASSERT_EQ(got.channels, want.channels) << "frame " << tag;
  for (int y = 0; y < want.height; ++y) {
    for (int x = 0; x < want.width; ++x) {
      for (int c = 0; c < 4; ++c) {
        ASSERT_EQ(got.at(x, y)[c], want.at(x, y)[c])
            << "frame " << tag << " pixel (" << x << ", " << y << ") channel " << c;
      }
    }
  }
}

GLint binding(GLenum which) {
  GLint id = -1;
  glGetIntegerv(which, &id);
  return id;
}

class AsyncReadbackTest : public GlTest, public ::testing::WithParamInterface<int> {};

// Runs kFrames through a ring of 3, collecting only when it is full and
// then draining it, as an export does.
TEST_P(AsyncReadbackTest, FramesMatchTheSynchronousReadInOrder) {
  constexpr int kFrames = 7;
  constexpr int kDepth = 3;
  auto target = render::RenderTarget::create(kWidth, kHeight, GetParam());
  ASSERT_TRUE(target) << target.error();
  auto ring = render::AsyncReadback::create(kWidth, kHeight, kDepth);
  ASSERT_TRUE(ring) << ring.error();
  EXPECT_EQ(ring->depth(), kDepth);

  std::vector<ps::Image> expected;
  std::vector<std::int64_t> collected;
  auto check = [&](const render::ReadbackFrame& frame) {
    ASSERT_GE(frame.tag, 0);
    ASSERT_LT(frame.tag, std::int64_t(expected.size()));
    collected.push_back(frame.tag);
    expectSameImage(frame.image, expected[std::size_t(frame.tag)], frame.tag);
  };

  for (int f = 0; f < kFrames; ++f) {
    drawFrame(*target, f);
    expected.push_back(target->readPixels());
    if (ring->full()) {
      auto frame = ring->collect(true);
      ASSERT_TRUE(frame.has_value());
      check(*frame);
    }
    ring->start(*target, f);
    EXPECT_EQ(binding(GL_PIXEL_PACK_BUFFER_BINDING), 0);
    EXPECT_EQ(binding(GL_READ_FRAMEBUFFER_BINDING), 0);
  }
  EXPECT_TRUE(ring->full());
  EXPECT_EQ(ring->pending(), kDepth);
  while (ring->pending() > 0) {
    auto frame = ring->collect(true);
    ASSERT_TRUE(frame.has_value());
    check(*frame);
  }
  EXPECT_FALSE(ring->collect(true).has_value());

  std::vector<std::int64_t> order;
  for (int f = 0; f < kFrames; ++f) order.push_back(f);
  EXPECT_EQ(collected, order);

  // The frames really differed, and the band is at the top of the image.
  ASSERT_EQ(expected.size(), std::size_t(kFrames));
  EXPECT_NE(expected[0].pixels, expected[1].pixels);
  EXPECT_EQ(test::pixel(expected[2], 0, 0), glm::dvec4(bandColour(2)));
  EXPECT_EQ(test::pixel(expected[2], kWidth - 1, kHeight - 1), glm::dvec4(baseColour(2)));
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

INSTANTIATE_TEST_SUITE_P(Samples, AsyncReadbackTest, ::testing::Values(0, 4),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return info.param == 0 ? std::string("SingleSampled") : std::string("Multisampled");
                         });

using AsyncReadbackRingTest = GlTest;

TEST_F(AsyncReadbackRingTest, NothingToCollectBeforeAStart) {
  auto ring = render::AsyncReadback::create(8, 4, 2);
  ASSERT_TRUE(ring) << ring.error();
  EXPECT_EQ(ring->pending(), 0);
  EXPECT_FALSE(ring->full());
  EXPECT_FALSE(ring->collect(false).has_value());
  EXPECT_FALSE(ring->collect(true).has_value());
}

TEST_F(AsyncReadbackRingTest, PendingAndFullFollowStartsAndCollects) {
  auto target = render::RenderTarget::create(8, 4, 0);
  ASSERT_TRUE(target) << target.error();
  auto ring = render::AsyncReadback::create(8, 4, 2);
  ASSERT_TRUE(ring) << ring.error();
  drawFrame(*target, 1);
  ring->start(*target, 100);
  EXPECT_EQ(ring->pending(), 1);
  EXPECT_FALSE(ring->full());
  ring->start(*target, 101);
  EXPECT_EQ(ring->pending(), 2);
  EXPECT_TRUE(ring->full());

  // Once the GPU is done, a frame comes out without waiting.
  glFinish();
  auto first = ring->collect(false);
  ASSERT_TRUE(first.has_value());
  EXPECT_EQ(first->tag, 100);
  EXPECT_EQ(ring->pending(), 1);
  EXPECT_FALSE(ring->full());
  expectSameImage(first->image, target->readPixels(), first->tag);

  // The freed slot takes a third frame behind the second.
  ring->start(*target, 102);
  EXPECT_TRUE(ring->full());
  auto second = ring->collect(true);
  ASSERT_TRUE(second.has_value());
  EXPECT_EQ(second->tag, 101);
  auto third = ring->collect(true);
  ASSERT_TRUE(third.has_value());
  EXPECT_EQ(third->tag, 102);
  EXPECT_EQ(ring->pending(), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

TEST_F(AsyncReadbackRingTest, CreateRefusesBadSizesInWords) {
  auto zeroWide = render::AsyncReadback::create(0, 4, 2);
  ASSERT_FALSE(zeroWide);
  EXPECT_NE(zeroWide.error().find("0x4"), std::string::npos) << zeroWide.error();
  auto negative = render::AsyncReadback::create(4, -1, 2);
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().find("positive"), std::string::npos) << negative.error();
  auto noDepth = render::AsyncReadback::create(4, 4, 0);
  ASSERT_FALSE(noDepth);
  EXPECT_NE(noDepth.error().find("at least one"), std::string::npos) << noDepth.error();
  auto huge = render::AsyncReadback::create(INT_MAX, INT_MAX, 1);
  ASSERT_FALSE(huge);
  EXPECT_NE(huge.error().find("too large"), std::string::npos) << huge.error();
}

using FenceTest = GlTest;

TEST_F(FenceTest, EmptyFenceIsSignaled) {
  gl::Fence fence;
  EXPECT_FALSE(fence);
  EXPECT_TRUE(fence.signaled());
  EXPECT_TRUE(fence.wait(0ns));
}

TEST_F(FenceTest, SignalsOnceTheCommandsBeforeItAreDone) {
  gl::Fence fence = gl::Fence::insert();
  ASSERT_TRUE(fence);
  EXPECT_TRUE(fence.wait(5s));
  EXPECT_TRUE(fence.signaled());
  gl::Fence moved = std::move(fence);
  EXPECT_FALSE(fence);
  EXPECT_TRUE(moved);
  moved.reset();
  EXPECT_FALSE(moved);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
