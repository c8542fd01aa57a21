// `render` reads an image only when the program samples it (issue 14): a file
// named on the command line that nothing samples is still checked (it is
// there, it opens, its header parses and claims sizes within the limits), so
// a wrong path or a broken header still fails with exit status 2 and words
// that name the file, but a damaged body behind a sound header renders,
// because its pixels are never decoded. phong.frag samples the normal map and
// not the light probe; lightprobe.frag samples the probe.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "gl_fixture.h"
#include "io/image_io.h"
#include "run_program.h"

namespace {

namespace fs = std::filesystem;
using namespace ps;

constexpr int kExitInput = 2;  // app/cli/exit_codes.h

class LazyTexturesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(fs::exists(PS_APP_BINARY)) << "the program is not built: " << PS_APP_BINARY;
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("ps_lazy_textures_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    ASSERT_TRUE(fs::create_directories(dir_));
    ASSERT_TRUE(io::writeImage(dir_ / "normal.png", test::solidImage(8, 8, {0.5f, 0.5f, 1.0f})));
    // Reddish noise: it compresses badly, so the pixel data is most of the file.
    ps::Image probe(64, 64, 3);
    unsigned state = 12345;
    for (float& v : probe.pixels) {
      state = state * 1103515245u + 12345u;
      v = float((state >> 16) & 0xff) / 255.0f;
    }
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 64; ++x) {
        probe.at(x, y)[0] = 0.6f + 0.4f * probe.at(x, y)[0];
        probe.at(x, y)[1] *= 0.2f;
        probe.at(x, y)[2] *= 0.2f;
      }
    ASSERT_TRUE(io::writeImage(dir_ / "probe.png", probe));
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  // A copy of probe.png cut to half its size: the signature and header
  // stay, the pixel data is cut short.
  fs::path truncatedProbe() const {
    std::ifstream in(dir_ / "probe.png", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t keep = bytes.size() / 2;
    EXPECT_GT(keep, 100u) << "the noise should not compress so well";
    const fs::path cut = dir_ / "cut_probe.png";
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, keep);
    return cut;
  }

  test::RunResult render(const std::string& fragment, const fs::path& probe, const fs::path& out) const {
    return test::runProgram({"render", test::sourcePath("shaders/default.vert").string(),
                             test::sourcePath("shaders/" + fragment).string(), probe.string(),
                             (dir_ / "normal.png").string(), "--out", out.string(), "--size", "32x24", "--samples",
                             "0"});
  }

  fs::path dir_;
};

// Skips (or fails under CI) where the program could not make a context.
#define PS_REQUIRE_RENDERED(r)                                        \
  do {                                                                \
    PS_REQUIRE_GL_CONTEXT();                                          \
    ASSERT_EQ((r).exitCode, 0) << (r).output;                         \
  } while (false)

TEST_F(LazyTexturesTest, ABadHeaderIsAnInputErrorEvenWhereNothingSamplesIt) {
  const fs::path probe = dir_ / "bad_header.png";
  // A PNG signature followed by no sound IHDR chunk.
  std::ofstream(probe, std::ios::binary) << "\x89PNG\r\n\x1a\n" << std::string(40, 'x');
  const fs::path out = dir_ / "x.png";
  const auto r = render("phong.frag", probe, out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  EXPECT_NE(r.output.find("bad_header.png: not a readable PNG file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LazyTexturesTest, AHeaderClaimingTooManyPixelsIsRefusedUnsampled) {
  const fs::path out = dir_ / "x.png";
  const auto r = render("phong.frag", test::sourcePath("tests/corpus/images/huge_header.png"), out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  EXPECT_NE(r.output.find("huge_header.png: its header says 100000x100000"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LazyTexturesTest, ATruncatedBodyThatNothingSamplesRenders) {
  const fs::path probe = truncatedProbe();
  ASSERT_FALSE(io::loadImage(probe)) << "the cut file must not decode, or this test proves nothing";
  const fs::path out = dir_ / "x.png";
  const auto r = render("phong.frag", probe, out);
  PS_REQUIRE_RENDERED(r);
  const auto image = io::loadImage(out);
  ASSERT_TRUE(image) << image.error();
  EXPECT_EQ(image->width, 32);
}

TEST_F(LazyTexturesTest, ATruncatedBodyThatIsSampledFailsAsBefore) {
  const fs::path probe = truncatedProbe();
  const fs::path out = dir_ / "x.png";
  const auto r = render("lightprobe.frag", probe, out);
  EXPECT_EQ(r.exitCode, kExitInput) << r.output;
  EXPECT_NE(r.output.find("cut_probe.png: not a readable PNG file"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(LazyTexturesTest, ASampledProbeIsDrawn) {
  // The probe is red; lightprobe.frag shows it, so the picture is reddish.
  const fs::path out = dir_ / "x.png";
  const auto r = render("lightprobe.frag", dir_ / "probe.png", out);
  PS_REQUIRE_RENDERED(r);
  const auto image = io::loadImage(out);
  ASSERT_TRUE(image) << image.error();
  double red = 0, green = 0;
  for (int y = 0; y < image->height; ++y)
    for (int x = 0; x < image->width; ++x) {
      red += image->at(x, y)[0];
      green += image->at(x, y)[1];
    }
  EXPECT_GT(red, 2.0 * green) << "the probe's red does not show: was it read?";
}

}  // namespace
