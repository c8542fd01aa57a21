#pragma once
// A place in a document: a line and a column, both from 0. Columns count
// code points, not bytes, so a cursor never lands inside a UTF-8 character.
#include <compare>

namespace ps::editor {

struct Pos {
  int line = 0;
  int column = 0;
  auto operator<=>(const Pos&) const = default;
};

// A stretch of text from start up to (not including) end.
struct Range {
  Pos start;
  Pos end;
  bool empty() const { return start == end; }
  bool operator==(const Range&) const = default;
};

// The cursor: the head moves, the anchor stays where the selection began.
// An empty selection (head == anchor) is a plain caret.
struct Selection {
  Pos anchor;
  Pos head;
  bool empty() const { return anchor == head; }
  Pos start() const { return head < anchor ? head : anchor; }
  Pos end() const { return head < anchor ? anchor : head; }
  Range range() const { return {start(), end()}; }
  bool operator==(const Selection&) const = default;
};

inline Selection caretAt(Pos p) { return {p, p}; }

}  // namespace ps::editor
