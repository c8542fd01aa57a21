#include "editor/undo_history.h"

#include <cassert>

namespace ps::editor {

void UndoHistory::open(Kind kind, Selection before) {
  assert(!isOpen_);
  isOpen_ = true;
  const bool join = kind == Kind::Typing && joinable_ && done_ == steps_.size() && done_ > 0 &&
                    steps_.back().after == before;
  if (!join) {
    steps_.resize(done_);  // a new edit drops what could have been redone
    steps_.push_back({{}, before, before});
    done_ = steps_.size();
  }
  joinable_ = kind == Kind::Typing;
}

void UndoHistory::push(Edit edit) {
  assert(isOpen_);
  steps_.back().edits.push_back(std::move(edit));
}

void UndoHistory::close(Selection after) {
  assert(isOpen_);
  isOpen_ = false;
  steps_.back().after = after;
  if (steps_.back().edits.empty()) {  // nothing changed: no step to undo
    steps_.pop_back();
    done_ = steps_.size();
    joinable_ = false;
  }
}

const UndoStep* UndoHistory::undo() {
  assert(!isOpen_);
  joinable_ = false;
  if (!canUndo()) return nullptr;
  return &steps_[--done_];
}

const UndoStep* UndoHistory::redo() {
  assert(!isOpen_);
  joinable_ = false;
  if (!canRedo()) return nullptr;
  return &steps_[done_++];
}

void UndoHistory::clear() {
  steps_.clear();
  done_ = 0;
  joinable_ = false;
}

}  // namespace ps::editor
