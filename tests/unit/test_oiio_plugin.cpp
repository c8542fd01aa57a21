// The OpenImageIO plugin as the program meets it: loaded when a format
// needs it, not needed for PNG and JPEG, and, where it cannot be loaded, an
// error that says so and names the format. Also the header-size check every
// decoder makes before allocating.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "io/image_io.h"
#include "io/oiio_plugin.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using ps::Image;

// Points the loader elsewhere for one test, and back.
class PluginPath {
 public:
  explicit PluginPath(const fs::path& path) {
    if (const char* old = std::getenv(ps::io::detail::kPluginVariable)) old_ = old, had_ = true;
    ::setenv(ps::io::detail::kPluginVariable, path.c_str(), 1);
  }
  ~PluginPath() {
    if (had_) ::setenv(ps::io::detail::kPluginVariable, old_.c_str(), 1);
    else ::unsetenv(ps::io::detail::kPluginVariable);
  }

 private:
  std::string old_;
  bool had_ = false;
};

bool has(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

TEST(OiioPlugin, ThisBuildsPluginLoadsAndReadsExr) {
  ps::test::TempDir dir("ps_plugin");
  Image image(3, 2, 4);
  image.pixels.assign(image.pixels.size(), 2.5f);
  ASSERT_TRUE(ps::io::writeImage(dir / "x.exr", image).ok());
  auto back = ps::io::loadImage(dir / "x.exr");
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->pixels, image.pixels);
}

TEST(OiioPlugin, AMissingPluginIsSaidInWordsThatNameTheFormat) {
  ps::test::TempDir dir("ps_plugin_missing");
  Image image(3, 2, 3);
  ASSERT_TRUE(ps::io::writeImage(dir / "x.exr", image).ok());
  ASSERT_TRUE(ps::io::writeImage(dir / "x.png", image).ok());
  const fs::path missing = dir / "nowhere" / "ps_oiio.so";
  PluginPath pointed(missing);

  auto read = ps::io::loadImage(dir / "x.exr");
  ASSERT_FALSE(read.ok());
  const std::string& m = read.error();
  EXPECT_EQ(m.rfind("cannot read " + (dir / "x.exr").string() + ": reading OpenEXR needs OpenImageIO", 0), 0u) << m;
  EXPECT_TRUE(has(m, missing.string())) << m;
  EXPECT_TRUE(has(m, "PS_OIIO_PLUGIN")) << m;

  const ps::Status written = ps::io::writeImage(dir / "y.tif", image);
  ASSERT_FALSE(written.ok());
  EXPECT_TRUE(has(written.error(), "writing TIFF needs OpenImageIO")) << written.error();
  EXPECT_FALSE(fs::exists(dir / "y.tif"));
  EXPECT_EQ(dir.names().size(), 2u) << "no temporary file left";

  auto text = ps::io::readImageMetadata(dir / "x.exr");
  ASSERT_FALSE(text.ok());
  EXPECT_TRUE(has(text.error(), "reading the metadata of OpenEXR needs OpenImageIO")) << text.error();

  // PNG and JPEG need no plugin.
  EXPECT_TRUE(ps::io::loadImage(dir / "x.png").ok());
  EXPECT_TRUE(ps::io::writeImage(dir / "z.jpg", image).ok());
  EXPECT_TRUE(ps::io::loadImage(dir / "z.jpg").ok());
}

TEST(OiioPlugin, AFileThatIsNoPluginIsSaidInWords) {
  ps::test::TempDir dir("ps_plugin_broken");
  std::ofstream(dir / "ps_oiio.so") << "not a shared object";
  std::ofstream(dir / "x.hdr") << "#?RADIANCE\n";
  PluginPath pointed(dir / "ps_oiio.so");
  auto read = ps::io::loadImage(dir / "x.hdr");
  ASSERT_FALSE(read.ok());
  EXPECT_TRUE(has(read.error(), "reading Radiance HDR needs OpenImageIO")) << read.error();
  EXPECT_TRUE(has(read.error(), (dir / "ps_oiio.so").string() + " could not be loaded")) << read.error();
}

TEST(OiioPlugin, CandidatesStartNextToTheExecutable) {
  const auto candidates = ps::io::detail::pluginCandidates();
  ASSERT_GE(candidates.size(), 2u);
  EXPECT_EQ(candidates[0], fs::read_symlink("/proc/self/exe").parent_path() / "ps_oiio.so");
  EXPECT_EQ(candidates.back().filename(), "ps_oiio.so");
}

}  // namespace
