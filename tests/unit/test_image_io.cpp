#include "io/image_io.h"

#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>

namespace {

namespace fs = std::filesystem;
using ps::io::existsError;
using ps::io::loadImage;
using ps::io::readImageMetadata;
using ps::io::writeImage;
using ps::io::WriteOptions;
using ps::Image;

// A fresh directory per test, removed afterwards.
class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("ps_image_io_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Every value of [0,1] at some pixel, plus out-of-range ones that integer
  // formats must clamp; the channels differ so a swap shows.
  static Image ramp(int w, int h, int channels) {
    Image img(w, h, channels);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        for (int c = 0; c < channels; ++c)
          img.at(x, y)[c] = float(x + 7 * y + 31 * c) / float(w + 7 * h) - 0.1f;
    return img;
  }

  // Largest difference from `expected` after the format's quantisation.
  static float worst(const Image& got, const Image& expected, bool clampToUnit) {
    float err = 0.0f;
    for (std::size_t i = 0; i < got.pixels.size(); ++i) {
      const float e = clampToUnit ? std::clamp(expected.pixels[i], 0.0f, 1.0f) : expected.pixels[i];
      err = std::max(err, std::abs(got.pixels[i] - e));
    }
    return err;
  }

  Image roundTrip(const std::string& name, const Image& img, const WriteOptions& options = {}) {
    const fs::path file = dir_ / name;
    const ps::Status written = writeImage(file, img, options);
    EXPECT_TRUE(written.ok()) << (written.ok() ? "" : written.error());
    auto loaded = loadImage(file);
    EXPECT_TRUE(loaded.ok()) << (loaded.ok() ? "" : loaded.error());
    if (!loaded.ok()) return {};
    EXPECT_EQ(loaded->width, img.width);
    EXPECT_EQ(loaded->height, img.height);
    return std::move(loaded).value();
  }

  // Only the file we asked for: no temporary files left behind.
  int filesInDir() const {
    return int(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }

  static std::string bytesOf(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::ostringstream out;
    out << in.rdbuf();
    return out.str();
  }

  // Noise, which JPEG cannot compress away.
  static Image noise(int w, int h, int channels) {
    Image img(w, h, channels);
    std::mt19937 random(1234);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    for (float& v : img.pixels) v = uniform(random);
    return img;
  }

  fs::path dir_;
};

// A scene record as large as a big one gets: several kilobytes of JSON with
// newlines, escaped quotes, backslashes and UTF-8 beyond Latin-1.
std::string bigJson() {
  std::string text = "{\n  \"program\": \"ProgrammableShading 0.1.0\",\n  \"files\": [\n";
  for (int i = 0; i < 120; ++i)
    text += "    {\"path\": \"/home/\u00e9l\u00e8ve/\\\"shaders\\\"/caf\xc3\xa9_\xe6\x97\xa5\xe6\x9c\xac_" +
            std::to_string(i) + ".glsl\", \"note\": \"\xe2\x82\xac \xf0\x9f\x8e\xa8 tab\\there\"},\n";
  return text + "    {}\n  ]\n}\n";
}

TEST_F(ImageIo, Png8BitRoundTrip) {
  const Image img = ramp(37, 23, 4);
  const Image got = roundTrip("a.png", img);
  ASSERT_EQ(got.channels, 4);
  EXPECT_LE(worst(got, img, true), 0.5f / 255.0f + 1e-6f);
  EXPECT_EQ(filesInDir(), 1);
}

TEST_F(ImageIo, Png8BitRoundsToNearest) {
  Image img(2, 1, 1);
  img.pixels = {0.5f, 100.4f / 255.0f};
  const Image got = roundTrip("r.png", img);
  EXPECT_FLOAT_EQ(got.pixels[0] * 255.0f, 128.0f);  // 127.5 rounds up
  EXPECT_FLOAT_EQ(got.pixels[1] * 255.0f, 100.0f);
}

TEST_F(ImageIo, Png16BitRoundTrip) {
  const Image img = ramp(41, 19, 3);
  const Image got = roundTrip("b.png", img, {.bitsPerChannel = 16});
  ASSERT_EQ(got.channels, 3);
  EXPECT_LE(worst(got, img, true), 0.5f / 65535.0f + 1e-6f);
}

TEST_F(ImageIo, JpegRoundTripIsClose) {
  Image img(64, 32, 3);
  for (int y = 0; y < 32; ++y)  // smooth, so JPEG has little to lose
    for (int x = 0; x < 64; ++x) {
      float* p = img.at(x, y);
      p[0] = float(x) / 63.0f, p[1] = float(y) / 31.0f, p[2] = 0.25f;
    }
  const Image got = roundTrip("c.jpg", img, {.jpegQuality = 98});
  ASSERT_EQ(got.channels, 3);
  EXPECT_LE(worst(got, img, true), 6.0f / 255.0f);
}

TEST_F(ImageIo, JpegDropsAlpha) {
  const Image got = roundTrip("alpha.jpeg", ramp(16, 16, 4));
  EXPECT_EQ(got.channels, 3);
}

TEST_F(ImageIo, ExrHalfKeepsFloats) {
  Image img = ramp(33, 17, 3);
  img.pixels[0] = 1000.0f;  // beyond [0,1]: float formats keep it
  img.pixels[1] = -2.5f;
  const Image got = roundTrip("d.exr", img);
  ASSERT_EQ(got.channels, 3);
  for (std::size_t i = 0; i < got.pixels.size(); ++i)
    EXPECT_NEAR(got.pixels[i], img.pixels[i], std::abs(img.pixels[i]) * 1e-3f + 1e-4f);
  EXPECT_FLOAT_EQ(got.pixels[0], 1000.0f);
}

TEST_F(ImageIo, ExrFloatIsExact) {
  Image img = ramp(9, 5, 4);
  img.pixels[3] = 1.0f / 3.0f;  // not representable as half
  const Image got = roundTrip("e.exr", img, {.bitsPerChannel = 32});
  ASSERT_EQ(got.channels, 4);
  EXPECT_EQ(got.pixels, img.pixels);
}

TEST_F(ImageIo, TiffRoundTrips) {
  const Image img = ramp(20, 10, 1);
  EXPECT_LE(worst(roundTrip("f.tif", img), img, true), 0.5f / 255.0f + 1e-6f);
  EXPECT_LE(worst(roundTrip("g.tiff", img, {.bitsPerChannel = 16}), img, true), 0.5f / 65535.0f + 1e-6f);
  EXPECT_EQ(worst(roundTrip("h.tif", img, {.bitsPerChannel = 32}), img, false), 0.0f);
}

TEST_F(ImageIo, HdrKeepsBrightRgb) {
  Image img = ramp(12, 6, 3);
  for (float& v : img.pixels) v = std::abs(v) * 40.0f;  // RGBE holds no negatives
  const Image got = roundTrip("i.hdr", img);
  ASSERT_EQ(got.channels, 3);
  for (std::size_t i = 0; i < got.pixels.size(); ++i) {
    // RGBE shares one exponent per pixel: 8 bits of mantissa for the largest.
    const float* px = &img.pixels[i / 3 * 3];
    EXPECT_NEAR(got.pixels[i], img.pixels[i], std::max({px[0], px[1], px[2]}) / 128.0f);
  }
}

TEST_F(ImageIo, HdrTakesGreyAndAlphaImages) {
  Image grey(3, 2, 2);
  grey.pixels = {0.5f, 1, 2, 1, 4, 1, 8, 1, 16, 1, 32, 1};
  const Image got = roundTrip("grey.hdr", grey);
  ASSERT_EQ(got.channels, 3);
  EXPECT_NEAR(got.at(2, 1)[1], 32.0f, 0.3f);
  EXPECT_NEAR(got.at(2, 1)[2], 32.0f, 0.3f);
}

TEST_F(ImageIo, OverwritesAnExistingFile) {
  const fs::path file = dir_ / "same.png";
  ASSERT_TRUE(writeImage(file, ramp(8, 8, 3)).ok());
  ASSERT_TRUE(writeImage(file, ramp(4, 2, 1)).ok());
  auto got = loadImage(file);
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->width, 4);
  EXPECT_EQ(got->channels, 1);
  EXPECT_EQ(filesInDir(), 1);
}

TEST_F(ImageIo, MissingDirectoryIsAnErrorAndLeavesNothing) {
  const fs::path file = dir_ / "no" / "such" / "x.png";
  const ps::Status s = writeImage(file, ramp(4, 4, 3));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find(file.string()), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("does not exist"), std::string::npos) << s.error();
  EXPECT_FALSE(fs::exists(dir_ / "no"));
  EXPECT_EQ(filesInDir(), 0);
}

