// The real program with the meshes of issue 11, run as a user would:
// a fragment shader alone (`render shader.frag`), built-in meshes, and OBJ
// files: what they draw, that an image made from one is made again by
// --from-image, and that a bad OBJ file stops the render in words.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdio>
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

// Red and green are the pixel's place, blue the frame's index over 10.
const char* const kGradient = R"glsl(#version 330 core
uniform vec2 resolution;
uniform int frame;
out vec4 fragColor;
void main() { fragColor = vec4(gl_FragCoord.xy / resolution, float(frame) / 10.0, 1.0); }
)glsl";

class MeshCommandTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(PS_APP_BINARY)) << PS_APP_BINARY;
    dir_ = fs::temp_directory_path() /
           ("ps_mesh_command_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    ASSERT_TRUE(fs::create_directories(dir_));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  ps::Image load(const fs::path& file) {
    auto image = io::loadImage(file);
    EXPECT_TRUE(image) << image.error();
    return image ? std::move(*image) : ps::Image();
  }
  fs::path dir_;
};

double maxDifference(const ps::Image& a, const ps::Image& b) {
  if (a.width != b.width || a.height != b.height) return 1e9;
  double worst = 0.0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) worst = std::max(worst, double(std::abs(a.pixels[i] - b.pixels[i])));
  return worst;
}

// The largest distance from the gradient at every pixel centre.
double gradientError(const ps::Image& image, double blue) {
  double worst = 0.0;
  for (int y = 0; y < image.height; ++y)
    for (int x = 0; x < image.width; ++x) {
      const float* p = image.at(x, y);
      worst = std::max({worst, std::abs(p[0] - (x + 0.5) / image.width),
                        std::abs(p[1] - (image.height - y - 0.5) / image.height), std::abs(p[2] - blue)});
    }
  return worst;
}

