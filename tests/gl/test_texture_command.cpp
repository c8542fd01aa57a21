// Texture slots through the real binary's `render`, as a user runs it:
//   ProgrammableShading render tex.frag --set tex=four.png --out out.png
// the image lands as the shader samples it, a preset and a @texture
// default bind one too, the record carries the image with its hash and
// --from-image draws the same picture again; and every bad input (a
// missing image, a name that is no sampler2D, a missing default) is exit 2
// in words with no image written.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;
using test::runProgram;

constexpr int kExitInput = 2;  // app/cli/exit_codes.h

const char* const kShader = R"(#version 330 core
uniform vec2 resolution;
uniform float gain;       // @default(1)
uniform sampler2D tex;    // @filter(nearest)
uniform sampler2D normalMap;
out vec4 fragColor;
void main() { fragColor = vec4(texture(tex, gl_FragCoord.xy / resolution).rgb * gain, 1.0); }
)";

class TextureCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GL_CONTEXT();
    dir_ = fs::temp_directory_path() / ("ps_texture_command_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    write("tex.frag", kShader);
    ps::Image four(2, 2, 3);
    four.pixels = {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};  // red, green over blue, white
    ASSERT_TRUE(io::writeImage(dir_ / "four.png", four));
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  void write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  test::RunResult render(std::vector<std::string> extra, const std::string& out = "out.png") {
    std::vector<std::string> args = {"render", (dir_ / "tex.frag").string(), "--out", (dir_ / out).string(),
                                     "--size", "32x32", "--samples", "0"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runProgram(args);
  }
  // The four quadrants of a written image: bottom left is the blue texel.
  void expectQuadrants(const fs::path& file) {
    auto image = io::loadImage(file);
    ASSERT_TRUE(image) << image.error();
    const glm::dvec4 topLeft = test::pixel(*image, 4, 4), bottomLeft = test::pixel(*image, 4, 28);
    const glm::dvec4 topRight = test::pixel(*image, 28, 4), bottomRight = test::pixel(*image, 28, 28);
    EXPECT_GT(topLeft.r, 0.95);
    EXPECT_LT(topLeft.g + topLeft.b, 0.05);
    EXPECT_GT(topRight.g, 0.95);
    EXPECT_LT(topRight.r + topRight.b, 0.05);
    EXPECT_GT(bottomLeft.b, 0.95);
    EXPECT_LT(bottomLeft.r + bottomLeft.g, 0.05);
    EXPECT_GT(bottomRight.r + bottomRight.g + bottomRight.b, 2.9);
  }
  fs::path dir_;
};

TEST_F(TextureCommand, SetBindsAnImageAndTheRecordDrawsItAgain) {
  const auto run = render({"--set", "tex=" + (dir_ / "four.png").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  expectQuadrants(dir_ / "out.png");

  auto metadata = io::readImageMetadata(dir_ / "out.png");
  ASSERT_TRUE(metadata) << metadata.error();
  const std::string& record = metadata->at("ProgrammableShading:scene");
  EXPECT_NE(record.find("\"role\": \"texture tex\""), std::string::npos) << record;
  EXPECT_NE(record.find("\"path\": \"four.png\""), std::string::npos) << "relative to the image:\n" << record;
  EXPECT_NE(record.find("fnv1a64:"), std::string::npos) << record;

  // The shaders and images of the fragment-alone mode are the program's, outside the image's folder.
  const auto again = runProgram({"render", "--from-image", (dir_ / "out.png").string(), "--out",
                                 (dir_ / "again.png").string(), "--allow-outside-paths"});
  ASSERT_EQ(again.exitCode, 0) << again.output;
  expectQuadrants(dir_ / "again.png");
}

// The record names the image each slot showed, and a render from it binds
// exactly those: a shader whose default has since changed (to a file that
// is not there) still draws the recorded image, with a warning that it changed.
TEST_F(TextureCommand, TheRecordsImageWinsOverTheShadersDefault) {
  std::string shader = kShader;
  shader.replace(shader.find("@filter(nearest)"), 16, "@filter(nearest) @texture(\"four.png\")");
  write("tex.frag", shader);
  auto run = render({});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  shader.replace(shader.find("four.png"), 8, "gone.png");
  write("tex.frag", shader);
  run = runProgram({"render", "--from-image", (dir_ / "out.png").string(), "--out", (dir_ / "again.png").string(),
                    "--allow-outside-paths"});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  EXPECT_NE(run.output.find("tex.frag has changed since the image was made"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("gone.png"), std::string::npos) << "the default was read:\n" << run.output;
  expectQuadrants(dir_ / "again.png");
}

TEST_F(TextureCommand, APresetAndADefaultBindImagesToo) {
  write("p.json", R"({"tex": {"texture": "four.png"}, "gain": 1})");
  auto run = render({"--preset", (dir_ / "p.json").string()});
  ASSERT_EQ(run.exitCode, 0) << run.output;
  expectQuadrants(dir_ / "out.png");

  std::string shader = kShader;
  shader.replace(shader.find("@filter(nearest)"), 16, "@filter(nearest) @texture(\"four.png\")");
  write("tex.frag", shader);
  run = render({}, "default.png");
  ASSERT_EQ(run.exitCode, 0) << run.output;
  expectQuadrants(dir_ / "default.png");
}

TEST_F(TextureCommand, BadInputIsExitTwoInWordsWithNoImage) {
  const struct {
    std::vector<std::string> args;
    std::string words;
  } cases[] = {
      {{"--set", "tex=" + (dir_ / "none.png").string()}, "tex: cannot read " + (dir_ / "none.png").string()},
      {{"--set", "gain=" + (dir_ / "four.png").string()},
       "gain is a float, not a sampler2D: it takes numbers, and only a sampler2D takes an image file"},
      {{"--set", "tx=four.png"}, "no uniform named 'tx' in this shader; did you mean 'tex'?"},
      {{"--set", "normalMap=four.png"}, "normalMap is the app's sampler"},
  };
  for (const auto& c : cases) {
    const auto run = render(c.args);
    EXPECT_EQ(run.exitCode, kExitInput) << run.output;
    EXPECT_NE(run.output.find(c.words), std::string::npos) << "expected '" << c.words << "' in:\n" << run.output;
    EXPECT_NE(run.output.find("no image written"), std::string::npos) << run.output;
    EXPECT_FALSE(fs::exists(dir_ / "out.png")) << c.args[1];
  }
  std::string shader = kShader;
  shader.replace(shader.find("@filter(nearest)"), 16, "@texture(\"gone.png\")");
  write("tex.frag", shader);
  const auto run = render({});
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("tex: cannot read " + (dir_ / "gone.png").string()), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

}  // namespace