TEST_F(ImageIo, UnwritableTargetLeavesNoTemporaryFile) {
  // A directory where the file should go: the data can be written, but the
  // final rename cannot replace a directory, so the temporary must go away.
  const fs::path file = dir_ / "taken.png";
  fs::create_directory(file);
  const ps::Status s = writeImage(file, ramp(4, 4, 3));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("cannot write"), std::string::npos) << s.error();
  EXPECT_EQ(filesInDir(), 1);
  EXPECT_TRUE(fs::is_directory(file));
}

TEST_F(ImageIo, ParentIsAFile) {
  std::ofstream(dir_ / "plain.txt") << "not a directory";
  const ps::Status s = writeImage(dir_ / "plain.txt" / "x.png", ramp(4, 4, 3));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("not a directory"), std::string::npos) << s.error();
}

TEST_F(ImageIo, UnknownExtensionIsAnError) {
  const ps::Status s = writeImage(dir_ / "x.notaformat", ramp(4, 4, 3));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("x.notaformat"), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("unknown image format"), std::string::npos) << s.error();
  EXPECT_EQ(filesInDir(), 0);
}

TEST_F(ImageIo, UnsupportedDepthIsAnError) {
  const ps::Status s = writeImage(dir_ / "x.jpg", ramp(4, 4, 3), {.bitsPerChannel = 16});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("16 bits"), std::string::npos) << s.error();
  EXPECT_EQ(filesInDir(), 0);
}

