// The small PNG and JPEG codecs against OpenImageIO reading the same files:
// the same pixels to the bit at 8 and 16 bits, and the same metadata, for
// files the codecs write, files OpenImageIO wrote (earlier exports) and the
// shipped images. This binary links OpenImageIO itself to be the reference.
#include <OpenImageIO/imageio.h>
#include <gtest/gtest.h>

#include <cstring>
#include <map>
#include <random>
#include <string>

#include "io/image_io.h"
#include "io/metadata_packing.h"
#include "temp_dir.h"

namespace {

namespace fs = std::filesystem;
using ps::Image;

// What OpenImageIO reads: floats, straight alpha, as the program used to.
Image oiioPixels(const fs::path& file) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(file.string(), &config);
  if (!in) return {};
  Image image(in->spec().width, in->spec().height, std::min(in->spec().nchannels, 4));
  if (!in->read_image(0, 0, 0, image.channels, OIIO::TypeDesc::FLOAT, image.pixels.data())) return {};
  return image;
}

// What OpenImageIO reports as text, unpacked as readImageMetadata does.
std::map<std::string, std::string> oiioText(const fs::path& file) {
  std::map<std::string, std::string> out;
  auto in = OIIO::ImageInput::open(file.string());
  if (!in) return out;
  for (const OIIO::ParamValue& p : in->spec().extra_attribs)
    if (p.type() == OIIO::TypeDesc::STRING) out[p.name().string()] = p.get_string();
  ps::io::detail::unpackCarrier(out);
  return out;
}

void oiioWrite(const fs::path& file, const Image& image, OIIO::TypeDesc type, const ps::io::Metadata& metadata) {
  auto out = OIIO::ImageOutput::create(file.string());
  ASSERT_TRUE(out);
  OIIO::ImageSpec spec(image.width, image.height, image.channels, type);
  spec.attribute("oiio:UnassociatedAlpha", 1);
  for (const auto& [k, v] : metadata) spec.attribute(k, v);
  ASSERT_TRUE(out->open(file.string(), spec));
  ASSERT_TRUE(out->write_image(OIIO::TypeDesc::FLOAT, image.pixels.data()));
  ASSERT_TRUE(out->close());
}

Image noise(int w, int h, int channels, unsigned seed) {
  Image image(w, h, channels);
  std::mt19937 random(seed);
  std::uniform_real_distribution<float> uniform(-0.05f, 1.05f);
  for (float& v : image.pixels) v = uniform(random);
  return image;
}

// Exactly the same floats, and where not, the first place they differ.
void expectSamePixels(const fs::path& file) {
  SCOPED_TRACE(file.string());
  const Image reference = oiioPixels(file);
  ASSERT_FALSE(reference.empty());
  auto ours = ps::io::loadImage(file);
  ASSERT_TRUE(ours.ok()) << ours.error();
  ASSERT_EQ(ours->width, reference.width);
  ASSERT_EQ(ours->height, reference.height);
  ASSERT_EQ(ours->channels, reference.channels);
  for (std::size_t i = 0; i < reference.pixels.size(); ++i)
    ASSERT_EQ(std::memcmp(&ours->pixels[i], &reference.pixels[i], sizeof(float)), 0)
        << "value " << i << ": " << ours->pixels[i] << " vs OpenImageIO's " << reference.pixels[i];
}

const ps::io::Metadata kRecord = {{"ProgrammableShading:scene", "{\n  \"caf\xc3\xa9\": \"\\\"x\\\"\"\n}\n"},
                                  {"Software", "ProgrammableShading 0.1.0"},
                                  {"ImageDescription", "my words"},
                                  {"Artist", "a  b"},
                                  {"Title", "packed in PNG and JPEG"},
                                  {"compression", "not a setting"}};

TEST(SmallCodecs, PngPixelsMatchOpenImageIOAt8And16Bits) {
  ps::test::TempDir dir("ps_small_png");
  for (int channels = 1; channels <= 4; ++channels)
    for (int bits : {8, 16}) {
      const Image image = noise(37, 11, channels, unsigned(channels * bits));
      const fs::path ours = dir / ("ours" + std::to_string(channels) + "_" + std::to_string(bits) + ".png");
      ASSERT_TRUE(ps::io::writeImage(ours, image, {.bitsPerChannel = bits}).ok());
      expectSamePixels(ours);
      const fs::path theirs = dir / ("oiio" + std::to_string(channels) + "_" + std::to_string(bits) + ".png");
      oiioWrite(theirs, image, bits == 8 ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::UINT16, {});
      expectSamePixels(theirs);
      // The same file either way: the codec stores what OpenImageIO stored.
      EXPECT_EQ(oiioPixels(ours).pixels, oiioPixels(theirs).pixels);
    }
  for (const auto& entry : fs::directory_iterator(fs::path(PS_SOURCE_DIR) / "images"))
    if (entry.path().extension() == ".png") expectSamePixels(entry.path());
}

