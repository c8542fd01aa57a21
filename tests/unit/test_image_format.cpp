// The one format choice (io/image_format.h): every extension the program
// writes, in any case, and everything else refused in words that name it.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/image_format.h"

namespace {

using ps::ImageFormat;
using ps::io::formatForPath;

TEST(ImageFormat, EveryKnownExtensionInAnyCase) {
  const std::vector<std::pair<const char*, ImageFormat>> cases = {
      {"a.png", ImageFormat::Png},   {"a.PNG", ImageFormat::Png},   {"dir.x/a.Png", ImageFormat::Png},
      {"a.jpg", ImageFormat::Jpeg},  {"a.JPG", ImageFormat::Jpeg},  {"a.jpeg", ImageFormat::Jpeg},
      {"a.JPEG", ImageFormat::Jpeg}, {"a.exr", ImageFormat::Exr},   {"a.EXR", ImageFormat::Exr},
      {"a.tif", ImageFormat::Tiff},  {"a.TIF", ImageFormat::Tiff},  {"a.tiff", ImageFormat::Tiff},
      {"a.TiFf", ImageFormat::Tiff}, {"a.hdr", ImageFormat::Hdr},   {"a.HDR", ImageFormat::Hdr},
      {"frames/f_%04d.png", ImageFormat::Png}};
  for (const auto& [name, format] : cases) {
    const auto got = formatForPath(name);
    ASSERT_TRUE(got.ok()) << name << ": " << got.error();
    EXPECT_EQ(*got, format) << name;
  }
}

TEST(ImageFormat, UnknownExtensionsAreRefusedNamingTheExtensionAndTheChoices) {
  for (const char* name : {"a.gif", "a.BMP", "a.png.bak", "a.jpe", "a.tga", "a.webp"}) {
    const auto got = formatForPath(name);
    ASSERT_FALSE(got.ok()) << name;
    const std::string ext = std::filesystem::path(name).extension().string();
    EXPECT_NE(got.error().find("unknown image format '" + ext + "'"), std::string::npos) << got.error();
    EXPECT_NE(got.error().find(".png, .jpg, .jpeg, .exr, .tif, .tiff or .hdr"), std::string::npos) << got.error();
  }
}

TEST(ImageFormat, NoExtensionIsRefusedInWords) {
  for (const char* name : {"noextension", "dir.png/plain", "", ".png"}) {
    const auto got = formatForPath(name);
    ASSERT_FALSE(got.ok()) << name;
    EXPECT_NE(got.error().find("no extension"), std::string::npos) << name << ": " << got.error();
  }
}

TEST(ImageFormat, AlphaFloatsAndDefaultDepthPerFormat) {
  EXPECT_TRUE(ps::io::keepsAlpha(ImageFormat::Png));
  EXPECT_TRUE(ps::io::keepsAlpha(ImageFormat::Exr));
  EXPECT_TRUE(ps::io::keepsAlpha(ImageFormat::Tiff));
  EXPECT_FALSE(ps::io::keepsAlpha(ImageFormat::Jpeg));
  EXPECT_FALSE(ps::io::keepsAlpha(ImageFormat::Hdr));
  EXPECT_TRUE(ps::io::holdsFloats(ImageFormat::Exr));
  EXPECT_TRUE(ps::io::holdsFloats(ImageFormat::Hdr));
  EXPECT_FALSE(ps::io::holdsFloats(ImageFormat::Tiff));
  EXPECT_EQ(ps::io::defaultBits(ImageFormat::Exr), 16);
  EXPECT_EQ(ps::io::defaultBits(ImageFormat::Hdr), 32);
  EXPECT_EQ(ps::io::defaultBits(ImageFormat::Png), 8);
}

TEST(ImageFormat, TheEncodingInWords) {
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Png, 0, 95), "8-bit PNG");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Png, 16, 95), "16-bit PNG");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Jpeg, 0, 80), "8-bit JPEG, quality 80");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Exr, 0, 95), "half-float OpenEXR");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Exr, 32, 95), "32-bit float OpenEXR");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Tiff, 32, 95), "32-bit float TIFF");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Tiff, 16, 95), "16-bit TIFF");
  EXPECT_EQ(ps::io::encodingText(ImageFormat::Hdr, 0, 95), "32-bit float Radiance HDR");
}

}  // namespace