TEST_F(ImageIo, MissingFileErrorNamesTheFile) {
  const fs::path file = dir_ / "images" / "x.png";
  auto got = loadImage(file);
  ASSERT_FALSE(got.ok());
  EXPECT_EQ(got.error().rfind("cannot read " + file.string() + ": ", 0), 0u) << got.error();
  EXPECT_NE(got.error().find("no such file"), std::string::npos) << got.error();
}

TEST_F(ImageIo, ADirectoryIsNamedAsOne) {
  const fs::path folder = dir_ / "a.png";
  fs::create_directories(folder);
  auto got = loadImage(folder);
  ASSERT_FALSE(got.ok());
  EXPECT_EQ(got.error(), "cannot read " + folder.string() + ": it is a directory");
  auto metadata = readImageMetadata(folder);
  ASSERT_FALSE(metadata.ok());
  EXPECT_EQ(metadata.error(), "cannot read " + folder.string() + ": it is a directory");
}

TEST_F(ImageIo, CorruptFileIsAnError) {
  std::ofstream(dir_ / "bad.png") << "this is not a png";
  auto got = loadImage(dir_ / "bad.png");
  ASSERT_FALSE(got.ok());
  EXPECT_NE(got.error().find("bad.png"), std::string::npos) << got.error();
}

TEST_F(ImageIo, FloatFormats) {
  EXPECT_TRUE(ps::io::isFloatFormat("a/b.exr"));
  EXPECT_TRUE(ps::io::isFloatFormat("B.HDR"));
  EXPECT_FALSE(ps::io::isFloatFormat("b.png"));
  EXPECT_FALSE(ps::io::isFloatFormat("exr"));
}

// What OpenImageIO says the file stores, so a writer that quietly fell back
// to 8 bits would show.
OIIO::TypeDesc storedType(const fs::path& file) {
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return OIIO::TypeDesc::UNKNOWN;
  return in->spec().format;
}

TEST_F(ImageIo, EveryExportFormatKeepsSizeChannelsAndDepth) {
  struct Case {
    const char* name;
    int bits;
    int channels;
    int channelsBack;
    OIIO::TypeDesc stored;
  };
  const Case cases[] = {
      {"p8.png", 8, 4, 4, OIIO::TypeDesc::UINT8},     {"p16.png", 16, 3, 3, OIIO::TypeDesc::UINT16},
      {"j.jpg", 0, 4, 3, OIIO::TypeDesc::UINT8},      {"h.exr", 16, 4, 4, OIIO::TypeDesc::HALF},
      {"f.exr", 32, 3, 3, OIIO::TypeDesc::FLOAT},     {"t8.tif", 8, 2, 2, OIIO::TypeDesc::UINT8},
      {"t16.tif", 16, 4, 4, OIIO::TypeDesc::UINT16},  {"t32.tiff", 32, 1, 1, OIIO::TypeDesc::FLOAT},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const Image got = roundTrip(c.name, ramp(29, 13, c.channels), {.bitsPerChannel = c.bits});
    EXPECT_EQ(got.channels, c.channelsBack);
    EXPECT_EQ(storedType(dir_ / c.name), c.stored);
  }
}

TEST_F(ImageIo, SixteenBitPngHoldsWhatEightBitsCannot) {
  Image img(1, 1, 1);
  img.pixels = {1000.0f / 65535.0f};  // between two 8-bit steps
  EXPECT_NEAR(roundTrip("16.png", img, {.bitsPerChannel = 16}).pixels[0], img.pixels[0], 0.25f / 65535.0f);
  EXPECT_GT(std::abs(roundTrip("8.png", img).pixels[0] - img.pixels[0]), 1.0f / 65535.0f);
}

