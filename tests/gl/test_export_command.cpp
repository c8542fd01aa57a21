// Export through the real binary, as a user runs it: every format, the
// supersampling filter against a plain render filtered here, the metadata
// round trip (`render --from-image`), sequences, the raw stdout stream, and
// the failures a user can fix. Scenes are small (64x48, 64x64 quads) so the
// whole file runs in seconds on llvmpipe.
#include <gtest/gtest.h>

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "export/scene_record.h"
#include "gl_fixture.h"
#include "io/image_io.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using test::RunResult;
using test::runProgram;

constexpr int kExitInput = 2;  // app/cli/exit_codes.h

class ExportCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(PS_APP_BINARY)) << PS_APP_BINARY;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("ps_export_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    ASSERT_TRUE(fs::create_directories(dir_));
    // Copies, so a test can edit a source after rendering.
    for (const char* name : {"displacement.vert", "phong.frag"})
      fs::copy_file(test::sourcePath(std::string("shaders/") + name), dir_ / name);
    for (const char* name : {"lightprobe.jpg", "normalmap.png"})
      fs::copy_file(test::sourcePath(std::string("images/") + name), dir_ / name);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // render with the copied scene, small, plus extra arguments.
  RunResult render(std::vector<std::string> extra) {
    std::vector<std::string> args{"render",      (dir_ / "displacement.vert").string(), (dir_ / "phong.frag").string(),
                                  (dir_ / "lightprobe.jpg").string(), (dir_ / "normalmap.png").string(),
                                  "--plane-quads", "64"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runProgram(args);
  }

  ps::Image load(const fs::path& file) {
    auto image = io::loadImage(file);
    EXPECT_TRUE(image) << image.error();
    return image ? std::move(*image) : ps::Image();
  }

  fs::path dir_;
};

double maxDifference(const ps::Image& a, const ps::Image& b) {
  if (a.width != b.width || a.height != b.height || a.channels != b.channels) return 1e9;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
  return worst;
}

// The test's own box filter: the mean of each factor x factor block.
ps::Image boxDown(const ps::Image& in, int factor) {
  ps::Image out(in.width / factor, in.height / factor, in.channels);
  for (int y = 0; y < out.height; ++y)
    for (int x = 0; x < out.width; ++x)
      for (int c = 0; c < in.channels; ++c) {
        double sum = 0.0;
        for (int j = 0; j < factor; ++j)
          for (int i = 0; i < factor; ++i) sum += in.at(x * factor + i, y * factor + j)[c];
        out.at(x, y)[c] = float(sum / (factor * factor));
      }
  return out;
}

struct FormatCase {
  const char* file;
  std::vector<std::string> options;
  int channels;
};

TEST_F(ExportCommandTest, EveryFormatWritesWithTheRightSizeAndChannels) {
  PS_REQUIRE_GL_CONTEXT();
  const std::vector<FormatCase> cases = {{"a.png", {}, 4},
                                         {"b16.png", {"--bits", "16"}, 4},
                                         {"c.jpg", {"--quality", "80"}, 3},
                                         {"d.exr", {}, 4},
                                         {"e32.exr", {"--bits", "32"}, 4},
                                         {"f.tif", {}, 4},
                                         {"g16.tif", {"--bits", "16"}, 4}};
  for (const auto& c : cases) {
    std::vector<std::string> args{"--size", "64x48", "--out", (dir_ / c.file).string()};
    args.insert(args.end(), c.options.begin(), c.options.end());
    const RunResult run = render(args);
    ASSERT_EQ(run.exitCode, 0) << c.file << "\n" << run.output;
    const ps::Image image = load(dir_ / c.file);
    EXPECT_EQ(image.width, 64) << c.file;
    EXPECT_EQ(image.height, 48) << c.file;
    EXPECT_EQ(image.channels, c.channels) << c.file;
  }
  // A lower JPEG quality is a smaller file of the same picture.
  ASSERT_EQ(render({"--size", "64x48", "--quality", "20", "--out", (dir_ / "low.jpg").string()}).exitCode, 0);
  EXPECT_LT(fs::file_size(dir_ / "low.jpg"), fs::file_size(dir_ / "c.jpg"));
}

TEST_F(ExportCommandTest, SupersampledExportMatchesAPlainRenderFilteredDown) {
  PS_REQUIRE_GL_CONTEXT();
  for (int factor : {2, 4}) {
    const std::string big = std::to_string(64 * factor) + "x" + std::to_string(48 * factor);
    const fs::path plain = dir_ / ("plain" + std::to_string(factor) + ".exr");
    const fs::path super = dir_ / ("super" + std::to_string(factor) + ".exr");
    ASSERT_EQ(render({"--size", big, "--bits", "32", "--out", plain.string()}).exitCode, 0);
    const RunResult run =
        render({"--size", "64x48", "--supersample", std::to_string(factor), "--bits", "32", "--out", super.string()});
    ASSERT_EQ(run.exitCode, 0) << run.output;
    const ps::Image expected = boxDown(load(plain), factor);
    const ps::Image got = load(super);
    ASSERT_EQ(got.width, 64);
    // Float EXR on both sides: the only difference is summation order.
    EXPECT_LT(maxDifference(expected, got), 1e-5) << "factor " << factor;
  }
}

TEST_F(ExportCommandTest, FromImageRendersTheSameImagePixelForPixel) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path shot = dir_ / "shot.png";
  RunResult first = render({"--size", "80x60", "--mesh", "teapot", "--time", "0.7", "--supersample", "2", "--set",
                            "shininess=8", "--set", "materialDiffuse=0.9,0.2,0.1", "--out", shot.string()});
  ASSERT_EQ(first.exitCode, 0) << first.output;
  const fs::path plainDefault = dir_ / "default.png";
  ASSERT_EQ(render({"--size", "80x60", "--out", plainDefault.string()}).exitCode, 0);

  // Nothing but the image: every setting comes from its record.
  const fs::path again = dir_ / "again.png";
  const RunResult second = runProgram({"render", "--from-image", shot.string(), "--out", again.string()});
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_EQ(second.output.find("has changed"), std::string::npos) << second.output;
  const ps::Image a = load(shot), b = load(again);
  EXPECT_EQ(maxDifference(a, b), 0.0);
  EXPECT_GT(maxDifference(a, load(plainDefault)), 0.1) << "the settings did not reach the first render";

  auto metadata = io::readImageMetadata(again);
  ASSERT_TRUE(metadata) << metadata.error();
  auto record = exporting::sceneRecordFromJson(metadata->at(exporting::kSceneRecordKey));
  ASSERT_TRUE(record) << record.error();
  EXPECT_EQ(record->scene.mesh, live::MeshKind::Teapot);
  EXPECT_FLOAT_EQ(record->scene.time, 0.7f);
  EXPECT_EQ(record->output.supersample, 2);
  EXPECT_NE(record->uniforms.find("shininess"), std::string::npos);
}

