#pragma once
// The text as lines (without their newlines), and the one way it changes:
// a range replaced by new text. Every edit, undo and redo goes through
// replace(), and what it returns (an Edit) is what the undo history keeps
// and what the highlighter and the line marks hear about.
#include <string>
#include <string_view>
#include <vector>

#include "editor/position.h"

namespace ps::editor {

// One replacement: `removed` stood at `at`, `inserted` stands there now.
struct Edit {
  Pos at;
  std::string removed;
  std::string inserted;
};

// The newlines in text.
int newlines(std::string_view text);
// Where text inserted at `at` ends.
Pos endAfter(Pos at, std::string_view text);

class Document {
 public:
  Document() : lines_(1) {}
  explicit Document(std::string_view text) { setText(text); }

  void setText(std::string_view text);
  std::string text() const;
  std::string text(Range r) const;

  int lineCount() const { return int(lines_.size()); }
  const std::string& line(int i) const;
  // The line's length in code points.
  int lineLength(int i) const;
  Pos end() const;
  // The nearest place that exists.
  Pos clamp(Pos p) const;

  // Replaces r (clamped) by text; what changed.
  Edit replace(Range r, std::string_view text);

 private:
  std::vector<std::string> lines_;
};

}  // namespace ps::editor
