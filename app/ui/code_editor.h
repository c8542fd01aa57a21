#pragma once
// The code editor of one tab: our editor model (app/editor: text, cursor,
// undo, GLSL highlighting, find, marks) drawn and driven through ImGui, and
// kept in step with the tab's EditorBuffer. The widget holds the text while the user types; the
// buffer holds what the disk has. Each frame the panel hands the widget's
// edits to the buffer (draw returns true), and the buffer's disk revisions
// to the widget (follow), so neither side ever writes its old copy back over
// the other's.
#include <memory>
#include <string>
#include <vector>

#include <imgui.h>

#include "shader/diagnostics.h"
#include "watch/editor_buffer.h"

namespace ps::ui {

// One compiler message on one line of this file.
struct LineMarker {
  int line = 0;    // 1-based
  int column = 0;  // 1-based, 0 when unknown
  live::Severity severity = live::Severity::Error;
  std::string message;
  bool operator==(const LineMarker&) const = default;
};

// 1-based line and column of the text cursor.
struct TextPlace {
  int line = 1;
  int column = 1;
};

class CodeEditor {
 public:
  CodeEditor();
  ~CodeEditor();
  CodeEditor(CodeEditor&&) noexcept;
  CodeEditor& operator=(CodeEditor&&) noexcept;

  // Takes the buffer's text when the buffer took the disk's since the last
  // call. The change goes in as one edit (Ctrl+Z brings the old text back),
  // and the cursor and the scroll position stay where the text allows.
  void follow(const live::EditorBuffer& buffer);
  // Draws the editor filling `size` in `font` (null: the current one); true
  // when the user changed the text.
  bool draw(const char* id, ImVec2 size, ImFont* font = nullptr);
  std::string text() const;

  // Marks each message's line: a coloured line number and band with the
  // message on hover, a dot in the gutter, and the message after the code.
  // The marks move with the text as lines are added or removed above them.
  void setMarkers(const std::vector<LineMarker>& markers);
  // Moves the cursor to line:column (1-based, clamped to the text), scrolls
  // it into view and gives the editor the keyboard on its next draw.
  void goTo(int line, int column);
  TextPlace cursor() const;
  int lineCount() const;

  bool canUndo() const;
  bool canRedo() const;
  void undo();
  void redo();
  void openFind();

 private:
  // Behind a pointer: the model and the view's state stay out of this
  // header, and a tab moves its editor without copying them.
  struct State;
  std::unique_ptr<State> s_;
};

}  // namespace ps::ui
