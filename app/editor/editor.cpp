#include "editor/editor.h"

#include <algorithm>
#include <cassert>

#include "editor/line_diff.h"

namespace ps::editor {

Editor::Editor() { highlight_.reset(doc_); }

void Editor::setText(std::string_view text) {
  doc_.setText(text);
  highlight_.reset(doc_);
  history_.clear();
  sel_ = caretAt(doc_.clamp(sel_.head));
  ++revision_;
}

void Editor::select(Selection s) {
  sel_ = {doc_.clamp(s.anchor), doc_.clamp(s.head)};
  wantedColumn_ = -1;
  history_.seal();
}

void Editor::setCursor(Pos p, bool extend) { select({extend ? sel_.anchor : p, p}); }

void Editor::move(Motion motion, bool extend, int pageLines) {
  const bool vertical = motion == Motion::Up || motion == Motion::Down || motion == Motion::PageUp ||
                        motion == Motion::PageDown;
  Pos from = sel_.head;
  // Left or Right on a selection, without Shift, goes to its edge.
  if (!extend && !sel_.empty() && (motion == Motion::Left || motion == Motion::Right)) {
    setCursor(motion == Motion::Left ? sel_.start() : sel_.end());
    return;
  }
  const int wanted = vertical ? (wantedColumn_ >= 0 ? wantedColumn_ : from.column) : -1;
  const Pos to = moved(doc_, from, motion, {pageLines, wanted});
  setCursor(to, extend);
  if (vertical) wantedColumn_ = wanted;
}

void Editor::selectAll() { select({{0, 0}, doc_.end()}); }

void Editor::selectWordAt(Pos p) {
  const Range r = wordAt(doc_, p);
  select({r.start, r.end});
}

Edit Editor::replaceQuietly(Range r, std::string_view text) {
  Edit edit = doc_.replace(r, text);
  highlight_.onEdit(edit.at.line, newlines(edit.removed), newlines(edit.inserted));
  markers_.onEdit(edit);
  ++revision_;
  return edit;
}

Pos Editor::apply(Range r, std::string_view text) {
  Edit edit = replaceQuietly(r, text);
  const Pos end = endAfter(edit.at, edit.inserted);
  history_.push(std::move(edit));
  return end;
}

void Editor::commit(Selection after) {
  sel_ = after;
  wantedColumn_ = -1;
  history_.close(after);
}

void Editor::replaceRanges(const std::vector<Range>& ranges, std::string_view text) {
  if (ranges.empty()) return;
  assert(std::is_sorted(ranges.begin(), ranges.end(), [](const Range& a, const Range& b) { return a.end <= b.start; }));
  begin(UndoHistory::Kind::Other);
  // From the last one back, so the places of those before stay true.
  for (auto it = ranges.rbegin(); it != ranges.rend(); ++it) apply(*it, text);
  commit(caretAt(endAfter(ranges.front().start, text)));
}

// The lines that differ, found from either end, go in as one replacement:
// the lines around it keep their marks and tokens, and a cursor below it
// moves with its line.
void Editor::replaceChangedLines(std::string_view wanted) {
  const std::string now = doc_.text();
  if (now == wanted) return;
  const auto oldLines = splitLines(now), newLines = splitLines(wanted);
  const int nOld = int(oldLines.size()), nNew = int(newLines.size());
  int prefix = 0;
  while (prefix < std::min(nOld, nNew) && oldLines[std::size_t(prefix)] == newLines[std::size_t(prefix)]) ++prefix;
  int suffix = 0;
  while (suffix < std::min(nOld, nNew) - prefix &&
         oldLines[std::size_t(nOld - 1 - suffix)] == newLines[std::size_t(nNew - 1 - suffix)])
    ++suffix;
  // Whole lines [prefix, nOld - suffix) become [prefix, nNew - suffix); at
  // the text's end the newline before them goes or comes with them.
  std::string replacement;
  for (int i = prefix; i < nNew - suffix; ++i) replacement += std::string(newLines[std::size_t(i)]) + "\n";
  Range r{{prefix, 0}, {nOld - suffix, 0}};
  if (suffix == 0) {
    r.end = doc_.end();
    if (!replacement.empty()) replacement.pop_back();
    if (prefix == nNew) r.start = {prefix - 1, doc_.lineLength(prefix - 1)};
    if (prefix == nOld) replacement = "\n" + replacement;  // lines added after the last one
  }
  Pos cursor = sel_.head;
  if (cursor.line >= nOld - suffix) cursor.line += nNew - nOld;
  begin(UndoHistory::Kind::Other);
  apply(r, replacement);
  commit(caretAt(doc_.clamp({std::min(cursor.line, nNew - 1), cursor.column})));
  history_.seal();
}

void Editor::undo() {
  const UndoStep* step = history_.undo();
  if (step == nullptr) return;
  for (auto it = step->edits.rbegin(); it != step->edits.rend(); ++it)
    replaceQuietly({it->at, endAfter(it->at, it->inserted)}, it->removed);
  sel_ = step->before;
}

void Editor::redo() {
  const UndoStep* step = history_.redo();
  if (step == nullptr) return;
  for (const Edit& e : step->edits) replaceQuietly({e.at, endAfter(e.at, e.removed)}, e.inserted);
  sel_ = step->after;
}

}  // namespace ps::editor
