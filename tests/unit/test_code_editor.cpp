// The editor widget and the buffer, in step (ui::CodeEditor), under ImGui's
// null backend: a disk change to a clean buffer replaces only the lines that
// differ, as one undoable edit, with the cursor kept on its line; typing
// reaches the buffer through draw(); marks go on the lines named; goTo
// clamps to the text. Typing is fed through the IDE's input queue
// (null_imgui.h), keys and characters in the order they came even when
// they came together; an undo from the toolbar (outside the frame) reaches
// the caller on the next draw.
#include <gtest/gtest.h>

#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cfloat>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "null_imgui.h"
#include "temp_dir.h"
#include "ui/code_editor.h"
#include "watch/editor_buffer.h"

namespace {

namespace fs = std::filesystem;
using ps::live::EditorBuffer;
using ps::ui::CodeEditor;

class CodeEditorTest : public ::testing::Test {
 protected:
  // One frame with the editor filling a window; true when it reported an
  // edit. `first` runs in the frame before the editor draws.
  bool frame(CodeEditor& editor, const std::function<void()>& first = {}) {
    imgui_.newFrame();
    ImGui::SetNextWindowPos(ImVec2(0, 0));
    ImGui::SetNextWindowSize(ImGui::GetIO().DisplaySize);
    ImGui::Begin("test", nullptr, ImGuiWindowFlags_NoSavedSettings);
    if (first) first();
    const bool changed = editor.draw("##code", ImGui::GetContentRegionAvail());
    ImGui::End();
    ImGui::Render();
    return changed;
  }

  // The editor on buffer's text, with the cursor at line:column and the keyboard.
  void openAt(CodeEditor& editor, const EditorBuffer& buffer, int line, int column) {
    editor.follow(buffer);
    editor.goTo(line, column);
    drain(editor);
  }
  // Frames until the input queue is empty; true when any reported an edit.
  bool drain(CodeEditor& editor) {
    bool changed = false;
    for (int i = 0; i < 12; ++i) changed = frame(editor) || changed;
    return changed;
  }

  EditorBuffer bufferWith(const std::string& text) {
    const fs::path file = dir_ / "a.frag";
    std::ofstream(file, std::ios::binary | std::ios::trunc) << text;
    auto b = EditorBuffer::open(file);
    EXPECT_TRUE(b.ok());
    return std::move(*b);
  }

