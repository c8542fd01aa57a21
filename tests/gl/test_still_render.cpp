// Stills in-process: a tiled render equals one drawn in a single target,
// transparency leaves the background at alpha 0, sizes beyond the limit are
// refused in words, and an export with overwrite off never replaces a file.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "export/still_export.h"
#include "gl_fixture.h"
#include "io/image_io.h"
#include "live/scene_session.h"
#include "render/still_render.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

class StillRenderTest : public test::GlTest {
 protected:
  void SetUp() override {
    test::GlTest::SetUp();
    if (IsSkipped() || HasFatalFailure()) return;
    live::SceneFiles files{test::sourcePath("shaders/displacement.vert"), test::sourcePath("shaders/phong.frag"),
                           test::sourcePath("images/lightprobe.jpg"), test::sourcePath("images/normalmap.png")};
    auto loaded = live::SceneSession::load({files, 48}, io::loadImage);
    ASSERT_TRUE(loaded) << loaded.error();
    session_.emplace(std::move(*loaded));
    ASSERT_TRUE(session_->shaders().history().back().ok) << session_->shaders().lastOutcome().report();
    dir_ = fs::temp_directory_path() / ("ps_still_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }

  Result<ps::Image> still(render::StillSettings settings, live::MeshKind mesh = live::MeshKind::Teapot) {
    const render::FrameInputs in{session_->shaders().program(), session_->mesh(mesh), camera_, params_,
                                 session_->textures()};
    return render::renderStill(in, settings);
  }

  std::optional<live::SceneSession> session_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
  fs::path dir_;
};

TEST_F(StillRenderTest, TilesPutTogetherEqualOneLargeTarget) {
  // 150x100 at 2x is 300x200 drawn; 64-pixel tiles cut it 5 x 4 ways, with
  // partial tiles at the right and bottom edges.
  auto whole = still({150, 100, 2, 4, false, 2048});
  auto tiled = still({150, 100, 2, 4, false, 64});
  ASSERT_TRUE(whole) << whole.error();
  ASSERT_TRUE(tiled) << tiled.error();
  int lit = 0, off = 0;
  double worst = 0.0;
  for (std::size_t i = 0; i < whole->pixels.size(); i += 4) {
    lit += whole->pixels[i + 2] > 0.05f;
    double d = 0.0;
    for (int c = 0; c < 4; ++c) d = std::max(d, double(std::abs(whole->pixels[i + c] - tiled->pixels[i + c])));
    worst = std::max(worst, d);
    off += d > 2.0 / 255.0;
  }
  EXPECT_GT(lit, 150 * 100 / 10) << "the teapot should fill part of the picture";
  // Shifted projections round a few edge samples the other way; nothing else may differ.
  EXPECT_LE(off, 150 * 100 / 500) << "worst difference " << worst;
}

TEST_F(StillRenderTest, TransparentBackgroundHasAlphaZeroAndTheObjectAlphaOne) {
  auto clear = still({64, 48, 1, 4, true});
  auto opaque = still({64, 48, 1, 4, false});
  ASSERT_TRUE(clear && opaque);
  EXPECT_FLOAT_EQ(clear->at(0, 0)[3], 0.0f);
  EXPECT_FLOAT_EQ(opaque->at(0, 0)[3], 1.0f);
  EXPECT_FLOAT_EQ(clear->at(32, 24)[3], 1.0f) << "the teapot sits in the middle";
}

TEST_F(StillRenderTest, SizesAndFactorsOutsideTheLimitsAreRefusedInWords) {
  auto big = still({render::kMaxStillSize + 1, 10, 1, 0, false});
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().find("8192"), std::string::npos) << big.error();
  auto factor = still({10, 10, 3, 0, false});
  ASSERT_FALSE(factor);
  EXPECT_NE(factor.error().find("1, 2 or 4"), std::string::npos) << factor.error();
}

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(StillRenderTest, ExportWithoutOverwriteCountsInsteadOfReplacing) {
  const render::FrameInputs in{session_->shaders().program(), session_->mesh(live::MeshKind::Teapot), camera_,
                               params_, session_->textures()};
  exporting::StillRequest request{dir_ / "shot.png", {32, 24, 1, 0, false}, {}, false};
  const exporting::SceneRecord record = exporting::captureScene(*session_, "test");
  auto first = exporting::exportStill(in, {}, request, record);
  ASSERT_TRUE(first) << first.error();
  EXPECT_EQ(*first, dir_ / "shot.png");
  const std::string before = bytesOf(*first);
  request.settings.width = 40;  // a different picture, so a replaced file would show
  auto second = exporting::exportStill(in, {}, request, record);
  ASSERT_TRUE(second) << second.error();
  EXPECT_EQ(*second, dir_ / "shot_0001.png");
  EXPECT_EQ(bytesOf(*first), before);
  auto third = exporting::exportStill(in, {}, request, record);
  ASSERT_TRUE(third) << third.error();
  EXPECT_EQ(*third, dir_ / "shot_0002.png");
  // Asked to, it does replace.
  request.overwrite = true;
  auto replaced = exporting::exportStill(in, {}, request, record);
  ASSERT_TRUE(replaced) << replaced.error();
  EXPECT_EQ(*replaced, dir_ / "shot.png");
  EXPECT_NE(bytesOf(*first), before);
}

}  // namespace
