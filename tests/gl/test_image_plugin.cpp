// The real program and its OpenImageIO plugin: a render whose light probe is
// an EXR finds the plugin beside the executable and draws; pointed at a
// plugin that is not there, it stops with exit status 2 and words that name
// the format and the place, and writes no image. A PNG/JPEG scene needs no
// plugin at all.
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;

class ImagePlugin : public ::testing::Test {
 protected:
  void SetUp() override {
    PS_REQUIRE_GL_CONTEXT();
    dir_ = fs::temp_directory_path() / ("ps_image_plugin_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_TRUE(ps::io::writeImage(dir_ / "probe.exr", ps::test::solidImage(16, 16, {0.2f, 0.4f, 0.8f})).ok());
    ASSERT_TRUE(ps::io::writeImage(dir_ / "probe.jpg", ps::test::solidImage(16, 16, {0.2f, 0.4f, 0.8f})).ok());
  }
  void TearDown() override {
    ::unsetenv("PS_OIIO_PLUGIN");
    fs::remove_all(dir_);
  }

  ps::test::RunResult render(const std::string& probe, const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"render", ps::test::sourcePath("shaders/default.vert").string(),
                                  ps::test::sourcePath("shaders/lightprobe.frag").string(), (dir_ / probe).string(),
                                  ps::test::sourcePath("images/normalmap.png").string(), "--size", "32x24", "--out",
                                  (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return ps::test::runProgram(args);
  }

  fs::path dir_;
};

TEST_F(ImagePlugin, AnExrProbeLoadsThePluginBesideTheProgram) {
  const auto run = render("probe.exr", "a.png");
  EXPECT_EQ(run.exitCode, 0) << run.output;
  EXPECT_TRUE(fs::exists(dir_ / "a.png"));
}

TEST_F(ImagePlugin, WithoutThePluginTheErrorNamesTheFormatAndThePlace) {
  const fs::path missing = dir_ / "no" / "ps_oiio.so";
  ::setenv("PS_OIIO_PLUGIN", missing.c_str(), 1);
  const auto run = render("probe.exr", "b.png");
  EXPECT_EQ(run.exitCode, 2) << run.output;
  EXPECT_NE(run.output.find("reading OpenEXR needs OpenImageIO"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find(missing.string()), std::string::npos) << run.output;
  EXPECT_FALSE(fs::exists(dir_ / "b.png"));

  const auto jpeg = render("probe.jpg", "c.exr");
  EXPECT_EQ(jpeg.exitCode, 2) << jpeg.output;
  EXPECT_NE(jpeg.output.find("writing OpenEXR needs OpenImageIO"), std::string::npos) << jpeg.output;

  const auto plain = render("probe.jpg", "d.png");
  EXPECT_EQ(plain.exitCode, 0) << plain.output;
  EXPECT_TRUE(fs::exists(dir_ / "d.png"));
}

// HDR probes stay in floats from the file to the picture: a probe of one
// colour brighter than white renders as that colour into an EXR, read from
// OpenEXR and from Radiance HDR, and lightprobe.frag's exposure scales it by
// 2^stops. Radiance's shared exponent keeps 8 bits of mantissa, so 1%.
TEST_F(ImagePlugin, HdrProbesStayFloatAndTheExposureScalesThem) {
  const glm::vec3 bright{3.0f, 1.5f, 0.75f};
  for (const char* format : {"exr", "hdr"}) {
    SCOPED_TRACE(format);
    const std::string probe = std::string("bright.") + format;
    ASSERT_TRUE(ps::io::writeImage(dir_ / probe, ps::test::solidImage(16, 16, bright)).ok());
    for (const float stops : {0.0f, -1.0f, 2.0f}) {
      const std::string out = std::string("bright_") + format + std::to_string(int(stops)) + ".exr";
      const auto run = render(probe, out, {"--set", "exposure=" + std::to_string(stops)});
      ASSERT_EQ(run.exitCode, 0) << run.output;
      const auto image = ps::io::loadImage(dir_ / out);
      ASSERT_TRUE(image) << image.error();
      const float* centre = image->at(image->width / 2, image->height / 2);
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(centre[c], bright[c] * std::exp2(stops), 0.01 * bright[c] * std::exp2(stops))
            << "channel " << c << " at " << stops << " stops";
    }
  }
}

}  // namespace
