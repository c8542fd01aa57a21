// The editor's model (editor::Document, editor::Editor): lines and UTF-8
// columns, replacing ranges, typing with auto-indent, the indent keys,
// deletion, cursor movement by character, word and line, and selection.
#include <gtest/gtest.h>

#include "editor/document.h"
#include "editor/editor.h"

namespace {

using ps::editor::Document;
using ps::editor::Editor;
using ps::editor::Motion;
using ps::editor::Pos;
using ps::editor::Range;
using ps::editor::Selection;

TEST(EditorDocument, LinesRoundTripAndColumnsCountCodePoints) {
  const Document doc("a\n\xc3\xa9t\xc3\xa9\n\nend");
  EXPECT_EQ(doc.lineCount(), 4);
  EXPECT_EQ(doc.lineLength(1), 3) << "two-byte characters are one column each";
  EXPECT_EQ(doc.text(), "a\n\xc3\xa9t\xc3\xa9\n\nend");
  EXPECT_EQ(doc.text(Range{{1, 1}, {1, 3}}), "t\xc3\xa9");
  EXPECT_EQ(doc.text(Range{{0, 1}, {3, 1}}), "\n\xc3\xa9t\xc3\xa9\n\ne");
  EXPECT_EQ(doc.clamp({1, 99}), (Pos{1, 3}));
  EXPECT_EQ(doc.clamp({99, 0}), (Pos{3, 3}));
  EXPECT_EQ(Document("").lineCount(), 1);
  EXPECT_EQ(Document("x\n").lineCount(), 2);
}

TEST(EditorDocument, ReplaceAcrossLinesReportsTheEdit) {
  Document doc("one\ntwo\nthree");
  const auto edit = doc.replace({{0, 2}, {2, 2}}, "X\nY");
  EXPECT_EQ(doc.text(), "onX\nYree");
  EXPECT_EQ(edit.at, (Pos{0, 2}));
  EXPECT_EQ(edit.removed, "e\ntwo\nth");
  EXPECT_EQ(edit.inserted, "X\nY");
  EXPECT_EQ(ps::editor::endAfter({0, 2}, "X\nYZ"), (Pos{1, 2}));
}

TEST(EditorTyping, TypedTextReplacesTheSelection) {
  Editor e;
  e.setText("hello world");
  e.select({{0, 0}, {0, 5}});
  e.type("bye");
  EXPECT_EQ(e.text(), "bye world");
  EXPECT_EQ(e.selection().head, (Pos{0, 3}));
  EXPECT_TRUE(e.selection().empty());
}

TEST(EditorTyping, NewlineCopiesTheIndentAndAddsALevelAfterABrace) {
  Editor e;
  e.setText("  int a;");
  e.setCursor({0, 8});
  e.newline();
  EXPECT_EQ(e.text(), "  int a;\n  ");
  e.type("if (a) {");
  e.newline();
  EXPECT_EQ(e.text(), "  int a;\n  if (a) {\n      ");
  EXPECT_EQ(e.selection().head, (Pos{2, 6}));
  e.type("}");
  EXPECT_EQ(e.text(), "  int a;\n  if (a) {\n  }") << "a typed '}' lines up with its block";
  e.type("}");
  EXPECT_EQ(e.text(), "  int a;\n  if (a) {\n  }}") << "only on a line of spaces";
}

TEST(EditorTyping, TabAndShiftTab) {
  Editor e;
  e.setText("a\nb\nc");
  e.setCursor({0, 0});
  e.indent();
  EXPECT_EQ(e.text(), "    a\nb\nc") << "Tab puts four spaces";
  e.select({{0, 2}, {2, 0}});
  e.indent();
  EXPECT_EQ(e.text(), "        a\n    b\nc") << "a selection's lines go in; the line it ends at column 0 does not";
  EXPECT_EQ(e.selection().anchor, (Pos{0, 6}));
  e.select({{0, 0}, {1, 1}});
  e.unindent();
  EXPECT_EQ(e.text(), "    a\nb\nc");
  e.unindent();
  EXPECT_EQ(e.text(), "a\nb\nc");
  e.unindent();
  EXPECT_EQ(e.text(), "a\nb\nc") << "nothing left to take off";
}

TEST(EditorTyping, BackspaceAndDelete) {
  Editor e;
  e.setText("ab\n        c");
  e.setCursor({1, 8});
  e.backspace();
  EXPECT_EQ(e.text(), "ab\n    c") << "in the indentation, back one level";
  e.setCursor({1, 0});
  e.backspace();
  EXPECT_EQ(e.text(), "ab    c") << "at a line's start, joins it to the line above";
  e.setCursor({0, 0});
  e.deleteForward();
  EXPECT_EQ(e.text(), "b    c");
  e.setCursor({0, 6});
  e.deleteForward();
  EXPECT_EQ(e.text(), "b    c") << "nothing after the end";
  e.selectAll();
  e.backspace();
  EXPECT_EQ(e.text(), "");
}

TEST(EditorMotion, CharactersWordsAndLines) {
  Editor e;
  e.setText("  vec3 colour = a.rgb;\nx");
  e.setCursor({0, 0});
  e.move(Motion::WordRight, false);
  EXPECT_EQ(e.selection().head, (Pos{0, 2}));
  e.move(Motion::WordRight, false);
  EXPECT_EQ(e.selection().head, (Pos{0, 7}));
  e.move(Motion::WordRight, true);
  EXPECT_EQ(e.selectedText(), "colour ");
  e.move(Motion::WordLeft, false);
  EXPECT_EQ(e.selection().head, (Pos{0, 7}));
  e.move(Motion::LineEnd, false);
  e.move(Motion::WordRight, false);
  EXPECT_EQ(e.selection().head, (Pos{1, 0})) << "the line break is one stop";
  e.move(Motion::Left, false);
  EXPECT_EQ(e.selection().head, (Pos{0, 22}));
  e.move(Motion::LineStart, false);
  EXPECT_EQ(e.selection().head, (Pos{0, 2})) << "Home goes to the code first";
  e.move(Motion::LineStart, false);
  EXPECT_EQ(e.selection().head, (Pos{0, 0}));
  e.move(Motion::DocumentEnd, true);
  EXPECT_EQ(e.selection(), (Selection{{0, 0}, {1, 1}}));
}

TEST(EditorMotion, UpAndDownKeepTheColumnTheyStartedFrom) {
  Editor e;
  e.setText("long line here\nab\nanother long line");
  e.setCursor({0, 10});
  e.move(Motion::Down, false);
  EXPECT_EQ(e.selection().head, (Pos{1, 2}));
  e.move(Motion::Down, false);
  EXPECT_EQ(e.selection().head, (Pos{2, 10}));
  e.move(Motion::Down, false);
  EXPECT_EQ(e.selection().head, (Pos{2, 17})) << "Down on the last line goes to its end";
  e.move(Motion::PageUp, false, 10);
  EXPECT_EQ(e.selection().head, (Pos{0, 10})) << "and back to the column it started from";
}

TEST(EditorMotion, DoubleClickSelectsTheWord) {
  Editor e;
  e.setText("float g_value2 = 1.0;");
  e.selectWordAt({0, 9});
  EXPECT_EQ(e.selectedText(), "g_value2");
  e.selectWordAt({0, 15});
  EXPECT_EQ(e.selectedText(), "=");
  e.selectAll();
  EXPECT_EQ(e.selectedText(), "float g_value2 = 1.0;");
}

}  // namespace
