// Find and replace on the editor's model (forwards, backwards, wrapping,
// case, whole words, replace one and all as one undo step) and bracket
// matching across lines, with brackets in comments left out.
#include <gtest/gtest.h>

#include "editor/brackets.h"
#include "editor/editor.h"
#include "editor/find_replace.h"

namespace {

using ps::editor::Document;
using ps::editor::Editor;
using ps::editor::FindOptions;
using ps::editor::Pos;
using ps::editor::Range;

TEST(FindReplace, NextAndPreviousWrapRound) {
  const Document doc("color a;\nvec3 Color;\n// color\xc3\xa9 color");
  const FindOptions any;
  EXPECT_EQ(findNext(doc, "color", {0, 1}, any), (Range{{1, 5}, {1, 10}})) << "case does not matter by default";
  EXPECT_EQ(findNext(doc, "color", {2, 3}, any), (Range{{2, 3}, {2, 8}})) << "a match starting at the place";
  EXPECT_EQ(findNext(doc, "color", {2, 4}, any), (Range{{2, 10}, {2, 15}})) << "columns count code points";
  EXPECT_EQ(findNext(doc, "color", {2, 11}, any), (Range{{0, 0}, {0, 5}})) << "wraps to the top";
  EXPECT_EQ(findPrevious(doc, "color", {0, 3}, any), (Range{{2, 10}, {2, 15}})) << "wraps to the bottom";
  EXPECT_EQ(findPrevious(doc, "color", {1, 10}, any), (Range{{1, 5}, {1, 10}}));
  EXPECT_FALSE(findNext(doc, "", {0, 0}, any).has_value());
  EXPECT_FALSE(findNext(doc, "nothing", {0, 0}, any).has_value());
  const Document one("x color y");
  EXPECT_EQ(findNext(one, "color", {0, 5}, any), (Range{{0, 2}, {0, 7}})) << "the only match, after a wrap";
}

TEST(FindReplace, CaseAndWholeWord) {
  const Document doc("Color colors color_x color");
  EXPECT_EQ(findAll(doc, "color", {.caseSensitive = true}).size(), 3u);
  EXPECT_EQ(findAll(doc, "color", {}).size(), 4u);
  const auto whole = findAll(doc, "color", {.caseSensitive = false, .wholeWord = true});
  ASSERT_EQ(whole.size(), 2u);
  EXPECT_EQ(whole[1], (Range{{0, 21}, {0, 26}}));
  EXPECT_TRUE(isMatch(doc, whole[1], "COLOR", {}));
  EXPECT_FALSE(isMatch(doc, whole[1], "COLOR", {.caseSensitive = true}));
}

TEST(FindReplace, ReplaceAllIsOneUndoStep) {
  Editor e;
  e.setText("a = a + aa;\nb = a;");
  const auto found = findAll(e.document(), "a", {.caseSensitive = true, .wholeWord = true});
  ASSERT_EQ(found.size(), 3u);
  e.replaceRanges(found, "alpha");
  EXPECT_EQ(e.text(), "alpha = alpha + aa;\nb = alpha;");
  EXPECT_EQ(e.selection().head, (Pos{0, 5}));
  e.undo();
  EXPECT_EQ(e.text(), "a = a + aa;\nb = a;");
  e.replaceRanges({Range{{1, 4}, {1, 5}}}, "beta");
  EXPECT_EQ(e.text(), "a = a + aa;\nb = beta;");
}

TEST(Brackets, PartnerAcrossLinesSkippingComments) {
  Editor e;
  e.setText("void f() {\n  if (a[1]) { // }\n  }\n  /* { */\n}");
  auto& h = e.highlighter();
  const auto& doc = e.document();
  auto pair = matchBracket(doc, h, {0, 9});
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->partner, (Pos{4, 0})) << "the comment's braces do not count";
  pair = matchBracket(doc, h, {4, 1});
  ASSERT_TRUE(pair.has_value()) << "the bracket just before the cursor";
  EXPECT_EQ(pair->at, (Pos{4, 0}));
  EXPECT_EQ(pair->partner, (Pos{0, 9}));
  pair = matchBracket(doc, h, {1, 7});
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->partner, (Pos{1, 9}));
  pair = matchBracket(doc, h, {1, 11});
  ASSERT_TRUE(pair.has_value());
  EXPECT_EQ(pair->at, (Pos{1, 10}));
  EXPECT_EQ(pair->partner, (Pos{1, 5}));
  EXPECT_FALSE(matchBracket(doc, h, {1, 2}).has_value()) << "no bracket by the cursor";
  EXPECT_FALSE(matchBracket(doc, h, {1, 18}).has_value()) << "a bracket in a comment has no partner";
  e.setText("(((");
  EXPECT_FALSE(matchBracket(e.document(), h, {0, 0}).has_value());
}

}  // namespace