TEST(SmallCodecs, JpegPixelsMatchOpenImageIO) {
  ps::test::TempDir dir("ps_small_jpeg");
  for (int channels : {1, 3, 4}) {
    const Image image = noise(45, 19, channels, unsigned(channels));
    const fs::path ours = dir / ("ours" + std::to_string(channels) + ".jpg");
    ASSERT_TRUE(ps::io::writeImage(ours, image, {.jpegQuality = 90}).ok());
    expectSamePixels(ours);
    const fs::path theirs = dir / ("oiio" + std::to_string(channels) + ".jpg");
    Image kept = image;
    if (channels == 4) kept = noise(45, 19, 3, 3);
    oiioWrite(theirs, kept, OIIO::TypeDesc::UINT8, {});
    expectSamePixels(theirs);
  }
  expectSamePixels(fs::path(PS_SOURCE_DIR) / "images" / "lightprobe.jpg");
}

// readImageMetadata through the small codecs is OpenImageIO's reading of
// the same file, entry for entry, and holds every name that was written.
void expectSameText(const fs::path& file, const ps::io::Metadata& written) {
  SCOPED_TRACE(file.string());
  auto ours = ps::io::readImageMetadata(file);
  ASSERT_TRUE(ours.ok()) << ours.error();
  EXPECT_EQ(*ours, oiioText(file));
  for (const auto& [name, value] : written) EXPECT_EQ((*ours)[name], value) << name;
}

TEST(SmallCodecs, PngMetadataIsOpenImageIOsReading) {
  ps::test::TempDir dir("ps_small_png_text");
  for (int bits : {8, 16}) {
    const fs::path ours = dir / ("ours" + std::to_string(bits) + ".png");
    ASSERT_TRUE(ps::io::writeImage(ours, noise(8, 4, 3, 1), {.bitsPerChannel = bits, .metadata = kRecord}).ok());
    expectSameText(ours, kRecord);
  }
  // A PNG the program wrote through OpenImageIO before: the same stored form.
  auto stored = ps::io::detail::storedForm(ps::io::detail::Container::Png, kRecord);
  ASSERT_TRUE(stored.ok());
  oiioWrite(dir / "old.png", noise(8, 4, 4, 2), OIIO::TypeDesc::UINT8, *stored);
  expectSameText(dir / "old.png", kRecord);
  expectSameText(fs::path(PS_SOURCE_DIR) / "images" / "normalmap.png", {});
}

TEST(SmallCodecs, JpegMetadataIsOpenImageIOsReading) {
  ps::test::TempDir dir("ps_small_jpeg_text");
  const fs::path ours = dir / "ours.jpg";
  ASSERT_TRUE(ps::io::writeImage(ours, noise(8, 4, 3, 1), {.metadata = kRecord}).ok());
  expectSameText(ours, kRecord);
  const ps::io::Metadata trailing = {{"Make", "x  "}, {"Model", "ab"}};
  ASSERT_TRUE(ps::io::writeImage(dir / "short.jpg", noise(8, 4, 1, 1), {.metadata = trailing}).ok());
  auto ours2 = ps::io::readImageMetadata(dir / "short.jpg");
  ASSERT_TRUE(ours2.ok());
  EXPECT_EQ(*ours2, oiioText(dir / "short.jpg"));
  // A JPEG written through OpenImageIO (Exif, IPTC and a comment): the record
  // and the Exif text come back, each as OpenImageIO reads it.
  auto stored = ps::io::detail::storedForm(ps::io::detail::Container::Jpeg, kRecord);
  ASSERT_TRUE(stored.ok());
  oiioWrite(dir / "old.jpg", noise(8, 4, 3, 2), OIIO::TypeDesc::UINT8, *stored);
  auto old = ps::io::readImageMetadata(dir / "old.jpg");
  ASSERT_TRUE(old.ok()) << old.error();
  const auto reference = oiioText(dir / "old.jpg");
  for (const auto& [name, value] : *old) EXPECT_EQ(reference.count(name) ? reference.at(name) : "<none>", value) << name;
  for (const auto& [name, value] : kRecord) EXPECT_EQ((*old)[name], value) << name;
}

TEST(SmallCodecs, FormatNamesAreOpenImageIOs) {
  const std::string list = OIIO::get_string_attribute("format_list");
  ASSERT_FALSE(list.empty());
  std::size_t start = 0;
  while (start <= list.size()) {
    const std::size_t comma = std::min(list.find(',', start), list.size());
    const std::string name = list.substr(start, comma - start);
    EXPECT_TRUE(ps::io::detail::isOiioFormatName(name)) << name;
    EXPECT_TRUE(OIIO::is_imageio_format_name(name)) << name;
    start = comma + 1;
  }
  EXPECT_TRUE(ps::io::detail::isOiioFormatName("OpenEXR"));
  EXPECT_FALSE(ps::io::detail::isOiioFormatName("ProgrammableShading"));
  EXPECT_FALSE(OIIO::is_imageio_format_name("ProgrammableShading"));
}

}  // namespace
