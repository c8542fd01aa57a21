// The export pieces that need no GL: the supersampling filter, alpha for
// each format, the success line, and the progress line's words.
#include <gtest/gtest.h>

#include "commands/progress_line.h"
#include "export/export_entry.h"
#include "export/still_export.h"
#include "render/downsample.h"

namespace {

using namespace ps;

TEST(Downsample, EachPixelIsTheMeanOfItsBlock) {
  ps::Image in(4, 2, 2);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 4; ++x) {
      in.at(x, y)[0] = float(x + 4 * y);  // 0..7
      in.at(x, y)[1] = x < 2 ? 1.0f : 0.0f;
    }
  const ps::Image out = render::downsample(in, 2);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 1);
  EXPECT_FLOAT_EQ(out.at(0, 0)[0], (0 + 1 + 4 + 5) / 4.0f);
  EXPECT_FLOAT_EQ(out.at(1, 0)[0], (2 + 3 + 6 + 7) / 4.0f);
  EXPECT_FLOAT_EQ(out.at(0, 0)[1], 1.0f);
  EXPECT_FLOAT_EQ(out.at(1, 0)[1], 0.0f);
}

TEST(Downsample, FactorOneIsTheSameImageAndFourAveragesSixteen) {
  ps::Image in(4, 4, 1);
  for (int i = 0; i < 16; ++i) in.pixels[std::size_t(i)] = float(i);
  EXPECT_EQ(render::downsample(in, 1).pixels, in.pixels);
  const ps::Image out = render::downsample(in, 4);
  ASSERT_EQ(out.pixels.size(), 1u);
  EXPECT_FLOAT_EQ(out.pixels[0], 7.5f);
}

TEST(ExportAlpha, PngGetsStraightAlphaAndExrKeepsPremultiplied) {
  ps::Image image(2, 1, 4);
  float* edge = image.at(0, 0);
  edge[0] = 0.25f, edge[1] = 0.1f, edge[2] = 0.0f, edge[3] = 0.5f;  // half-covered, premultiplied
  float* empty = image.at(1, 0);
  empty[3] = 0.0f;
  ps::Image png = image, exr = image;
  exporting::prepareAlpha(png, ImageFormat::Png);
  exporting::prepareAlpha(exr, ImageFormat::Exr);
  EXPECT_FLOAT_EQ(png.at(0, 0)[0], 0.5f);
  EXPECT_FLOAT_EQ(png.at(0, 0)[1], 0.2f);
  EXPECT_FLOAT_EQ(png.at(0, 0)[3], 0.5f);
  EXPECT_FLOAT_EQ(png.at(1, 0)[0], 0.0f) << "no colour to recover at alpha 0";
  EXPECT_EQ(exr.pixels, image.pixels);
}

TEST(WrittenLine, SaysTheFileTheSizeAndTheEncoding) {
  exporting::Written w;
  w.file = "poster.png";
  w.output.width = 3840;
  w.output.height = 2160;
  EXPECT_EQ(exporting::writtenLine(w), "wrote poster.png (3840x2160, 8-bit PNG)");
  w.file = "out/shot.exr";
  w.output.format = ImageFormat::Exr;
  w.output.bits = 32;
  w.output.supersample = 2;
  w.output.transparent = true;
  w.madeFolder = "out";
  EXPECT_EQ(exporting::writtenLine(w),
            "wrote out/shot.exr (3840x2160, 32-bit float OpenEXR, 2x supersampled, transparent); made the folder out");
}

TEST(WrittenLine, ASequenceSaysTheCountAndThePattern) {
  exporting::Written w;
  w.file = "frames/f_%04d.jpg";
  w.frames = 120;
  w.output.width = 64;
  w.output.height = 48;
  w.output.format = ImageFormat::Jpeg;
  w.output.jpegQuality = 80;
  EXPECT_EQ(exporting::writtenLine(w), "wrote 120 frames to frames/f_%04d.jpg (64x48, 8-bit JPEG, quality 80)");
  w.frames = 1;
  w.stream = true;
  EXPECT_EQ(exporting::writtenLine(w), "wrote 1 frame to the output stream (64x48, raw 8-bit RGBA)");
}

TEST(ProgressLine, SaysFramesRateAndTimeLeft) {
  exporting::SequenceProgress p;
  p.total = 120;
  p.written = 30;
  p.elapsed = std::chrono::seconds(3);
  EXPECT_EQ(commands::progressText(p), "frame 30/120  10.0 fps  9.0 s left");
  p.written = 0;
  EXPECT_EQ(commands::progressText(p), "frame 0/120");
}

TEST(ProgressLine, IntoAFileItWritesWholeLinesAndAFinalSummary) {
  std::ostringstream out;
  commands::ProgressLine line(out, false);
  exporting::SequenceProgress p;
  p.total = 2;
  p.written = 1;
  p.elapsed = std::chrono::milliseconds(500);
  line.update(p);
  line.update(p);  // within a second of the last: not repeated
  p.written = 2;
  p.elapsed = std::chrono::seconds(1);
  line.finish(p, "done");
  EXPECT_EQ(out.str(), "frame 1/2  2.0 fps  0.5 s left\n2/2 frames in 1.00 s (2.0 fps), done\n");
}

}  // namespace
