// Which renderers start the Viewport fast (ui/viewport_quality.h), and what
// each choice draws into.
#include <gtest/gtest.h>

#include "gl/loader.h"
#include "shader/build_worker.h"
#include "ui/viewport_quality.h"

namespace {

using ps::cli::ViewportQualityChoice;
using ps::ui::initialViewportQuality;
using ps::gl::isSoftwareRenderer;

TEST(ViewportQuality, SoftwareRenderersByName) {
  EXPECT_TRUE(isSoftwareRenderer("llvmpipe (LLVM 15.0.6, 256 bits)"));
  EXPECT_TRUE(isSoftwareRenderer("softpipe"));
  EXPECT_TRUE(isSoftwareRenderer("Google SwiftShader"));
  EXPECT_TRUE(isSoftwareRenderer("Mesa X11 Software Rasterizer"));
  EXPECT_FALSE(isSoftwareRenderer("NVIDIA H100 80GB HBM3/PCIe/SSE2"));
  EXPECT_FALSE(isSoftwareRenderer("AMD Radeon RX 7900 XTX (radeonsi, navi31, LLVM 15.0.7, DRM 3.54)"))
      << "radeonsi names LLVM too, and is a GPU";
  EXPECT_FALSE(isSoftwareRenderer("Mesa Intel(R) UHD Graphics 620 (KBL GT2)"));
}

TEST(ViewportQuality, AutoFollowsTheRendererAndAChoiceIsKept) {
  const auto soft = initialViewportQuality(ViewportQualityChoice::Auto, "llvmpipe", 4);
  EXPECT_TRUE(soft.fast);
  EXPECT_EQ(soft.samples(), 0);
  EXPECT_FALSE(soft.floatColour());
  const auto gpu = initialViewportQuality(ViewportQualityChoice::Auto, "NVIDIA H100", 4);
  EXPECT_FALSE(gpu.fast);
  EXPECT_EQ(gpu.samples(), 4);
  EXPECT_TRUE(gpu.floatColour());
  EXPECT_FALSE(initialViewportQuality(ViewportQualityChoice::Full, "llvmpipe", 8).fast);
  EXPECT_EQ(initialViewportQuality(ViewportQualityChoice::Full, "llvmpipe", 8).samples(), 8) << "--samples";
  EXPECT_TRUE(initialViewportQuality(ViewportQualityChoice::Fast, "NVIDIA H100", 4).fast);
}

}  // namespace

// The build thread's wait for Mesa's cache writes (shader/build_worker.h)
// follows the same test of the renderer.
TEST(BuildWorkerGrace, OnlyASoftwareRendererWaitsForTheCacheWrite) {
  using ps::live::BuildWorker;
  EXPECT_EQ(BuildWorker::cacheWriteGraceFor("llvmpipe (LLVM 15.0.6, 256 bits)"), BuildWorker::kCacheWriteGrace);
  EXPECT_GT(BuildWorker::kCacheWriteGrace.count(), 0);
  EXPECT_EQ(BuildWorker::cacheWriteGraceFor("NVIDIA H200/PCIe/SSE2").count(), 0);
}
