// Editor's typing: characters, newlines with auto-indent, deletion, and the
// indent keys. Each call is one step in the undo history (typed characters
// join the one before, see undo_history.h).
#include <algorithm>
#include <string>

#include "editor/editor.h"
#include "editor/utf8.h"

namespace ps::editor {

namespace {

using Kind = UndoHistory::Kind;

// The lines a multi-line selection covers: a selection ending at column 0
// leaves that line out.
std::pair<int, int> coveredLines(const Selection& s) {
  const Pos a = s.start(), b = s.end();
  return {a.line, b.line > a.line && b.column == 0 ? b.line - 1 : b.line};
}

// The last byte before `column` that is not a space, or '\0'.
char lastCodeBefore(const std::string& line, int column) {
  const std::size_t end = byteOf(line, column);
  const std::size_t at = line.find_last_not_of(" \t", end == 0 ? std::string::npos : end - 1);
  return at == std::string::npos || end == 0 ? '\0' : line[at];
}

Selection shifted(Selection s, int first, int last, int delta) {
  for (Pos* p : {&s.anchor, &s.head}) {
    if (p->line >= first && p->line <= last) p->column = std::max(0, p->column + delta);
  }
  return s;
}

}  // namespace

void Editor::insertAtCursor(std::string_view text, Kind kind) {
  begin(kind);
  const Pos end = apply(sel_.range(), text);
  commit(caretAt(end));
}

void Editor::type(std::string_view text) {
  const Pos at = sel_.head;
  const bool onlySpaceBefore = sel_.empty() && indentColumn(doc_, at.line) >= at.column;
  if (text != "}" || !onlySpaceBefore || at.column == 0) {
    insertAtCursor(text, Kind::Typing);
    return;
  }
  // A closing brace lines up with the line that opened its block.
  begin(Kind::Typing);
  const int indent = std::max(0, at.column - kIndent);
  apply({{at.line, 0}, at}, std::string(std::size_t(indent), ' '));
  const Pos end = apply(Range{{at.line, indent}, {at.line, indent}}, text);
  commit(caretAt(end));
}

void Editor::paste(std::string_view text) {
  std::string clean(text);
  std::erase(clean, '\r');
  insertAtCursor(clean, Kind::Other);
  history_.seal();
}

void Editor::newline() {
  const Pos at = sel_.start();
  const std::string& line = doc_.line(at.line);
  const int indent = std::min(indentColumn(doc_, at.line), at.column);
  std::string text = "\n" + line.substr(0, byteOf(line, indent));
  if (lastCodeBefore(line, at.column) == '{') text += std::string(std::size_t(kIndent), ' ');
  history_.seal();  // each line typed is a step of its own
  insertAtCursor(text, Kind::Typing);
}

void Editor::backspace() {
  if (!sel_.empty()) return deleteSelection();
  const Pos at = sel_.head;
  if (at == Pos{0, 0}) return;
  Pos from = moved(doc_, at, Motion::Left, {});
  // In the indentation, back to the previous level.
  if (at.column > 0 && indentColumn(doc_, at.line) >= at.column && doc_.line(at.line)[0] == ' ')
    from.column = std::max(0, (at.column - 1) / kIndent * kIndent);
  begin(Kind::Typing);
  apply({from, at}, "");
  commit(caretAt(from));
}

void Editor::deleteForward() {
  if (!sel_.empty()) return deleteSelection();
  const Pos at = sel_.head, to = moved(doc_, at, Motion::Right, {});
  if (to == at) return;
  begin(Kind::Other);
  apply({at, to}, "");
  commit(caretAt(at));
}

void Editor::deleteSelection() {
  if (sel_.empty()) return;
  begin(Kind::Other);
  const Pos start = sel_.start();
  apply(sel_.range(), "");
  commit(caretAt(start));
}

void Editor::indent() {
  if (sel_.start().line == sel_.end().line) return insertAtCursor(std::string(std::size_t(kIndent), ' '), Kind::Typing);
  const auto [first, last] = coveredLines(sel_);
  begin(Kind::Other);
  for (int l = first; l <= last; ++l) {
    if (!doc_.line(l).empty()) apply({{l, 0}, {l, 0}}, std::string(std::size_t(kIndent), ' '));
  }
  commit(shifted(sel_, first, last, kIndent));
}

void Editor::unindent() {
  const auto [first, last] = coveredLines(sel_);
  Selection after = sel_;
  begin(Kind::Other);
  for (int l = first; l <= last; ++l) {
    const int indent = indentColumn(doc_, l);
    const int cut = std::min(indent, doc_.line(l).starts_with('\t') ? 1 : kIndent);
    if (cut == 0) continue;
    apply({{l, 0}, {l, cut}}, "");
    after = shifted(after, l, l, -cut);
  }
  commit(after);
}

}  // namespace ps::editor
