// The Export panel's settings, without ImGui: formats from names, sizes,
// clamping with a note, write options per format, transparency rules, and
// the frame count of a sequence.
#include <gtest/gtest.h>

#include <limits>

#include "ui/export_panel.h"

namespace {

using namespace ps::ui;

TEST(ExportSettings, FormatComesFromTheExtensionInAnyCase) {
  EXPECT_EQ(formatOf("a.png"), ImageFormat::Png);
  EXPECT_EQ(formatOf("dir/a.JPEG"), ImageFormat::Jpeg);
  EXPECT_EQ(formatOf("a.jpg"), ImageFormat::Jpeg);
  EXPECT_EQ(formatOf("a.Exr"), ImageFormat::Exr);
  EXPECT_EQ(formatOf("a.tiff"), ImageFormat::Tiff);
  EXPECT_EQ(formatOf("a.gif"), ImageFormat::Unknown);
  EXPECT_EQ(formatOf("noextension"), ImageFormat::Unknown);
  EXPECT_NE(describeFormat(ImageFormat::Unknown, "a.gif").find(".gif"), std::string::npos);
  EXPECT_NE(describeFormat(ImageFormat::Unknown, "a").find("no extension"), std::string::npos);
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

TEST(ExportSettings, WriteOptionsFollowTheFormat) {
  ExportSettings s;
  s.pngBits = 16;
  s.exrFloat = true;
  s.tiffBits = 32;
  s.jpegQuality = 40;
  EXPECT_EQ(writeOptionsFor(s, ImageFormat::Png).bitsPerChannel, 16);
  EXPECT_EQ(writeOptionsFor(s, ImageFormat::Exr).bitsPerChannel, 32);
  EXPECT_EQ(writeOptionsFor(s, ImageFormat::Tiff).bitsPerChannel, 32);
  EXPECT_EQ(writeOptionsFor(s, ImageFormat::Jpeg).jpegQuality, 40);
  s.exrFloat = false;
  EXPECT_EQ(writeOptionsFor(s, ImageFormat::Exr).bitsPerChannel, 16);
}

TEST(ExportSettings, TransparencyOnlyForPngAndExrOfTheSceneAlone) {
  ExportSettings s;
  s.transparent = true;
  EXPECT_TRUE(wantsTransparency(s, ImageFormat::Png));
  EXPECT_TRUE(wantsTransparency(s, ImageFormat::Exr));
  EXPECT_FALSE(wantsTransparency(s, ImageFormat::Jpeg));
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
