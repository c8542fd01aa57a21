#include "render/bpt.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>

#include "render/teapot_bpt_text.h"

namespace {

using ps::render::parseBpt;

// One patch whose control point k is (k, 10 + k, 20 + k), so that every
// value shows where it landed.
std::string onePatch() {
  std::string text = "1\n3 3\n";
  for (int k = 0; k < 16; ++k) {
    text += std::to_string(k) + " " + std::to_string(10 + k) + ".5 " + std::to_string(20 + k) + "e0\n";
  }
  return text;
}

// onePatch() with line `number` (1-based) replaced.
std::string withLine(int number, const std::string& replacement) {
  std::istringstream in(onePatch());
  std::string out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) out += (n == number ? replacement : line) + "\n";
  return out;
}

// Parses text that must fail and returns the message.
std::string errorOf(const std::string& text, std::string_view name = "test.bpt") {
  auto result = parseBpt(text, name);
  EXPECT_FALSE(result.ok()) << "accepted:\n" << text;
  return result.ok() ? std::string() : result.error();
}

TEST(Bpt, ParsesOneHandWrittenPatch) {
  auto patches = parseBpt(onePatch());
  ASSERT_TRUE(patches.ok()) << patches.error();
  ASSERT_EQ(patches->size(), 1u);
  for (int k = 0; k < 16; ++k) {
    const glm::vec3 p = (*patches)[0].points[std::size_t(k)];
    EXPECT_EQ(p, glm::vec3(float(k), 10.5f + float(k), 20.0f + float(k))) << "point " << k;
  }
}

TEST(Bpt, ToleratesBlankLinesTabsAndCrLf) {
  std::string text = "\n1\r\n\n3\t3\r\n";
  for (int k = 0; k < 16; ++k) text += "  1.25\t-2 " + std::to_string(k) + "  \r\n";
  text += "\n   \n";
  auto patches = parseBpt(text);
  ASSERT_TRUE(patches.ok()) << patches.error();
  EXPECT_EQ((*patches)[0].points[15], glm::vec3(1.25f, -2.0f, 15.0f));
}

TEST(Bpt, AcceptsAMissingFinalNewline) {
  std::string text = onePatch();
  text.pop_back();
  auto patches = parseBpt(text);
  ASSERT_TRUE(patches.ok()) << patches.error();
  EXPECT_EQ((*patches)[0].points[15], glm::vec3(15.0f, 25.5f, 35.0f));
}

TEST(Bpt, ParsesTheTeapot) {
  auto patches = parseBpt(ps::render::teapotBptText(), "teapot.bpt");
  ASSERT_TRUE(patches.ok()) << patches.error();
  ASSERT_EQ(patches->size(), 32u);
  EXPECT_EQ((*patches)[0].points[0], glm::vec3(1.4f, 0.0f, 2.4f));
  EXPECT_EQ((*patches)[0].points[1], glm::vec3(1.4f, -0.784f, 2.4f));
  // The last patch closes the bottom: its first row is the bottom centre.
  EXPECT_EQ((*patches)[31].points[0], glm::vec3(0.0f));
  EXPECT_EQ((*patches)[31].points[15], glm::vec3(1.5f, 0.0f, 0.15f));
}

TEST(Bpt, CompiledInTextMatchesTheFile) {
  std::ifstream file(PS_SOURCE_DIR "/assets/teapot/teapot.bpt", std::ios::binary);
  ASSERT_TRUE(file) << "cannot open the teapot file";
  std::ostringstream contents;
  contents << file.rdbuf();
  EXPECT_EQ(contents.str(), std::string(ps::render::teapotBptText()));
}

TEST(Bpt, RejectsEmptyText) {
  EXPECT_EQ(errorOf(""), "test.bpt line 1: the text is empty, expected the patch count");
  EXPECT_EQ(errorOf("\n  \n"), "test.bpt line 1: the text is empty, expected the patch count");
}

TEST(Bpt, RejectsBadCounts) {
  EXPECT_EQ(errorOf(withLine(1, "0")), "test.bpt line 1: the patch count must be at least 1, got 0");
  EXPECT_EQ(errorOf(withLine(1, "-3")), "test.bpt line 1: the patch count must be at least 1, got -3");
  EXPECT_EQ(errorOf(withLine(1, "one")), "test.bpt line 1: the patch count \"one\" is not a whole number");
  EXPECT_EQ(errorOf(withLine(1, "1.5")), "test.bpt line 1: the patch count \"1.5\" is not a whole number");
  EXPECT_EQ(errorOf(withLine(1, "1 1")),
            "test.bpt line 1: expected the patch count alone on the line, got 2 items");
  EXPECT_EQ(errorOf(withLine(1, "99999999999999999999")),
            "test.bpt line 1: the patch count 99999999999999999999 needs 17 lines per patch, but the text has only "
            "18 lines");
  // A count the text cannot hold is refused before anything is allocated.
  EXPECT_EQ(errorOf(withLine(1, "4000000000")),
            "test.bpt line 1: the patch count 4000000000 needs 17 lines per patch, but the text has only 18 lines");
  EXPECT_EQ(errorOf("\n\n2\n" + onePatch().substr(2)),
            "test.bpt line 3: the patch count 2 needs 17 lines per patch, but the text has only 20 lines");
}

