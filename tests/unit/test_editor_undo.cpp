// Undo and redo in the editor's model: a run of typed characters is one
// step, a newline or a cursor move starts another, redo goes when a new
// edit comes, and the disk's text arriving (replaceChangedLines) is one
// step that keeps the cursor on its line of code.
#include <gtest/gtest.h>

#include "editor/editor.h"

namespace {

using ps::editor::Editor;
using ps::editor::Pos;

void typeEach(Editor& e, const std::string& text) {
  for (char c : text) e.type(std::string(1, c));
}

TEST(EditorUndo, TypedCharactersAreOneStep) {
  Editor e;
  e.setText("x");
  e.setCursor({0, 1});
  typeEach(e, " = 1;");
  e.backspace();
  ASSERT_TRUE(e.canUndo());
  e.undo();
  EXPECT_EQ(e.text(), "x");
  EXPECT_EQ(e.selection().head, (Pos{0, 1}));
  EXPECT_FALSE(e.canUndo()) << "setText leaves no history";
  e.redo();
  EXPECT_EQ(e.text(), "x = 1");
  EXPECT_FALSE(e.canRedo());
}

TEST(EditorUndo, NewlinesAndMovesStartNewSteps) {
  Editor e;
  typeEach(e, "ab");
  e.newline();
  typeEach(e, "cd");
  e.setCursor({0, 0});
  typeEach(e, "X");
  EXPECT_EQ(e.text(), "Xab\ncd");
  e.undo();
  EXPECT_EQ(e.text(), "ab\ncd");
  e.undo();
  EXPECT_EQ(e.text(), "ab");
  e.undo();
  EXPECT_EQ(e.text(), "");
  EXPECT_FALSE(e.canUndo());
}

TEST(EditorUndo, ANewEditDropsTheRedo) {
  Editor e;
  typeEach(e, "one");
  e.undo();
  ASSERT_TRUE(e.canRedo());
  typeEach(e, "two");
  EXPECT_FALSE(e.canRedo());
  e.undo();
  EXPECT_EQ(e.text(), "");
}

TEST(EditorUndo, PasteAndDeleteAreStepsOfTheirOwn) {
  Editor e;
  typeEach(e, "ab");
  e.paste("c\r\nd");
  EXPECT_EQ(e.text(), "abc\nd") << "carriage returns go";
  typeEach(e, "e");
  e.undo();
  EXPECT_EQ(e.text(), "abc\nd");
  e.undo();
  EXPECT_EQ(e.text(), "ab");
  e.selectAll();
  e.deleteSelection();
  e.undo();
  EXPECT_EQ(e.text(), "ab");
  EXPECT_EQ(e.selection().end(), (Pos{0, 2}));
}

TEST(EditorUndo, TheDisksTextIsOneStepAndTheCursorKeepsItsLine) {
  Editor e;
  e.setText("a\nb\nc\nd\ne\n");
  e.setCursor({4, 1});
  e.replaceChangedLines("a\nx\ny\nb\nC\nd\ne\n");
  EXPECT_EQ(e.text(), "a\nx\ny\nb\nC\nd\ne\n");
  EXPECT_EQ(e.selection().head, (Pos{6, 1})) << "still on \"e\"";
  e.undo();
  EXPECT_EQ(e.text(), "a\nb\nc\nd\ne\n");
  EXPECT_FALSE(e.canUndo());
}

TEST(EditorUndo, TheDisksTextAtEitherEnd) {
  Editor e;
  e.setText("keep\ncut one\ncut two");
  for (const char* wanted : {"keep", "", "new\nlines\n", "new\nlines\nat the end\n", "first\nnew\nlines\nat the end\n",
                             "first\nnew\nlines\nat the end\nand more", "first", "first\nsecond"}) {
    e.replaceChangedLines(wanted);
    EXPECT_EQ(e.text(), wanted);
  }
  for (int i = 0; i < 8; ++i) e.undo();
  EXPECT_EQ(e.text(), "keep\ncut one\ncut two");
}

}  // namespace
