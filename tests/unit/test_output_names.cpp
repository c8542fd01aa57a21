// Export file names (export/output_names.h): frame patterns with one
// printf-style frame number, and the next free name for a still.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "export/output_names.h"
#include "temp_dir.h"

namespace {

using namespace ps::exporting;
namespace fs = std::filesystem;

std::string formatted(const std::string& pattern, int frame) {
  auto parsed = FramePattern::parse(pattern);
  if (!parsed) {
    ADD_FAILURE() << pattern << ": " << parsed.error();
    return {};
  }
  return parsed->format(frame).string();
}

std::string parseError(const std::string& pattern) {
  auto parsed = FramePattern::parse(pattern);
  if (parsed) {
    ADD_FAILURE() << pattern << " parsed, but should not have";
    return {};
  }
  return parsed.error();
}

TEST(FramePattern, PadsToTheGivenWidth) {
  EXPECT_EQ(formatted("frame_%04d.png", 0), "frame_0000.png");
  EXPECT_EQ(formatted("frame_%04d.png", 7), "frame_0007.png");
  EXPECT_EQ(formatted("frame_%04d.png", 12345), "frame_12345.png");
  EXPECT_EQ(formatted("f%09d.exr", 42), "f000000042.exr");
  EXPECT_EQ(formatted("f%01d.exr", 42), "f42.exr");
}

TEST(FramePattern, PlainDHasNoPadding) {
  EXPECT_EQ(formatted("shot%d.png", 3), "shot3.png");
  EXPECT_EQ(formatted("shot%d.png", 120), "shot120.png");
  EXPECT_EQ(formatted("%d", 5), "5");
}

TEST(FramePattern, DoublePercentIsALiteralPercent) {
  EXPECT_EQ(formatted("100%%_%03d.png", 9), "100%_009.png");
  EXPECT_EQ(formatted("%03d_%%%%.png", 9), "009_%%.png");
}

TEST(FramePattern, KeepsTheDirectoryPartAndTheText) {
  auto parsed = FramePattern::parse("out/run 1/f_%03d.png");
  ASSERT_TRUE(parsed) << parsed.error();
  EXPECT_EQ(parsed->format(4), fs::path("out/run 1/f_004.png"));
  EXPECT_EQ(parsed->text(), "out/run 1/f_%03d.png");
}

TEST(FramePattern, NoFrameNumberSuggestsOne) {
  EXPECT_EQ(parseError("frame.png"), "frame.png has no frame number: use %d or %04d, e.g. frame_%04d.png");
  EXPECT_EQ(parseError("out/shot.exr"), "out/shot.exr has no frame number: use %d or %04d, e.g. out/shot_%04d.exr");
  // %% is a percent sign, not a frame number.
  EXPECT_NE(parseError("100%%.png").find("has no frame number"), std::string::npos);
}

TEST(FramePattern, TwoFrameNumbersAreAnError) {
  const std::string e = parseError("f_%04d_%d.png");
  EXPECT_NE(e.find("f_%04d_%d.png"), std::string::npos) << e;
  EXPECT_NE(e.find("more than one frame number"), std::string::npos) << e;
}

TEST(FramePattern, OtherConversionsAreNamed) {
  const std::string s = parseError("frame_%s.png");
  EXPECT_EQ(s.rfind("%s in frame_%s.png is not a frame number", 0), 0u) << s;
  const std::string x = parseError("frame_%x.png");
  EXPECT_EQ(x.rfind("%x in frame_%x.png is not a frame number", 0), 0u) << x;
  // Space padding and padding wider than nine digits are not offered.
  EXPECT_EQ(parseError("f%4d.png").rfind("%4d in", 0), 0u);
  EXPECT_EQ(parseError("f%010d.png").rfind("%010d in", 0), 0u);
  EXPECT_EQ(parseError("f%00d.png").rfind("%00d in", 0), 0u);
  EXPECT_NE(parseError("frame_%").find("lone %"), std::string::npos);
}

TEST(LooksLikePattern, AnyConversionButDoublePercent) {
  EXPECT_TRUE(looksLikePattern("frame_%04d.png"));
  EXPECT_TRUE(looksLikePattern("frame_%d.png"));
  EXPECT_TRUE(looksLikePattern("frame_%s.png"));  // so that parse() can say why not
  EXPECT_TRUE(looksLikePattern("50%"));
  EXPECT_FALSE(looksLikePattern("frame.png"));
  EXPECT_FALSE(looksLikePattern("100%%.png"));
  EXPECT_FALSE(looksLikePattern(""));
}

TEST(NextFreeName, WantedNameWhenAbsent) {
  ps::test::TempDir dir("output_names");
  EXPECT_EQ(nextFreeName(dir / "shot.png"), dir / "shot.png");
}

TEST(NextFreeName, CountsPastTakenNames) {
  ps::test::TempDir dir("output_names");
  dir.write("", "shot.png", "x");
  EXPECT_EQ(nextFreeName(dir / "shot.png"), dir / "shot_0001.png");
  dir.write("", "shot_0001.png", "x");
  dir.write("", "shot_0002.png", "x");
  dir.write("", "shot_0004.png", "x");
  EXPECT_EQ(nextFreeName(dir / "shot.png"), dir / "shot_0003.png");
  // Other extensions do not take the name.
  ps::test::TempDir other("output_names");
  other.write("", "shot.png", "x");
  other.write("", "shot_0001.exr", "x");
  EXPECT_EQ(nextFreeName(other / "shot.png"), other / "shot_0001.png");
}

TEST(NextFreeName, WorksInASubdirectoryAndWithoutExtension) {
  ps::test::TempDir dir("output_names");
  dir.write("renders", "still", "x");
  dir.write("renders", "still_0001", "x");
  EXPECT_EQ(nextFreeName(dir / "renders" / "still"), dir / "renders" / "still_0002");
}

TEST(NextFreeName, DanglingLinkCountsAsTaken) {
  ps::test::TempDir dir("output_names");
  fs::create_symlink(dir / "nowhere.png", dir / "shot.png");
  EXPECT_EQ(nextFreeName(dir / "shot.png"), dir / "shot_0001.png");
}

TEST(NextFreeName, RelativeNameStaysRelative) {
  ps::test::TempDir dir("output_names");
  dir.write("", "a.png", "x");
  const fs::path previous = fs::current_path();
  fs::current_path(dir.path());
  const fs::path got = nextFreeName("a.png");
  fs::current_path(previous);
  EXPECT_EQ(got, fs::path("a_0001.png"));
}

}  // namespace
