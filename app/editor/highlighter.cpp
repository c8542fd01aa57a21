#include "editor/highlighter.h"

#include <algorithm>
#include <cassert>

namespace ps::editor {

void Highlighter::reset(const Document& doc) {
  lines_.assign(std::size_t(doc.lineCount()), Entry{});
  staleFrom_ = 0;
  staleTo_ = doc.lineCount() - 1;
}

void Highlighter::onEdit(int line, int removedNewlines, int addedNewlines) {
  assert(line >= 0 && line + removedNewlines < int(lines_.size()));
  const bool clean = staleFrom_ >= int(lines_.size());
  const auto at = lines_.begin() + line + 1;
  lines_.erase(at, at + removedNewlines);
  lines_.insert(lines_.begin() + line + 1, std::size_t(addedNewlines), Entry{});
  lines_[std::size_t(line)].valid = false;
  if (clean) {
    staleFrom_ = line;
    staleTo_ = line + addedNewlines;
    return;
  }
  if (staleTo_ > line + removedNewlines) staleTo_ += addedNewlines - removedNewlines;
  else staleTo_ = std::min(staleTo_, line);  // a stale line inside the edit went with it
  staleFrom_ = std::min(staleFrom_, line);
  staleTo_ = std::max(staleTo_, line + addedNewlines);
}

void Highlighter::update(const Document& doc, int upTo) {
  assert(int(lines_.size()) == doc.lineCount());
  int i = staleFrom_;
  for (; i <= upTo && i < doc.lineCount(); ++i) {
    const LexState start = i == 0 ? LexState::Code : lines_[std::size_t(i - 1)].lexed.end;
    Entry& e = lines_[std::size_t(i)];
    if (e.valid && e.start == start) {
      if (i > staleTo_) break;  // unchanged, and so is everything below
      continue;
    }
    e.lexed = tokenizeLine(doc.line(i), start);
    e.start = start;
    e.valid = true;
    ++linesLexed_;
  }
  if (i > upTo && i < doc.lineCount()) {
    // Stopped at the lines asked for: the next look starts here, and must
    // at least compare this line's start state with its stored one.
    staleFrom_ = i;
    staleTo_ = std::max(staleTo_, i);
    return;
  }
  staleFrom_ = doc.lineCount();
  staleTo_ = -1;
}

const LineTokens& Highlighter::tokens(const Document& doc, int line) {
  assert(line >= 0 && line < doc.lineCount());
  if (line >= staleFrom_) update(doc, line);
  return lines_[std::size_t(line)].lexed;
}

}  // namespace ps::editor
