// Inputs that are pipes, as a shell passes them: `render default.vert
// <(generate.sh)`, `generate.sh | render default.vert /dev/stdin`, images
// through a pipe. Each must give the picture the same files give on disk,
// and say that it read a pipe.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "gl_fixture.h"
#include "run_program.h"
#include "io/image_io.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

std::string quoted(const fs::path& p) { return "'" + p.string() + "'"; }
std::string shader(const std::string& name) { return quoted(test::sourcePath("shaders/" + name)); }
std::string image(const std::string& name) { return quoted(test::sourcePath("images/" + name)); }

class PipedInputs : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GL_CONTEXT();
    dir_ = fs::temp_directory_path() / ("ps_piped_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // Renders with the given bash text for the four inputs; returns the image
  // (empty on failure, with the failure recorded).
  ps::Image render(const std::string& inputs, const std::string& name, std::string* output = nullptr) {
    const fs::path out = dir_ / name;
    const auto r = test::runProgramInBash("render " + inputs + " --out " + quoted(out) +
                                          " --size 48x36 --samples 0 --plane-quads 32");
    if (output != nullptr) *output = r.output;
    EXPECT_EQ(r.exitCode, 0) << r.output;
    auto loaded = io::loadImage(out);
    EXPECT_TRUE(loaded) << loaded.error();
    return loaded ? std::move(*loaded) : ps::Image{};
  }

  fs::path dir_;
};

void expectSamePixels(const ps::Image& a, const ps::Image& b) {
  ASSERT_FALSE(a.empty());
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_EQ(a.pixels, b.pixels);
}

TEST_F(PipedInputs, ProcessSubstitutionGivesTheFilesPicture) {
  const std::string rest = " " + image("lightprobe.jpg") + " " + image("normalmap.png");
  const auto onDisk = render(shader("default.vert") + " " + shader("phong.frag") + rest, "disk.png");
  std::string said;
  const auto piped =
      render(shader("default.vert") + " <(cat " + shader("phong.frag") + ")" + rest, "piped.png", &said);
  expectSamePixels(onDisk, piped);
  EXPECT_NE(said.find("the fragment shader /dev/fd/"), std::string::npos) << said;
  EXPECT_NE(said.find("is a pipe"), std::string::npos) << said;
}

TEST_F(PipedInputs, StdinPipeGivesTheFilesPicture) {
  const std::string rest = " " + image("lightprobe.jpg") + " " + image("normalmap.png");
  const auto onDisk = render(shader("displacement.vert") + " " + shader("phong.frag") + rest, "disk.png");
  const auto piped =
      render("/dev/stdin " + shader("phong.frag") + rest + " < <(cat " + shader("displacement.vert") + ")", "in.png");
  expectSamePixels(onDisk, piped);
}

TEST_F(PipedInputs, ImagesThroughPipesKeepTheirFormat) {
  const std::string shaders = shader("default.vert") + " " + shader("lightprobe.frag");
  const auto onDisk = render(shaders + " " + image("lightprobe.jpg") + " " + image("normalmap.png"), "disk.png");
  const auto piped = render(shaders + " <(cat " + image("lightprobe.jpg") + ") <(cat " + image("normalmap.png") + ")",
                            "piped.png");
  expectSamePixels(onDisk, piped);
}

TEST_F(PipedInputs, AnEndlessDeviceIsRefusedAndNothingIsWritten) {
  const fs::path out = dir_ / "never.png";
  const auto r = test::runProgramInBash("render " + shader("default.vert") + " " + shader("phong.frag") + " " +
                                        image("lightprobe.jpg") + " /dev/zero --out " + quoted(out));
  EXPECT_EQ(r.exitCode, 2) << r.output;
  EXPECT_NE(r.output.find("the normal map: /dev/zero sent more than 256 MiB"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

}  // namespace