TEST_F(MeshCommandTest, AFragmentShaderAloneSpansTheImageAndSeesTheFrameIndex) {
  PS_REQUIRE_GL_CONTEXT();
  const fs::path shader = write("gradient.frag", kGradient);
  const RunResult run = runProgram({"render", shader.string(), "--size", "40x30", "--bits", "16", "--frames", "3",
                                    "--out", (dir_ / "f_%04d.png").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  for (int i = 0; i < 3; ++i) {
    char name[32];
    std::snprintf(name, sizeof name, "f_%04d.png", i);
    const ps::Image frame = load(dir_ / name);
    ASSERT_EQ(frame.width, 40);
    EXPECT_LT(gradientError(frame, i / 10.0), 2e-3) << name;
  }
  // Supersampled 4 times, 2400x2000 drawn pixels: in tiles, and still one gradient.
  const RunResult big = runProgram({"render", shader.string(), "--size", "600x500", "--supersample", "4", "--samples",
                                    "0", "--bits", "16", "--out", (dir_ / "big.png").string()});
  ASSERT_EQ(big.exitCode, 0) << big.output;
  EXPECT_LT(gradientError(load(dir_ / "big.png"), 0.0), 2e-3);
  auto metadata = io::readImageMetadata(dir_ / "big.png");
  ASSERT_TRUE(metadata) << metadata.error();
  auto record = exporting::sceneRecordFromJson(metadata->at(exporting::kSceneRecordKey));
  ASSERT_TRUE(record) << record.error();
  EXPECT_EQ(record->scene.mesh, MeshKind::Quad);
  ASSERT_NE(record->find("vertex shader"), nullptr);
  EXPECT_EQ(fs::path(record->find("vertex shader")->path).filename(), "quad.vert");
}

TEST_F(MeshCommandTest, TheBuiltInMeshesDrawDifferentPictures) {
  PS_REQUIRE_GL_CONTEXT();
  std::vector<ps::Image> images;
  for (const char* mesh : {"plane", "sphere", "cube", "torus"}) {
    const fs::path out = dir_ / (std::string(mesh) + ".png");
    const RunResult run = runProgram({"render", "--mesh", mesh, "--size", "64x48", "--out", out.string()});
    ASSERT_EQ(run.exitCode, 0) << mesh << ": " << run.output;
    images.push_back(load(out));
  }
  for (std::size_t i = 0; i < images.size(); ++i)
    for (std::size_t j = i + 1; j < images.size(); ++j) EXPECT_GT(maxDifference(images[i], images[j]), 0.1) << i << " " << j;
  // The torus has a hole in the middle, the sphere does not.
  EXPECT_LT(images[3].at(32, 24)[2], 0.02f) << "the torus's hole is not empty";
  EXPECT_GT(images[1].at(32, 24)[2], 0.1f) << "the sphere's middle is empty";
}

TEST_F(MeshCommandTest, AnObjMeshDrawsAndFromImageDrawsItAgain) {
  PS_REQUIRE_GL_CONTEXT();
  // Every file beside the image, so that --from-image may read them all
  // wherever the test runs (a record's files outside the image's folder and
  // the current one are not read).
  fs::copy_file(test::sourcePath("assets/meshes/boat.obj"), dir_ / "boat.obj");
  std::vector<std::string> files;
  for (const char* name : {"shaders/default.vert", "shaders/phong.frag", "images/lightprobe.jpg", "images/normalmap.png"}) {
    files.push_back((dir_ / fs::path(name).filename()).string());
    fs::copy_file(test::sourcePath(name), files.back());
  }
  const fs::path shot = dir_ / "boat.png";
  const RunResult first = runProgram({"render", files[0], files[1], files[2], files[3], "--mesh",
                                      (dir_ / "boat.obj").string(), "--size", "80x60", "--out", shot.string()});
  ASSERT_EQ(first.exitCode, 0) << first.output;
  EXPECT_EQ(first.output.find("warning"), std::string::npos) << first.output;
  const fs::path plane = dir_ / "plane.png";
  ASSERT_EQ(runProgram({"render", files[0], files[1], files[2], files[3], "--size", "80x60", "--out", plane.string()})
                .exitCode,
            0);
  EXPECT_GT(maxDifference(load(shot), load(plane)), 0.1) << "the boat draws as the plane";

  auto metadata = io::readImageMetadata(shot);
  ASSERT_TRUE(metadata) << metadata.error();
  auto record = exporting::sceneRecordFromJson(metadata->at(exporting::kSceneRecordKey));
  ASSERT_TRUE(record) << record.error();
  EXPECT_EQ(record->scene.mesh, MeshKind::Obj);
  ASSERT_NE(record->find("mesh"), nullptr);
  EXPECT_EQ(record->find("mesh")->path, "boat.obj") << "stored relative to the image, as the shaders are";

  const fs::path again = dir_ / "again.png";
  const RunResult second = runProgram({"render", "--from-image", shot.string(), "--out", again.string()});
  ASSERT_EQ(second.exitCode, 0) << second.output;
  EXPECT_EQ(maxDifference(load(shot), load(again)), 0.0);

  std::ofstream(dir_ / "boat.obj", std::ios::app) << "# edited\n";
  const RunResult changed = runProgram({"render", "--from-image", shot.string(), "--out", again.string()});
  EXPECT_NE(changed.output.find("boat.obj has changed since the image was made"), std::string::npos)
      << changed.output;
}

TEST_F(MeshCommandTest, NoFitKeepsTheFilesUnits) {
  PS_REQUIRE_GL_CONTEXT();
  // A small triangle far off to the side: fitted it fills the view, in its
  // own units it is out of sight.
  const fs::path far = write("far.obj", "v 100 0 100\nv 101 0 100\nv 100 0 99\nf 1 2 3\n");
  ASSERT_EQ(runProgram({"render", "--mesh", far.string(), "--size", "48x36", "--out", (dir_ / "fit.png").string()})
                .exitCode,
            0);
  const RunResult kept = runProgram(
      {"render", "--mesh", far.string(), "--no-fit", "--size", "48x36", "--out", (dir_ / "kept.png").string()});
  ASSERT_EQ(kept.exitCode, 0) << kept.output;
  EXPECT_NE(kept.output.find("no uvs"), std::string::npos) << kept.output;
  double fitted = 0.0, own = 0.0;
  const ps::Image a = load(dir_ / "fit.png"), b = load(dir_ / "kept.png");
  for (std::size_t i = 0; i < a.pixels.size(); ++i) fitted += a.pixels[i];
  for (std::size_t i = 0; i < b.pixels.size(); ++i) own += b.pixels[i];
  EXPECT_GT(fitted, own + 10.0) << "--no-fit changed nothing";
  EXPECT_NEAR(own, 48.0 * 36.0, 1e-3) << "only the alpha of a black background";
}

TEST_F(MeshCommandTest, ABadObjFileIsExitTwoWithTheFileAndLineAndNoImage) {
  const fs::path bad = write("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  const fs::path out = dir_ / "out.png";
  const RunResult run = runProgram({"render", "--mesh", bad.string(), "--out", out.string()});
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("bad.obj:3: position index 7 names none of the file's 2 positions"), std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(out));
  const RunResult gone = runProgram({"render", "--mesh", (dir_ / "gone.obj").string(), "--out", out.string()});
  EXPECT_EQ(gone.exitCode, kExitInput);
  EXPECT_NE(gone.output.find("gone.obj"), std::string::npos) << gone.output;
  const RunResult named = runProgram({"render", "--mesh", "cone", "--out", out.string()});
  EXPECT_EQ(named.exitCode, kExitInput);
  EXPECT_NE(named.output.find("unknown mesh 'cone'"), std::string::npos) << named.output;
}

}  // namespace
