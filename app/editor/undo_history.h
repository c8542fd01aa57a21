#pragma once
// Multi-level undo and redo. A step is the edits of one user action with the
// cursor before and after it. Characters typed one after another, each where
// the last one ended, join one step, so Ctrl+Z takes back a typed run and
// not a letter; anything else (a paste, a newline, a move of the cursor, the
// disk's text arriving) starts a step of its own.
#include <vector>

#include "editor/document.h"

namespace ps::editor {

struct UndoStep {
  std::vector<Edit> edits;
  Selection before;
  Selection after;
};

class UndoHistory {
 public:
  enum class Kind { Typing, Other };

  // Starts a step, or goes on with the last one when both are typing and
  // the cursor is where that one left it.
  void open(Kind kind, Selection before);
  void push(Edit edit);
  void close(Selection after);
  // The next step starts afresh, whatever it is.
  void seal() { joinable_ = false; }

  bool canUndo() const { return done_ > 0; }
  bool canRedo() const { return done_ < steps_.size(); }
  // The step to take back (its edits in reverse) or to do again; the caller
  // applies it. Null when there is none.
  const UndoStep* undo();
  const UndoStep* redo();
  void clear();

 private:
  std::vector<UndoStep> steps_;
  std::size_t done_ = 0;  // steps_[0, done_) are in the text
  bool joinable_ = false;
  bool isOpen_ = false;
};

}  // namespace ps::editor
