// The rule that tells a text file from a binary one (watch/text_file.h):
// no NUL byte and well-formed UTF-8 in the first kTextSniffBytes.
#include "watch/text_file.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "temp_dir.h"

namespace {

using ps::live::kTextSniffBytes;
using ps::live::readTextFile;
using ps::live::readTextFileAs;
using ps::live::whyNotText;
using namespace std::string_literals;

TEST(TextRule, AsciiAndUtf8AreText) {
  EXPECT_EQ(whyNotText(""), "");
  EXPECT_EQ(whyNotText("#version 330 core\nvoid main() {}\n"), "");
  // Two-, three- and four-byte characters, and a byte-order mark.
  EXPECT_EQ(whyNotText("// caf\xC3\xA9, 20 \xE2\x82\xAC, \xF0\x9F\x98\x80\n"), "");
  EXPECT_EQ(whyNotText("\xEF\xBB\xBFvoid main() {}\n"), "");
  // The highest code point.
  EXPECT_EQ(whyNotText("\xF4\x8F\xBF\xBF"), "");
}

TEST(TextRule, ANulByteMeansBinary) {
  EXPECT_EQ(whyNotText("void main() {}\0"s), "it holds NUL bytes");
  // A PNG's first bytes: the signature, then the IHDR length 00 00 00 0D.
  EXPECT_EQ(whyNotText("\x89PNG\r\n\x1A\n\0\0\0\x0DIHDR"s), "it holds NUL bytes");
  // UTF-16 text is not what the driver reads either.
  EXPECT_EQ(whyNotText("v\0o\0i\0d\0"s), "it holds NUL bytes");
}

TEST(TextRule, MalformedUtf8NamesTheFirstBadByte) {
  // Latin-1 "é" is the single byte E9, here the 7th.
  EXPECT_EQ(whyNotText("// caf\xE9 au lait"), "it is not UTF-8 (byte 7)");
  EXPECT_EQ(whyNotText("\x80"), "it is not UTF-8 (byte 1)");            // a lone continuation byte
  EXPECT_EQ(whyNotText("ab\xC0\xAF"), "it is not UTF-8 (byte 3)");      // an overlong '/'
  EXPECT_EQ(whyNotText("\xE0\x80\xAF"), "it is not UTF-8 (byte 1)");    // overlong, three bytes
  EXPECT_EQ(whyNotText("\xED\xA0\x80"), "it is not UTF-8 (byte 1)");    // a UTF-16 surrogate
  EXPECT_EQ(whyNotText("\xF4\x90\x80\x80"), "it is not UTF-8 (byte 1)"); // past U+10FFFF
  EXPECT_EQ(whyNotText("\xFF"), "it is not UTF-8 (byte 1)");
  EXPECT_EQ(whyNotText("x\xC3(y"), "it is not UTF-8 (byte 2)");          // a lead without its continuation
  // A file that ends inside a character.
  EXPECT_EQ(whyNotText("end\xE2\x82"), "it is not UTF-8 (byte 4)");
}

TEST(TextRule, OnlyTheFirstKibibytesAreLookedAt) {
  const std::string head(kTextSniffBytes, 'a');
  EXPECT_EQ(whyNotText(head + "\0"s), "");
  EXPECT_EQ(whyNotText(head + "\xFF"), "");
  EXPECT_EQ(whyNotText(head.substr(1) + "\0"s), "it holds NUL bytes");
  EXPECT_EQ(whyNotText(head.substr(1) + "\xFF"), "it is not UTF-8 (byte " + std::to_string(kTextSniffBytes) + ")");
  // A character that the limit cuts in two is no fault: the rest is in the file.
  const std::string cut = head.substr(2) + "\xE2\x82\xAC" + "tail";
  EXPECT_EQ(whyNotText(cut), "");
  // But a bad byte before the limit still is, even in the character it cuts.
  EXPECT_EQ(whyNotText(head.substr(2) + "\xE2\x28\xAC"), "it is not UTF-8 (byte " + std::to_string(kTextSniffBytes - 1) + ")");
}

class TextFileRead : public ::testing::Test {
 protected:
  ps::test::TempDir tmp{"ps_text_file"};
  std::filesystem::path write(const std::string& name, const std::string& bytes) {
    const auto path = tmp / name;
    std::ofstream(path, std::ios::binary) << bytes;
    return path;
  }
};

TEST_F(TextFileRead, ReturnsTextWhole) {
  const std::string text = "// \xC3\xA9\nvoid main() {}\n";
  const auto read = readTextFile(write("a.frag", text));
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(*read, text);
}

TEST_F(TextFileRead, ABinaryFileIsNamedWithTheKindOfTextExpected) {
  const auto png = write("normalmap.png", "\x89PNG\r\n\x1A\n\0\0\0\x0DIHDR"s);
  const auto asGlsl = readTextFileAs(png, "GLSL text");
  ASSERT_FALSE(asGlsl.ok());
  EXPECT_EQ(asGlsl.error(), png.string() + " is not GLSL text (it holds NUL bytes)");
  const auto plain = readTextFile(png);
  ASSERT_FALSE(plain.ok());
  EXPECT_EQ(plain.error(), png.string() + " is not text (it holds NUL bytes)");
  const auto latin1 = readTextFile(write("latin1.frag", "// caf\xE9\n"));
  ASSERT_FALSE(latin1.ok());
  EXPECT_EQ(latin1.error(), (tmp / "latin1.frag").string() + " is not text (it is not UTF-8 (byte 7))");
}

TEST_F(TextFileRead, MissingFilesAndDirectoriesSaySo) {
  const auto missing = readTextFile(tmp / "none.frag");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), "cannot read " + (tmp / "none.frag").string() + ": no such file");
  const auto dir = readTextFile(tmp.path());
  ASSERT_FALSE(dir.ok());
  EXPECT_EQ(dir.error(), "cannot read " + tmp.path().string() + ": it is a directory");
}

}  // namespace
