// `probe IN OUT` turns an equirectangular image into a mirror-ball probe; an
// image that is not twice as wide as it is tall (a mirror-ball probe given by
// mistake, say) is refused in words instead of converted to nonsense, and a
// stitched panorama a pixel off 2:1 is still taken.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "io/image_io.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
constexpr int kExitInput = 2;  // app/cli/exit_codes.h

class ProbeCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("ps_probe_command_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  fs::path image(const std::string& name, int width, int height) {
    ps::Image grey(width, height, 3);
    for (float& v : grey.pixels) v = 0.5f;
    const fs::path file = dir_ / name;
    EXPECT_TRUE(ps::io::writeImage(file, grey));
    return file;
  }
  fs::path dir_;
};

TEST_F(ProbeCommand, ASquareImageIsRefusedInWords) {
  const auto run = ps::test::runProgram({"probe", image("ball.png", 64, 64).string(), (dir_ / "out.png").string()});
  EXPECT_EQ(run.exitCode, kExitInput) << run.output;
  EXPECT_NE(run.output.find("it is 64x64, and an equirectangular image is twice as wide as it is tall"),
            std::string::npos)
      << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "out.png"));
}

TEST_F(ProbeCommand, APanoramaAPixelOffTwoToOneConverts) {
  const auto run = ps::test::runProgram(
      {"probe", image("pano.png", 129, 64).string(), (dir_ / "out.png").string(), "--size", "32"});
  EXPECT_EQ(run.exitCode, 0) << run.output;
  auto out = ps::io::loadImage(dir_ / "out.png");
  ASSERT_TRUE(out.ok()) << (out.ok() ? "" : out.error());
  EXPECT_EQ(out->width, 32);
  EXPECT_EQ(out->height, 32);
}

}  // namespace
