// The Export panel's settings, without ImGui: formats in words, sizes,
// clamping with a note, the output spec per format, transparency rules,
// and the frame count of a sequence.
#include <gtest/gtest.h>

#include <limits>

#include "ui/export_panel.h"

namespace {

using namespace ps::ui;
using ps::ImageFormat;

TEST(ExportSettings, EachFormatIsDescribedInWords) {
  // The format itself comes from io::formatForPath (test_image_format.cpp).
  EXPECT_NE(describeFormat(ps::ImageFormat::Png).find("PNG"), std::string::npos);
  EXPECT_NE(describeFormat(ps::ImageFormat::Jpeg).find("no alpha"), std::string::npos);
  EXPECT_NE(describeFormat(ps::ImageFormat::Exr).find("OpenEXR"), std::string::npos);
  EXPECT_NE(describeFormat(ps::ImageFormat::Tiff).find("keeps alpha"), std::string::npos);
  EXPECT_NE(describeFormat(ps::ImageFormat::Hdr).find("no scene record"), std::string::npos);
}

TEST(ExportSettings, SizeIsTheViewportTwiceItOrCustom) {
  ExportSettings s;
  const PixelSize viewport{593, 401};
  s.size = SizeChoice::Viewport;
  EXPECT_EQ(exportSize(s, viewport).width, 593);
  s.size = SizeChoice::TwiceViewport;
  EXPECT_EQ(exportSize(s, viewport).width, 1186);
  EXPECT_EQ(exportSize(s, viewport).height, 802);
  s.size = SizeChoice::Custom;
  s.custom = {640, 360};
  EXPECT_EQ(exportSize(s, viewport).height, 360);
}

TEST(ExportSettings, ClampingSaysWhatItChanged) {
  ExportSettings s;
  s.custom = {9000, 0};
  s.supersample = 3;
  s.jpegQuality = 140;
  const std::string note = clampSettings(s);
  EXPECT_EQ(s.custom.width, 8192);
  EXPECT_EQ(s.custom.height, 1);
  EXPECT_EQ(s.supersample, 1);
  EXPECT_EQ(s.jpegQuality, 100);
  EXPECT_NE(note.find("width 9000"), std::string::npos) << note;
  EXPECT_NE(note.find("height 0"), std::string::npos) << note;
  ExportSettings fine;
  EXPECT_EQ(clampSettings(fine), "");
}

TEST(ExportSettings, TheOutputSpecTakesTheDepthOfItsFormat) {
  ExportSettings s;
  s.pngBits = 16;
  s.exrFloat = true;
  s.tiffBits = 32;
  s.jpegQuality = 40;
  const PixelSize size{320, 200};
  EXPECT_EQ(outputSpecFor(s, ImageFormat::Png, size, 4).bits, 16);
  EXPECT_EQ(outputSpecFor(s, ImageFormat::Exr, size, 4).bits, 32);
  EXPECT_EQ(outputSpecFor(s, ImageFormat::Tiff, size, 4).bits, 32);
  EXPECT_EQ(outputSpecFor(s, ImageFormat::Jpeg, size, 4).jpegQuality, 40);
  EXPECT_EQ(outputSpecFor(s, ImageFormat::Jpeg, size, 4).bits, 0);
  s.exrFloat = false;
  EXPECT_EQ(outputSpecFor(s, ImageFormat::Exr, size, 4).bits, 16);
  s.supersample = 2;
  const ps::OutputSpec o = outputSpecFor(s, ImageFormat::Tiff, size, 8);
  EXPECT_EQ(o.width, 320);
  EXPECT_EQ(o.height, 200);
  EXPECT_EQ(o.samples, 8);
  EXPECT_EQ(o.supersample, 2);
  EXPECT_EQ(o.format, ImageFormat::Tiff);
  EXPECT_FALSE(o.transparent);
}

TEST(ExportSettings, TransparencyOnlyForFormatsWithAlphaOfTheSceneAlone) {
  ExportSettings s;
  s.transparent = true;
  EXPECT_TRUE(wantsTransparency(s, ImageFormat::Png));
  EXPECT_TRUE(wantsTransparency(s, ImageFormat::Exr));
  EXPECT_TRUE(wantsTransparency(s, ImageFormat::Tiff));
  EXPECT_FALSE(wantsTransparency(s, ImageFormat::Jpeg));
  EXPECT_FALSE(wantsTransparency(s, ImageFormat::Hdr));
  EXPECT_TRUE(outputSpecFor(s, ImageFormat::Png, {8, 8}, 4).transparent);
  EXPECT_FALSE(outputSpecFor(s, ImageFormat::Jpeg, {8, 8}, 4).transparent);
  s.source = SourceChoice::WindowWithUi;
  EXPECT_FALSE(wantsTransparency(s, ImageFormat::Png));
  s.source = SourceChoice::Scene;
  s.transparent = false;
  EXPECT_FALSE(wantsTransparency(s, ImageFormat::Png));
}

TEST(ExportSettings, SequenceFramesAreDurationTimesRateAtLeastOne) {
  ExportSettings s;
  s.duration = 2.0;
  s.fps = 30.0;
  EXPECT_EQ(sequenceFrames(s), 60);
  s.duration = 0.0;
  EXPECT_EQ(sequenceFrames(s), 1);
  s.duration = std::numeric_limits<double>::infinity();
  EXPECT_EQ(sequenceFrames(s), 1);
}

}  // namespace