TEST_F(ImageIo, LowerJpegQualityGivesASmallerFile) {
  const Image img = noise(96, 96, 3);
  ASSERT_TRUE(writeImage(dir_ / "q95.jpg", img, {.jpegQuality = 95}).ok());
  ASSERT_TRUE(writeImage(dir_ / "q20.jpg", img, {.jpegQuality = 20}).ok());
  EXPECT_LT(fs::file_size(dir_ / "q20.jpg"), fs::file_size(dir_ / "q95.jpg"));
  EXPECT_EQ(roundTrip("q20b.jpg", img, {.jpegQuality = 20}).channels, 3);
}

TEST_F(ImageIo, HalfExrRoundsAThirdAndFloatExrKeepsIt) {
  Image img(1, 1, 1);
  img.pixels = {1.0f / 3.0f};
  const float half = roundTrip("h.exr", img, {.bitsPerChannel = 16}).pixels[0];
  EXPECT_NE(half, img.pixels[0]);
  EXPECT_NEAR(half, img.pixels[0], 1e-3f);
  EXPECT_EQ(roundTrip("f.exr", img, {.bitsPerChannel = 32}).pixels[0], img.pixels[0]);
}

TEST_F(ImageIo, MetadataRoundTripsThroughPngExrAndTiff) {
  const std::string scene = bigJson();
  ASSERT_GT(scene.size(), 8000u);
  const ps::io::Metadata metadata = {{"ProgrammableShading:scene", scene},
                                     {"Software", "ProgrammableShading 0.1.0"},
                                     {"Comment", "two\nlines"},
                                     {"Title", "renamed by PNG"},          // PNG would read it back as DocumentName
                                     {"png:note", "dropped by EXR"},       // EXR drops other formats' names
                                     {"compression", "not a setting here"}};
  for (const char* name : {"m.png", "m16.png", "m.exr", "m.tif"}) {
    SCOPED_TRACE(name);
    const fs::path file = dir_ / name;
    const int bits = std::string(name) == "m16.png" ? 16 : 0;
    ASSERT_TRUE(writeImage(file, ramp(8, 4, 3), {.bitsPerChannel = bits, .metadata = metadata}).ok());
    auto read = readImageMetadata(file);
    ASSERT_TRUE(read.ok()) << read.error();
    for (const auto& [key, value] : metadata) {
      const auto it = read->find(key);
      ASSERT_NE(it, read->end()) << key;
      EXPECT_EQ(it->second, value) << key;
    }
    EXPECT_EQ(read->count("ImageDescription"), 0u) << "the packing is not metadata of its own";
    EXPECT_EQ(loadImage(file)->width, 8);
  }
}

// Other tools see the record in PNG and EXR as what it is: a text chunk or
// string attribute of its own name, not something packed.
TEST_F(ImageIo, PngAndExrStoreOwnNamespacedNamesAsThemselves) {
  const ps::io::Metadata metadata = {{"ProgrammableShading:scene", bigJson()}, {"Title", "packed"}};
  for (const char* name : {"n.png", "n.exr"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(writeImage(dir_ / name, ramp(4, 4, 3), {.metadata = metadata}).ok());
    auto in = OIIO::ImageInput::open((dir_ / name).string());
    ASSERT_TRUE(in);
    EXPECT_EQ(in->spec().get_string_attribute("ProgrammableShading:scene"), metadata[0].second);
    EXPECT_EQ(in->spec().get_string_attribute("ImageDescription").find(metadata[0].second), std::string::npos);
  }
}

TEST_F(ImageIo, OwnImageDescriptionSurvivesThePacking) {
  const ps::io::Metadata metadata = {{"ImageDescription", "my words"}, {"ProgrammableShading:scene", bigJson()}};
  for (const char* name : {"d.tif", "d.png", "d.jpg"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(writeImage(dir_ / name, ramp(8, 4, 3), {.metadata = metadata}).ok());
    auto read = readImageMetadata(dir_ / name);
    ASSERT_TRUE(read.ok()) << read.error();
    EXPECT_EQ((*read)["ImageDescription"], "my words");
    EXPECT_EQ((*read)["ProgrammableShading:scene"], metadata[1].second);
  }
}

TEST_F(ImageIo, JpegKeepsMetadataUpToItsLimit) {
  const ps::io::Metadata small = {{"ProgrammableShading:scene", bigJson()}, {"Software", "PS"}};
  ASSERT_TRUE(writeImage(dir_ / "s.jpg", ramp(8, 4, 3), {.metadata = small}).ok());
  auto read = readImageMetadata(dir_ / "s.jpg");
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ((*read)["ProgrammableShading:scene"], small[0].second);
  EXPECT_EQ((*read)["Software"], "PS");

  const ps::io::Metadata huge = {{"ProgrammableShading:scene", std::string(70000, 'x')}};
  const ps::Status s = writeImage(dir_ / "huge.jpg", ramp(8, 4, 3), {.metadata = huge});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("a JPEG file holds at most"), std::string::npos) << s.error();
  EXPECT_FALSE(fs::exists(dir_ / "huge.jpg"));
}

TEST_F(ImageIo, BadMetadataIsRefused) {
  const ps::Status nul = writeImage(dir_ / "n.png", ramp(4, 4, 3), {.metadata = {{"a:b", std::string("x\0y", 3)}}});
  ASSERT_FALSE(nul.ok());
  EXPECT_NE(nul.error().find("NUL"), std::string::npos) << nul.error();
  const ps::Status twice = writeImage(dir_ / "t.png", ramp(4, 4, 3), {.metadata = {{"a:b", "1"}, {"a:b", "2"}}});
  ASSERT_FALSE(twice.ok());
  EXPECT_NE(twice.error().find("twice"), std::string::npos) << twice.error();
  EXPECT_EQ(filesInDir(), 0);
}

TEST_F(ImageIo, ReadMetadataOfAMissingOrBrokenFileFails) {
  auto missing = readImageMetadata(dir_ / "none.png");
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("none.png: no such file"), std::string::npos) << missing.error();
  std::ofstream(dir_ / "bad.exr") << "not an image";
  EXPECT_FALSE(readImageMetadata(dir_ / "bad.exr").ok());
}

