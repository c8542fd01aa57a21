// The build's marks on the editor's lines: one mark a line with both
// messages and the worse severity, none past the text, and marks that move
// with their code as lines come and go above them.
#include <gtest/gtest.h>

#include "editor/editor.h"

namespace {

using ps::editor::Editor;
using ps::editor::Marker;
using ps::editor::Severity;

TEST(LineMarkers, OneMarkALineAndNonePastTheText) {
  Editor e;
  e.setText("a\nb\nc");
  e.markers().set({{1, 0, Severity::Warning, "w"}, {1, 2, Severity::Error, "e"}, {9, 0, Severity::Error, "far"}},
                  e.document().lineCount());
  ASSERT_EQ(e.markers().all().size(), 1u);
  const Marker* m = e.markers().on(1);
  ASSERT_NE(m, nullptr);
  EXPECT_EQ(m->severity, Severity::Error);
  EXPECT_EQ(m->message, "w\ne");
  EXPECT_EQ(e.markers().on(0), nullptr);
}

TEST(LineMarkers, MarksMoveWithTheirLines) {
  Editor e;
  e.setText("zero\none\ntwo\nthree");
  e.markers().set({{2, 0, Severity::Error, "two"}, {0, 0, Severity::Note, "zero"}}, 4);
  e.setCursor({1, 3});
  e.newline();
  e.type("new");
  EXPECT_NE(e.markers().on(3), nullptr) << "a line added above";
  e.setCursor({3, 0});
  e.newline();
  EXPECT_EQ(e.markers().on(3), nullptr);
  EXPECT_NE(e.markers().on(4), nullptr) << "a newline at its start takes the mark down with the code";
  e.select({{1, 0}, {3, 0}});
  e.deleteSelection();
  EXPECT_NE(e.markers().on(2), nullptr) << "lines removed above";
  EXPECT_NE(e.markers().on(0), nullptr) << "a mark above the edits stays";
  e.undo();
  EXPECT_NE(e.markers().on(4), nullptr) << "undo moves it back";
  e.select({{3, 2}, {4, 2}});
  e.deleteSelection();
  EXPECT_NE(e.markers().on(3), nullptr) << "its line joined to the one above";
}

}  // namespace
