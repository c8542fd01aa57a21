#pragma once
// The code editor's model: the document with its cursor, every edit a user
// makes through the keyboard, undo and redo, and the highlighter and line
// marks kept in step with each edit. The ImGui view (ui/code_editor) turns
// keys and clicks into these calls and draws what they leave.
#include <string>
#include <string_view>
#include <vector>

#include "editor/document.h"
#include "editor/highlighter.h"
#include "editor/line_markers.h"
#include "editor/motion.h"
#include "editor/undo_history.h"

namespace ps::editor {

class Editor {
 public:
  static constexpr int kIndent = 4;  // spaces per level: Tab, Shift+Tab, auto-indent

  Editor();

  // A new text, with no history to undo into.
  void setText(std::string_view text);
  std::string text() const { return doc_.text(); }
  const Document& document() const { return doc_; }
  // Counts the edits, so a view can tell when what it measured is stale.
  unsigned long revision() const { return revision_; }

  const Selection& selection() const { return sel_; }
  void select(Selection s);
  void setCursor(Pos p, bool extend = false);
  void move(Motion motion, bool extend, int pageLines = 20);
  void selectAll();
  void selectWordAt(Pos p);
  std::string selectedText() const { return doc_.text(sel_.range()); }

  // Typing (editor_typing.cpp). type() replaces the selection with the
  // text; a '}' typed on a line of only spaces takes one level off it.
  void type(std::string_view text);
  void paste(std::string_view text);
  void newline();
  void backspace();
  void deleteForward();
  void deleteSelection();
  void indent();
  void unindent();

  // Replaces each range (in order, not overlapping) by text, as one step.
  void replaceRanges(const std::vector<Range>& ranges, std::string_view text);
  // Takes `wanted` by changing only the lines that differ, as one step that
  // undo takes back; the cursor stays on its line of code.
  void replaceChangedLines(std::string_view wanted);

  bool canUndo() const { return history_.canUndo(); }
  bool canRedo() const { return history_.canRedo(); }
  void undo();
  void redo();

  Highlighter& highlighter() { return highlight_; }
  LineMarkers& markers() { return markers_; }
  const LineMarkers& markers() const { return markers_; }

 private:
  // Every change of the text goes through replaceQuietly; apply() also
  // records it in the open undo step, and returns where the new text ends.
  Edit replaceQuietly(Range r, std::string_view text);
  Pos apply(Range r, std::string_view text);
  void begin(UndoHistory::Kind kind) { history_.open(kind, sel_); }
  void commit(Selection after);
  void insertAtCursor(std::string_view text, UndoHistory::Kind kind);

  Document doc_;
  Selection sel_;
  int wantedColumn_ = -1;  // Up and Down keep to the column they started from
  UndoHistory history_;
  Highlighter highlight_;
  LineMarkers markers_;
  unsigned long revision_ = 0;
};

}  // namespace ps::editor
