// Places in files: --edit FILE[:LINE[:COL]] (through the real command line)
// and the Go to line box's LINE[:COL].
#include <gtest/gtest.h>

#include <initializer_list>
#include <variant>
#include <vector>

#include "cli/edit_target.h"
#include "cli/options.h"

namespace {

using ps::cli::parseLineColumn;
using ps::cli::parseTextLocation;

TEST(TextLocation, FileAlone) {
  const auto p = parseTextLocation("shaders/phong.frag");
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->file, "shaders/phong.frag");
  EXPECT_EQ(p->line, 0);
  EXPECT_EQ(p->column, 0);
}

TEST(TextLocation, FileLineAndColumn) {
  const auto a = parseTextLocation("shaders/phong.frag:12");
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->file, "shaders/phong.frag");
  EXPECT_EQ(a->line, 12);
  EXPECT_EQ(a->column, 0);
  const auto b = parseTextLocation("shaders/phong.frag:12:7");
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(b->file, "shaders/phong.frag");
  EXPECT_EQ(b->line, 12);
  EXPECT_EQ(b->column, 7);
}

TEST(TextLocation, ColonsInTheNameStayInTheName) {
  const auto a = parseTextLocation("odd:name.frag");
  ASSERT_TRUE(a.ok()) << a.error();
  EXPECT_EQ(a->file, "odd:name.frag");
  EXPECT_EQ(a->line, 0);
  const auto b = parseTextLocation("odd:name.frag:3:4");
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(b->file, "odd:name.frag");
  EXPECT_EQ(b->line, 3);
  EXPECT_EQ(b->column, 4);
  // Three numbers: the last two are the place, the first belongs to the name.
  const auto c = parseTextLocation("build:1:2:3");
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->file, "build:1");
  EXPECT_EQ(c->line, 2);
  EXPECT_EQ(c->column, 3);
}

TEST(TextLocation, BadPlacesSayWhy) {
  const auto none = parseTextLocation(":12");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("no file"), std::string::npos) << none.error();
  const auto zero = parseTextLocation("a.frag:0");
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().find("count from 1"), std::string::npos) << zero.error();
  EXPECT_FALSE(parseTextLocation("a.frag:3:0").ok());
  EXPECT_FALSE(parseTextLocation("").ok());
}

TEST(LineColumn, LineOrLineAndColumn) {
  const auto a = parseLineColumn("42");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->line, 42);
  EXPECT_EQ(a->column, 0);
  const auto b = parseLineColumn(" 7 : 3 ");
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->line, 7);
  EXPECT_EQ(b->column, 3);
}

TEST(LineColumn, AnythingElseIsNothing) {
  for (const char* bad : {"", "x", "0", "-3", "3:", "3:x", "3:0", "1e3", "99999999999", "4:5:6"})
    EXPECT_FALSE(parseLineColumn(bad).has_value()) << bad;
}

ps::cli::ParseOutcome parse(std::initializer_list<const char*> args) {
  std::vector<const char*> argv{"ProgrammableShading"};
  argv.insert(argv.end(), args.begin(), args.end());
  return ps::cli::parseCommandLine(int(argv.size()), argv.data());
}

TEST(CliEdit, RepeatableAndInOrder) {
  const auto outcome = parse({"--edit", "shaders/phong.frag:12:3", "a.vert", "b.frag", "--edit", "b.frag"});
  ASSERT_TRUE(outcome.command.has_value()) << outcome.error;
  const auto& w = std::get<ps::cli::WindowOptions>(*outcome.command);
  ASSERT_EQ(w.edits.size(), 2u);
  EXPECT_EQ(w.edits[0].file, "shaders/phong.frag");
  EXPECT_EQ(w.edits[0].line, 12);
  EXPECT_EQ(w.edits[0].column, 3);
  EXPECT_EQ(w.edits[1].file, "b.frag");
  EXPECT_EQ(w.edits[1].line, 0);
  EXPECT_EQ(w.files.vertex, "a.vert") << "--edit takes one value, not the positionals after it";
  EXPECT_EQ(w.files.fragment, "b.frag");
}

TEST(CliEdit, ABadPlaceIsAUsageError) {
  const auto outcome = parse({"--edit", "a.frag:0"});
  EXPECT_FALSE(outcome.command.has_value());
  EXPECT_EQ(outcome.exitCode, 2);
  EXPECT_NE(outcome.error.find("count from 1"), std::string::npos) << outcome.error;
}

}  // namespace
