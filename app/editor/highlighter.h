#pragma once
// The tokens of every line, kept up to date as the text changes without
// lexing the whole file per key: an edit marks its lines stale, and the next
// look lexes from the first stale line on, one line after another, until it
// is past the stale lines and a line starts in the state it started in
// before (then every line below is as it was). It lexes no further than the
// lines asked for, so typing "/*" at the top of a long file costs the
// visible lines, not the file.
#include <vector>

#include "editor/document.h"
#include "editor/glsl_tokens.h"

namespace ps::editor {

class Highlighter {
 public:
  // Every line stale: a new text.
  void reset(const Document& doc);
  // Lines [line, line + removed] became [line, line + added].
  void onEdit(int line, int removedNewlines, int addedNewlines);
  // The tokens of line, lexing what is stale up to it first.
  const LineTokens& tokens(const Document& doc, int line);

  // How many lines were lexed since this object was made.
  long linesLexed() const { return linesLexed_; }

 private:
  struct Entry {
    LineTokens lexed;
    LexState start = LexState::Code;
    bool valid = false;
  };
  void update(const Document& doc, int upTo);

  std::vector<Entry> lines_;
  int staleFrom_ = 0;  // lines before this one are known good; none stale at lineCount
  int staleTo_ = -1;   // lines after this one were good as they stand
  long linesLexed_ = 0;
};

}  // namespace ps::editor
