// Stills in-process: a tiled render equals one drawn in a single target,
// transparency leaves the background at alpha 0, sizes beyond the limit are
// refused in words, an export with overwrite off never replaces a file, and
// the export entry point chooses the format, makes folders and records.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "export/export_entry.h"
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

  // width x height at supersample, multisampled by samples, in tiles of at most maxTile.
  Result<ps::Image> still(int width, int height, int supersample, int samples, bool transparent,
                          int maxTile = render::kMaxTile) {
    const render::FrameInputs in{session_->shaders().program(), session_->mesh(live::MeshKind::Teapot), camera_,
                                 params_, session_->textures()};
    OutputSpec output;
    output.width = width;
    output.height = height;
    output.supersample = supersample;
    output.samples = samples;
    output.transparent = transparent;
    return render::renderStill(in, output, {}, maxTile);
  }

  std::optional<live::SceneSession> session_;
  render::OrbitCamera camera_;
  render::SceneParams params_ = render::defaultSceneParams();
  fs::path dir_;
};

TEST_F(StillRenderTest, TilesPutTogetherEqualOneLargeTarget) {
  // 150x100 at 2x is 300x200 drawn; 64-pixel tiles cut it 5 x 4 ways, with
  // partial tiles at the right and bottom edges.
  auto whole = still(150, 100, 2, 4, false, 2048);
  auto tiled = still(150, 100, 2, 4, false, 64);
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
  auto clear = still(64, 48, 1, 4, true);
  auto opaque = still(64, 48, 1, 4, false);
  ASSERT_TRUE(clear && opaque);
  EXPECT_FLOAT_EQ(clear->at(0, 0)[3], 0.0f);
  EXPECT_FLOAT_EQ(opaque->at(0, 0)[3], 1.0f);
  EXPECT_FLOAT_EQ(clear->at(32, 24)[3], 1.0f) << "the teapot sits in the middle";
}

TEST_F(StillRenderTest, SizesAndFactorsOutsideTheLimitsAreRefusedInWords) {
  auto big = still(render::kMaxStillSize + 1, 10, 1, 0, false);
  ASSERT_FALSE(big);
  EXPECT_NE(big.error().find("8192"), std::string::npos) << big.error();
  auto factor = still(10, 10, 3, 0, false);
  ASSERT_FALSE(factor);
  EXPECT_NE(factor.error().find("1, 2 or 4"), std::string::npos) << factor.error();
}

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

TEST_F(StillRenderTest, ExportWithoutOverwriteCountsInsteadOfReplacing) {
  const exporting::ExportSource source{*session_, {}, params_, "test"};
  exporting::StillRequest request;
  request.out = dir_ / "shot.png";
  request.scene.mesh = live::MeshKind::Teapot;
  request.output.width = 32;
  request.output.height = 24;
  request.output.samples = 0;
  request.overwrite = false;
  auto first = exporting::exportStill(source, request);
  ASSERT_TRUE(first) << first.error();
  EXPECT_EQ(first->file, dir_ / "shot.png");
  EXPECT_TRUE(first->madeFolder.empty());
  const std::string before = bytesOf(first->file);
  request.output.width = 40;  // a different picture, so a replaced file would show
  auto second = exporting::exportStill(source, request);
  ASSERT_TRUE(second) << second.error();
  EXPECT_EQ(second->file, dir_ / "shot_0001.png");
  EXPECT_EQ(bytesOf(first->file), before);
  auto third = exporting::exportStill(source, request);
  ASSERT_TRUE(third) << third.error();
  EXPECT_EQ(third->file, dir_ / "shot_0002.png");
  // Asked to, it does replace.
  request.overwrite = true;
  auto replaced = exporting::exportStill(source, request);
  ASSERT_TRUE(replaced) << replaced.error();
  EXPECT_EQ(replaced->file, dir_ / "shot.png");
  EXPECT_NE(bytesOf(first->file), before);
}

// The entry point chooses the format, makes the folder and records the
// scene value and output spec it was given, for the window and the
// command line alike.
TEST_F(StillRenderTest, TheEntryPointChoosesTheFormatMakesTheFolderAndRecordsTheScene) {
  const exporting::ExportSource source{*session_, {}, params_, "test"};
  exporting::StillRequest request;
  request.out = dir_ / "new" / "folder" / "shot.JPG";
  request.scene.mesh = live::MeshKind::Teapot;
  request.scene.time = 1.25f;
  request.scene.camera.yaw = 0.5f;
  request.output.width = 24;
  request.output.height = 16;
  request.output.transparent = true;  // JPEG has no alpha: written opaque, and recorded so
  request.output.jpegQuality = 70;
  auto written = exporting::exportStill(source, request);
  ASSERT_TRUE(written) << written.error();
  EXPECT_EQ(written->file, request.out);
  EXPECT_EQ(written->madeFolder, dir_ / "new" / "folder");
  EXPECT_EQ(written->output.format, ImageFormat::Jpeg);
  EXPECT_FALSE(written->output.transparent);
  auto metadata = io::readImageMetadata(written->file);
  ASSERT_TRUE(metadata) << metadata.error();
  auto record = exporting::sceneRecordFromJson(metadata->at(exporting::kSceneRecordKey));
  ASSERT_TRUE(record) << record.error();
  EXPECT_EQ(record->scene.mesh, live::MeshKind::Teapot);
  EXPECT_FLOAT_EQ(record->scene.time, 1.25f);
  EXPECT_FLOAT_EQ(record->scene.camera.yaw, 0.5f);
  EXPECT_EQ(record->scene.planeQuads, 48) << "the session's plane";
  EXPECT_EQ(record->output.width, 24);
  EXPECT_FALSE(record->output.transparent);
  EXPECT_EQ(record->program, "test");

  request.out = dir_ / "shot.gif";
  auto refused = exporting::exportStill(source, request);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("unknown image format '.gif'"), std::string::npos) << refused.error();
  EXPECT_FALSE(fs::exists(request.out));
}

}  // namespace