TEST(Bpt, RejectsOtherDegrees) {
  EXPECT_EQ(errorOf(withLine(2, "2 3")),
            "test.bpt line 2: only bicubic patches (degrees \"3 3\") are supported, patch 1 has \"2 3\"");
  EXPECT_EQ(errorOf(withLine(2, "3 x")),
            "test.bpt line 2: only bicubic patches (degrees \"3 3\") are supported, patch 1 has \"3 x\"");
  EXPECT_EQ(errorOf(withLine(2, "3")), "test.bpt line 2: expected the 2 degrees of patch 1 (\"3 3\"), got 1 items");
  EXPECT_EQ(errorOf(withLine(2, "3 3 3")),
            "test.bpt line 2: expected the 2 degrees of patch 1 (\"3 3\"), got 3 items");
}

TEST(Bpt, RejectsMalformedControlPoints) {
  EXPECT_EQ(errorOf(withLine(7, "1 2"), "teapot.bpt"),
            "teapot.bpt line 7: expected 3 numbers for a control point, got 2 (control point 5 of 16 of patch 1)");
  EXPECT_EQ(errorOf(withLine(18, "1 2 3 4")),
            "test.bpt line 18: expected 3 numbers for a control point, got 4 (control point 16 of 16 of patch 1)");
  EXPECT_EQ(errorOf(withLine(3, "1 abc 3")),
            "test.bpt line 3: \"abc\" is not a finite number (control point 1 of 16 of patch 1)");
  // Comma decimals are what a German locale would write; they must not
  // slip through as 1 or depend on the locale.
  EXPECT_EQ(errorOf(withLine(4, "1,5 2 3")),
            "test.bpt line 4: \"1,5\" is not a finite number (control point 2 of 16 of patch 1)");
  EXPECT_EQ(errorOf(withLine(5, "1 2 3x")),
            "test.bpt line 5: \"3x\" is not a finite number (control point 3 of 16 of patch 1)");
  EXPECT_EQ(errorOf(withLine(6, "nan 2 3")),
            "test.bpt line 6: \"nan\" is not a finite number (control point 4 of 16 of patch 1)");
  EXPECT_EQ(errorOf(withLine(6, "1 inf 3")),
            "test.bpt line 6: \"inf\" is not a finite number (control point 4 of 16 of patch 1)");
  EXPECT_EQ(errorOf(withLine(6, "1 2 1e999")),
            "test.bpt line 6: \"1e999\" is not a finite number (control point 4 of 16 of patch 1)");
}

TEST(Bpt, RejectsTruncatedText) {
  const std::string full = onePatch();
  // Cut after line 10: the count, the degrees and 8 control points.
  std::size_t cut = 0;
  for (int n = 0; n < 10; ++n) cut = full.find('\n', cut) + 1;
  // The text still has room in lines for a patch only if blank lines pad it.
  const std::string padded = full.substr(0, cut) + std::string(8, '\n');
  EXPECT_EQ(errorOf(padded), "test.bpt line 18: the text ends early, expected control point 9 of 16 of patch 1");
  EXPECT_EQ(errorOf("1\n" + std::string(17, '\n')),
            "test.bpt line 18: the text ends early, expected the degrees of patch 1");
  // Without the padding the count check catches the same file first.
  EXPECT_EQ(errorOf(full.substr(0, cut)),
            "test.bpt line 1: the patch count 1 needs 17 lines per patch, but the text has only 10 lines");
}

TEST(Bpt, RejectsTrailingText) {
  EXPECT_EQ(errorOf(onePatch() + "\n3 3\n"),
            "test.bpt line 20: unexpected text after the last of the 1 patches: \"3\"");
  EXPECT_EQ(errorOf(onePatch() + "junk"),
            "test.bpt line 19: unexpected text after the last of the 1 patches: \"junk\"");
}

TEST(Bpt, DefaultSourceNameIsBpt) {
  auto result = parseBpt("0\n");
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().rfind("BPT line 1: ", 0), 0u) << result.error();
}

}  // namespace