  ps::test::NullImGui imgui_;
  ps::test::TempDir dir_{"ps_code_editor"};
};

TEST_F(CodeEditorTest, TakesTheBufferText) {
  auto buffer = bufferWith("one\ntwo\nthree\n");
  CodeEditor editor;
  editor.follow(buffer);
  frame(editor);
  EXPECT_EQ(editor.text(), "one\ntwo\nthree\n");
  EXPECT_EQ(editor.lineCount(), 4);
}

TEST_F(CodeEditorTest, DiskChangeReplacesOnlyTheChangedLinesAndKeepsTheCursorLine) {
  auto buffer = bufferWith("a\nb\nc\nd\ne\n");
  CodeEditor editor;
  editor.follow(buffer);
  frame(editor);
  editor.goTo(5, 1);  // on "e"
  frame(editor);
  ASSERT_EQ(editor.cursor().line, 5);
  // Two lines inserted after "a", "c" changed.
  ASSERT_EQ(buffer.onDiskChanged("a\nx\ny\nb\nC\nd\ne\n"), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  frame(editor);
  EXPECT_EQ(editor.text(), "a\nx\ny\nb\nC\nd\ne\n");
  EXPECT_EQ(editor.cursor().line, 7) << "the cursor stays on its line (\"e\"), two lines further down";
  // One edit in the history: undo brings the text the editor had back.
  ASSERT_TRUE(editor.canUndo());
  editor.undo();
  EXPECT_EQ(editor.text(), "a\nb\nc\nd\ne\n");
}

TEST_F(CodeEditorTest, DiskChangeThatCutsTheEndOrEverything) {
  auto buffer = bufferWith("keep\ncut one\ncut two");
  CodeEditor editor;
  editor.follow(buffer);
  frame(editor);
  ASSERT_EQ(buffer.onDiskChanged("keep"), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "keep");
  ASSERT_EQ(buffer.onDiskChanged(""), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "");
  ASSERT_EQ(buffer.onDiskChanged("new\nlines\n"), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "new\nlines\n");
  ASSERT_EQ(buffer.onDiskChanged("new\nlines\nat the end\n"), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "new\nlines\nat the end\n");
  ASSERT_EQ(buffer.onDiskChanged("first\nnew\nlines\nat the end\n"), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "first\nnew\nlines\nat the end\n");
}

TEST_F(CodeEditorTest, MultiByteCharactersCountAsOneGlyph) {
  auto buffer = bufferWith("// \xc3\xa9t\xc3\xa9\n// fin");
  CodeEditor editor;
  editor.follow(buffer);
  frame(editor);
  ASSERT_EQ(buffer.onDiskChanged("// \xc3\xa9t\xc3\xa9"), EditorBuffer::DiskChange::Reloaded);
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "// \xc3\xa9t\xc3\xa9");
}

TEST_F(CodeEditorTest, TypingReachesTheCallerAndFollowDoesNotUndoIt) {
  auto buffer = bufferWith("void main() {}\n");
  CodeEditor editor;
  editor.follow(buffer);
  editor.goTo(1, 1);
  frame(editor);  // takes the focus
  frame(editor);
  imgui_.type("// hi ");
  bool changed = false;
  for (int i = 0; i < 3; ++i) changed = frame(editor) || changed;
  ASSERT_TRUE(changed) << "typed text was not reported";
  buffer.setText(editor.text());
  EXPECT_EQ(buffer.text(), "// hi void main() {}\n");
  EXPECT_TRUE(buffer.dirty());
  // No disk revision: follow leaves the typed text alone.
  editor.follow(buffer);
  EXPECT_EQ(editor.text(), "// hi void main() {}\n");
}

TEST_F(CodeEditorTest, GoToClampsToTheText) {
  auto buffer = bufferWith("ab\ncdef\n");
  CodeEditor editor;
  editor.follow(buffer);
  editor.goTo(2, 3);
  frame(editor);
  EXPECT_EQ(editor.cursor().line, 2);
  EXPECT_EQ(editor.cursor().column, 3);
  editor.goTo(99, 99);
  frame(editor);
  EXPECT_EQ(editor.cursor().line, 3);
  EXPECT_EQ(editor.cursor().column, 1);
  editor.goTo(2, 99);
  frame(editor);
  EXPECT_EQ(editor.cursor().column, 5);
}

TEST_F(CodeEditorTest, MarkersOnLinesThatExistAndNotBeyond) {
  auto buffer = bufferWith("a\nb\n");
  CodeEditor editor;
  editor.follow(buffer);
  editor.setMarkers({{2, 1, ps::live::Severity::Error, "bad"},
                     {2, 3, ps::live::Severity::Warning, "also"},
                     {40, 1, ps::live::Severity::Error, "past the end"}});
  // Drawing the marks (and their hover) must not trip an ImGui assert.
  for (int i = 0; i < 3; ++i) frame(editor);
  EXPECT_EQ(editor.text(), "a\nb\n");
}

TEST_F(CodeEditorTest, KeysAutoIndentAndUndo) {
  auto buffer = bufferWith("void main() {\n}\n");
  CodeEditor editor;
  openAt(editor, buffer, 1, 14);
  imgui_.tap(GLFW_KEY_ENTER);
  imgui_.type("x;");
  EXPECT_TRUE(drain(editor));
  EXPECT_EQ(editor.text(), "void main() {\n    x;\n}\n");
  imgui_.tap(GLFW_KEY_Z, true);
  drain(editor);
  EXPECT_EQ(editor.text(), "void main() {\n}\n") << "Ctrl+Z takes the line back";
}

// Characters and then a key that came together: the key must act after the
// characters (the input queue ends a frame before a key pressed after a
// character, and the editor reads a frame's keys first).
TEST_F(CodeEditorTest, CharactersThenABackspaceInOneFrameKeepTheirOrder) {
  auto buffer = bufferWith("end");
  CodeEditor editor;
  openAt(editor, buffer, 1, 1);
  imgui_.type("ab");
  imgui_.tap(GLFW_KEY_BACKSPACE);
  imgui_.type("c");
  drain(editor);
  EXPECT_EQ(editor.text(), "acend");
}

TEST_F(CodeEditorTest, AnUndoOutsideTheFrameIsReportedByTheNextDraw) {
  auto buffer = bufferWith("a");
  CodeEditor editor;
  openAt(editor, buffer, 1, 2);
  imgui_.type("bc");
  ASSERT_TRUE(drain(editor));
  buffer.setText(editor.text());
  ASSERT_TRUE(editor.canUndo());
  editor.undo();  // the toolbar's Undo, between frames
  EXPECT_TRUE(frame(editor)) << "the buffer would keep the undone text";
  EXPECT_EQ(editor.text(), "a");
  EXPECT_FALSE(frame(editor));
}

// Go to line's Enter, in the frame that calls goTo before the editor draws,
// is the field's and not a newline in the code.
TEST_F(CodeEditorTest, TheKeyboardComesTheFrameAfterGoTo) {
  auto buffer = bufferWith("a\nb\nc\n");
  CodeEditor editor;
  editor.follow(buffer);
  drain(editor);  // the editor has not got the keyboard
  imgui_.key(GLFW_KEY_ENTER, true);
  frame(editor, [&] { editor.goTo(2, 1); });
  imgui_.key(GLFW_KEY_ENTER, false);
  drain(editor);
  EXPECT_EQ(editor.text(), "a\nb\nc\n");
  EXPECT_EQ(editor.cursor().line, 2);
}

}  // namespace