TEST_F(ImageIo, NoOverwriteRefusesAnExistingFileAndLeavesItAlone) {
  const fs::path file = dir_ / "taken.png";
  ASSERT_TRUE(writeImage(file, ramp(8, 8, 3)).ok());
  const std::string before = bytesOf(file);
  const ps::Status s = writeImage(file, ramp(4, 2, 1), {.overwrite = false});
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error(), "cannot write " + file.string() + ": " + file.string() + " already exists");
  EXPECT_TRUE(existsError(s));
  EXPECT_EQ(bytesOf(file), before);
  EXPECT_EQ(filesInDir(), 1) << "no temporary file left";

  ASSERT_TRUE(writeImage(dir_ / "fresh.exr", ramp(4, 2, 1), {.overwrite = false}).ok());
  EXPECT_EQ(loadImage(dir_ / "fresh.exr")->width, 4);
}

TEST_F(ImageIo, ExistsErrorIsOnlyForTakenNames) {
  EXPECT_FALSE(existsError(ps::Status{}));
  EXPECT_FALSE(existsError(writeImage(dir_ / "no" / "x.png", ramp(4, 4, 3), {.overwrite = false})));
  EXPECT_FALSE(existsError(writeImage(dir_ / "x.notaformat", ramp(4, 4, 3), {.overwrite = false})));
  EXPECT_FALSE(existsError(ps::fail("cannot write a.png: b.png already exists")));
  EXPECT_TRUE(existsError(ps::fail("cannot write a: b.png: a: b.png already exists")));
}

TEST_F(ImageIo, ReadOnlyDirectoryGivesAClearMessageAndNoFile) {
  if (::geteuid() == 0) GTEST_SKIP() << "root writes through a read-only mode; the other unwritable tests still run";
  const fs::path locked = dir_ / "locked";
  fs::create_directory(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  const ps::Status s = writeImage(locked / "x.png", ramp(4, 4, 3));
  fs::permissions(locked, fs::perms::owner_all);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.error().rfind("cannot write " + (locked / "x.png").string() + ": ", 0), 0u) << s.error();
  EXPECT_TRUE(fs::is_empty(locked));
}

TEST_F(ImageIo, TargetUnderAFileOrAMissingDirectoryLeavesNoFile) {
  std::ofstream(dir_ / "plain") << "a file, not a directory";
  for (const fs::path& file : {dir_ / "plain" / "x.png", dir_ / "gone" / "x.exr"}) {
    const ps::Status s = writeImage(file, ramp(4, 4, 3), {.overwrite = false});
    ASSERT_FALSE(s.ok());
    EXPECT_EQ(s.error().rfind("cannot write " + file.string() + ": ", 0), 0u) << s.error();
    EXPECT_FALSE(existsError(s));
  }
  EXPECT_EQ(filesInDir(), 1);
  EXPECT_EQ(bytesOf(dir_ / "plain"), "a file, not a directory");
}

}  // namespace
