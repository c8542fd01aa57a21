// A file whose header claims more pixels than the program renders is refused
// before anything is allocated for it, in words that say why.
#include <gtest/gtest.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

#include "io/header_limits.h"
#include "io/image_io.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;

std::string bytesOf(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

void put32(std::string& s, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) s[at + i] = char((v >> (24 - 8 * i)) & 0xff);
}

std::uint32_t crc32(const std::string& s, std::size_t at, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = at; i < at + n; ++i) {
    c ^= std::uint8_t(s[i]);
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return c ^ 0xffffffffu;
}

TEST(HeaderLimits, TheCheckNamesTheLimit) {
  EXPECT_TRUE(ps::io::checkHeaderSize(ps::kMaxImageSide, 1, 4).ok());
  const ps::Status wide = ps::io::checkHeaderSize(ps::kMaxImageSide + 1, 2, 3);
  ASSERT_FALSE(wide.ok());
  EXPECT_EQ(wide.error(), "its header says 8193x2 pixels with 3 channels; images may be at most 8192 pixels on each "
                          "side (checked before allocating)");
  EXPECT_FALSE(ps::io::checkHeaderSize(4, 4, 0).ok());
  EXPECT_FALSE(ps::io::checkHeaderSize(0, 4, 1).ok());
}

// A real PNG whose IHDR (with a correct CRC) then claims 100000x3.
TEST(HeaderLimits, AHugePngHeaderIsRefused) {
  ps::test::TempDir dir("ps_header_png");
  ASSERT_TRUE(ps::io::writeImage(dir / "small.png", ps::Image(4, 3, 3)).ok());
  std::string bytes = bytesOf(dir / "small.png");
  put32(bytes, 16, 100000);  // IHDR data starts after the signature, length and type
  put32(bytes, 29, crc32(bytes, 12, 17));
  std::ofstream(dir / "huge.png", std::ios::binary) << bytes;
  auto got = ps::io::loadImage(dir / "huge.png");
  ASSERT_FALSE(got.ok());
  EXPECT_EQ(got.error(), "cannot read " + (dir / "huge.png").string() +
                             ": its header says 100000x3 pixels with 3 channels; images may be at most 8192 pixels "
                             "on each side (checked before allocating)");
}

// A real JPEG whose frame header then claims 60000x9000.
TEST(HeaderLimits, AHugeJpegHeaderIsRefused) {
  ps::test::TempDir dir("ps_header_jpeg");
  ASSERT_TRUE(ps::io::writeImage(dir / "small.jpg", ps::Image(16, 8, 3)).ok());
  std::string bytes = bytesOf(dir / "small.jpg");
  const std::size_t sof = bytes.find("\xff\xc0");
  ASSERT_NE(sof, std::string::npos);
  bytes[sof + 5] = char(9000 >> 8), bytes[sof + 6] = char(9000 & 0xff);    // height
  bytes[sof + 7] = char(60000 >> 8), bytes[sof + 8] = char(60000 & 0xff);  // width
  std::ofstream(dir / "huge.jpg", std::ios::binary) << bytes;
  auto got = ps::io::loadImage(dir / "huge.jpg");
  ASSERT_FALSE(got.ok());
  EXPECT_NE(got.error().find("its header says 60000x9000 pixels with 3 channels"), std::string::npos) << got.error();
  EXPECT_NE(got.error().find("checked before allocating"), std::string::npos) << got.error();
}

}  // namespace
