// `--frame-range FIRST-LAST` (cli/frame_range.h), and how the command line
// takes it: only with --frames.
#include <gtest/gtest.h>

#include <string>

#include "cli/frame_range.h"
#include "cli/options.h"

namespace {

using ps::cli::parseFrameRange;

TEST(FrameRange, TwoNumbersFromZero) {
  const auto r = parseFrameRange("0-119");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->first, 0);
  EXPECT_EQ(r->last, 119);
  const auto one = parseFrameRange("7-7");
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(one->first, 7);
  EXPECT_EQ(one->last, 7);
}

TEST(FrameRange, EverythingElseIsRefusedInWords) {
  for (const char* bad : {"", "5", "-5", "5-", "a-b", "1-2-3", "1 - 2", "+1-2", "99999999999-1"}) {
    std::string why;
    EXPECT_FALSE(parseFrameRange(bad, &why).has_value()) << bad;
    EXPECT_NE(why.find("expected FIRST-LAST"), std::string::npos) << bad << ": " << why;
  }
  std::string why;
  EXPECT_FALSE(parseFrameRange("9-3", &why).has_value());
  EXPECT_EQ(why, "the first frame comes after the last in '9-3'");
}

TEST(FrameRange, TheCommandLineNeedsFramesForIt) {
  const char* with[] = {"ProgrammableShading", "render", "--frames", "10", "--frame-range", "2-4", "--out", "f_%02d.png"};
  const auto ok = ps::cli::parseCommandLine(8, with);
  ASSERT_TRUE(ok.command.has_value()) << ok.error;
  const auto& r = std::get<ps::cli::RenderOptions>(*ok.command);
  ASSERT_TRUE(r.frameRange.has_value());
  EXPECT_EQ(r.frameRange->first, 2);
  EXPECT_EQ(r.frameRange->last, 4);
  const char* without[] = {"ProgrammableShading", "render", "--frame-range", "2-4", "--out", "x.png"};
  const auto refused = ps::cli::parseCommandLine(6, without);
  EXPECT_FALSE(refused.command.has_value());
  EXPECT_NE(refused.error.find("--frame-range requires --frames"), std::string::npos) << refused.error;
}

}  // namespace