TEST_F(ExportCommandTest, FromImageSaysWhichSourceChanged) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path shot = dir_ / "shot.png";
  ASSERT_EQ(render({"--size", "32x24", "--out", shot.string()}).exitCode, 0);
  std::ofstream(dir_ / "phong.frag", std::ios::app) << "// an edit after the export\n";
  const RunResult run = runProgram({"render", "--from-image", shot.string(), "--out", (dir_ / "b.png").string()});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("fragment shader " + (dir_ / "phong.frag").string() + " has changed"), std::string::npos)
      << run.output;
  EXPECT_EQ(run.output.find("vertex shader " + (dir_ / "displacement.vert").string() + " has changed"),
            std::string::npos)
      << run.output;
}

TEST_F(ExportCommandTest, FromImageRefusesAnImageWithoutARecordAndExtraSceneOptions) {
  const fs::path plain = dir_ / "plain.png";
  ASSERT_TRUE(io::writeImage(plain, test::solidImage(4, 4, {1.0f, 0.0f, 0.0f})));
  RunResult run = runProgram({"render", "--from-image", plain.string(), "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("holds no ProgrammableShading scene record"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.png"));
  run = runProgram({"render", "--from-image", plain.string(), "--mesh", "teapot", "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("excludes"), std::string::npos) << run.output;
}

TEST_F(ExportCommandTest, AStillIntoAMissingFolderMakesTheFolder) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path file = dir_ / "missing" / "deeper" / "x.png";
  const RunResult run = render({"--size", "16x16", "--out", file.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_EQ(load(file).width, 16);
  EXPECT_NE(run.output.find("; made the folder " + file.parent_path().string() + "\n"), std::string::npos)
      << run.output;
}

TEST_F(ExportCommandTest, AnUnwritableTargetGivesAClearErrorAndNoFile) {
  PS_REQUIRE_GL_CONTEXT();
  std::ofstream(dir_ / "file") << "not a directory";
  RunResult run = render({"--size", "16x16", "--out", (dir_ / "file" / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("not a directory"), std::string::npos) << run.output;
  for (const auto& entry : fs::directory_iterator(dir_))
    EXPECT_EQ(entry.path().filename().string().find(".tmp"), std::string::npos) << entry.path();
}

// A full disk: a 64 KiB tmpfs cannot hold a 512x512 float EXR (4 MiB). Making
// one needs the right to mount, which root has here and in CI; elsewhere the
// test skips and says so.
TEST_F(ExportCommandTest, AFullDiskGivesAClearErrorAndNoFile) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path small = dir_ / "small";
  fs::create_directories(small);
  if (::mount("tmpfs", small.c_str(), "tmpfs", 0, "size=64k") != 0)
    GTEST_SKIP() << "cannot mount a small tmpfs to fill (" << std::strerror(errno) << "); needs root";
  const RunResult run = render({"--size", "512x512", "--bits", "32", "--out", (small / "big.exr").string()});
  std::vector<std::string> left;
  for (const auto& entry : fs::directory_iterator(small)) left.push_back(entry.path().filename().string());
  ::umount(small.c_str());
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("cannot write " + (small / "big.exr").string()), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("the disk is full"), std::string::npos) << run.output;
  EXPECT_TRUE(left.empty()) << "left behind: " << left.front();
}

TEST_F(ExportCommandTest, ASequenceIsNumberedSizedAndAnimated) {
  PS_REQUIRE_GL_CONTEXT();
  const RunResult run = render({"--size", "64x48", "--frames", "10", "--fps", "10", "--time", "1",
                                "--out", (dir_ / "seq" / "frame_%04d.png").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("10/10 frames"), std::string::npos) << run.output;
  ps::Image previous;
  for (int i = 0; i < 10; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%04d.png", i);
    const ps::Image frame = load(dir_ / "seq" / name);
    ASSERT_EQ(frame.width, 64) << name;
    ASSERT_EQ(frame.height, 48) << name;
    // displacement.vert moves with time: each frame differs from the last.
    if (i > 0) {
      EXPECT_GT(maxDifference(frame, previous), 0.05) << name;
    }
    previous = frame;
  }
  EXPECT_FALSE(fs::exists(dir_ / "seq" / "frame_0010.png"));
  auto metadata = io::readImageMetadata(dir_ / "seq" / "frame_0003.png");
  ASSERT_TRUE(metadata) << metadata.error();
  auto record = exporting::sceneRecordFromJson(metadata->at(exporting::kSceneRecordKey));
  ASSERT_TRUE(record) << record.error();
  EXPECT_FLOAT_EQ(record->scene.time, 1.3f);
}

TEST_F(ExportCommandTest, SyncAndAsyncReadbackWriteTheSameFrames) {
  PS_REQUIRE_GL_CONTEXT();
  for (const char* mode : {"sync", "async"}) {
    const RunResult run = render({"--size", "48x32", "--frames", "5", "--readback", mode, "--out",
                                  (dir_ / mode / "f_%02d.png").string()});
    ASSERT_EQ(run.exitCode, 0) << run.output;
  }
  for (int i = 0; i < 5; ++i) {
    const std::string name = "f_0" + std::to_string(i) + ".png";
    EXPECT_EQ(maxDifference(load(dir_ / "sync" / name), load(dir_ / "async" / name)), 0.0) << name;
  }
}

TEST_F(ExportCommandTest, TheStdoutStreamHasTheExactByteCountAndTheFramesPixels) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path raw = dir_ / "frames.rgba";
  std::string command = std::string("'") + PS_APP_BINARY + "' render '" + (dir_ / "displacement.vert").string() +
                        "' '" + (dir_ / "phong.frag").string() + "' '" + (dir_ / "lightprobe.jpg").string() + "' '" +
                        (dir_ / "normalmap.png").string() +
                        "' --plane-quads 64 --size 32x24 --frames 3 --out - > '" + raw.string() + "' 2> '" +
                        (dir_ / "err.txt").string() + "'";
  ASSERT_EQ(std::system(command.c_str()), 0) << test::readFileText(dir_ / "err.txt");
  ASSERT_EQ(fs::file_size(raw), 3u * 32u * 24u * 4u);
  EXPECT_NE(test::readFileText(dir_ / "err.txt").find("wrote 3 frames to the output stream (32x24, raw 8-bit RGBA)"),
            std::string::npos)
      << test::readFileText(dir_ / "err.txt");
  // The second frame's bytes are the 8-bit PNG of the same frame.
  ASSERT_EQ(render({"--size", "32x24", "--frames", "3", "--out", (dir_ / "p_%d.png").string()}).exitCode, 0);
  const ps::Image png = load(dir_ / "p_1.png");
  std::ifstream in(raw, std::ios::binary);
  std::vector<unsigned char> bytes(std::size_t(fs::file_size(raw)));
  in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(bytes.size()));
  const std::size_t frame = 32u * 24u * 4u;
  int mismatches = 0;
  for (std::size_t i = 0; i < frame; ++i)
    mismatches += bytes[frame + i] != (unsigned char)(png.pixels[i] * 255.0f + 0.5f);
  EXPECT_EQ(mismatches, 0);
}

TEST_F(ExportCommandTest, ASequenceNeedsAFrameNumberInItsName) {
  PS_REQUIRE_GL_CONTEXT();
  const RunResult run = render({"--size", "16x16", "--frames", "2", "--out", (dir_ / "x.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("frame number"), std::string::npos) << run.output;
}

// The number of lines in `text` that start with `start`.
int linesStartingWith(const std::string& text, const std::string& start) {
  int count = 0;
  for (std::size_t at = 0; at < text.size();) {
    const std::size_t end = text.find('\n', at);
    count += text.compare(at, start.size(), start) == 0;
    at = end == std::string::npos ? text.size() : end + 1;
  }
  return count;
}

TEST_F(ExportCommandTest, AStillSaysWhatItWroteInOneLineUnlessQuiet) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path png = dir_ / "said.png";
  RunResult run = render({"--size", "64x48", "--out", png.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("wrote " + png.string() + " (64x48, 8-bit PNG)\n"), std::string::npos) << run.output;
  EXPECT_EQ(linesStartingWith(run.output, "wrote "), 1) << run.output;
  const fs::path exr = dir_ / "said.exr";
  run = render({"--size", "32x24", "--supersample", "2", "--bits", "32", "--out", exr.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("wrote " + exr.string() + " (32x24, 32-bit float OpenEXR, 2x supersampled)\n"),
            std::string::npos)
      << run.output;

  const fs::path quiet = dir_ / "quiet.png";
  run = render({"--size", "64x48", "--quiet", "--out", quiet.string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(quiet));
  EXPECT_EQ(run.output.find("wrote"), std::string::npos) << run.output;
  // Quiet is only about success: a failure is still said.
  run = render({"--size", "64x48", "--quiet", "--out", (dir_ / "x.gif").string()});
  EXPECT_EQ(run.exitCode, kExitInput);
  EXPECT_NE(run.output.find("unknown image format '.gif'"), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "x.gif"));
}

TEST_F(ExportCommandTest, ASequenceSaysTheCountAndThePatternUnlessQuiet) {
  PS_REQUIRE_GL_CONTEXT();
  const std::string pattern = (dir_ / "seq" / "f_%02d.jpg").string();
  RunResult run = render({"--size", "32x24", "--frames", "3", "--quality", "80", "--out", pattern});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("wrote 3 frames to " + pattern + " (32x24, 8-bit JPEG, quality 80); made the folder " +
                            (dir_ / "seq").string() + "\n"),
            std::string::npos)
      << run.output;
  EXPECT_EQ(linesStartingWith(run.output, "wrote "), 1) << run.output;

  const std::string quiet = (dir_ / "q_%d.png").string();
  run = render({"--size", "32x24", "--frames", "2", "--quiet", "--out", quiet});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir_ / "q_1.png"));
  EXPECT_EQ(run.output.find("wrote"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("frames in"), std::string::npos) << "no progress line when quiet:\n" << run.output;
}

}  // namespace

namespace {

// A sequence split in two (`--frame-range`) over two runs writes the files
// one run writes: the same names, the same pixels, the same record times.
TEST(FrameRangeCommand, TwoHalvesEqualOneWholeRun) {
  const fs::path dir = fs::temp_directory_path() / ("ps_frame_range_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string vert = test::sourcePath("shaders/displacement.vert").string();
  const std::string frag = test::sourcePath("shaders/phong.frag").string();
  const auto run = [&](const std::string& out, std::vector<std::string> extra) {
    std::vector<std::string> args{"render", vert, frag, "--size", "64x48", "--frames", "6", "--fps", "4",
                                  "--quiet", "--out", (dir / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return test::runProgram(args);
  };
  ASSERT_EQ(run("whole/f_%02d.png", {}).exitCode, 0);
  ASSERT_EQ(run("split/f_%02d.png", {"--frame-range", "3-5"}).exitCode, 0);
  EXPECT_FALSE(fs::exists(dir / "split/f_02.png")) << "the second half wrote a frame of the first";
  ASSERT_EQ(run("split/f_%02d.png", {"--frame-range", "0-2"}).exitCode, 0);
  for (int i = 0; i < 6; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "f_%02d.png", i);
    auto whole = io::loadImage(dir / "whole" / name);
    auto split = io::loadImage(dir / "split" / name);
    ASSERT_TRUE(whole.ok() && split.ok()) << name;
    EXPECT_EQ(whole->pixels, split->pixels) << name;
    auto a = io::readImageMetadata(dir / "whole" / name), b = io::readImageMetadata(dir / "split" / name);
    ASSERT_TRUE(a.ok() && b.ok()) << name;
    EXPECT_EQ(a->at(exporting::kSceneRecordKey), b->at(exporting::kSceneRecordKey)) << name;
  }
  // The frames differ from one another: time moves, so the test compares something.
  auto first = io::loadImage(dir / "whole/f_00.png"), last = io::loadImage(dir / "whole/f_05.png");
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_NE(first->pixels, last->pixels);
  const auto outside = run("x/f_%02d.png", {"--frame-range", "4-9"});
  EXPECT_EQ(outside.exitCode, 2);
  EXPECT_NE(outside.output.find("frames 4-9 are not all in the 6-frame sequence (frames 0-5)"), std::string::npos)
      << outside.output;
  fs::remove_all(dir);
}

}  // namespace
