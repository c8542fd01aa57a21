#include "editor/motion.h"

#include <algorithm>

#include "editor/utf8.h"

namespace ps::editor {

namespace {

// 0: space, 1: word, 2: anything else.
int classAt(const Document& doc, Pos p) {
  const char c = byteAtColumn(doc.line(p.line), p.column);
  if (c == ' ' || c == '\t') return 0;
  return isWordByte(c) ? 1 : 2;
}

Pos wordLeft(const Document& doc, Pos p) {
  if (p.column == 0) return p.line > 0 ? Pos{p.line - 1, doc.lineLength(p.line - 1)} : p;
  while (p.column > 0 && classAt(doc, {p.line, p.column - 1}) == 0) --p.column;
  if (p.column == 0) return p;
  const int cls = classAt(doc, {p.line, p.column - 1});
  while (p.column > 0 && classAt(doc, {p.line, p.column - 1}) == cls) --p.column;
  return p;
}

Pos wordRight(const Document& doc, Pos p) {
  const int length = doc.lineLength(p.line);
  if (p.column >= length) return p.line + 1 < doc.lineCount() ? Pos{p.line + 1, 0} : p;
  const int cls = classAt(doc, p);
  while (p.column < length && classAt(doc, p) == cls) ++p.column;
  while (p.column < length && classAt(doc, p) == 0) ++p.column;
  return p;
}

Pos vertical(const Document& doc, Pos from, int lines, const MotionContext& context) {
  const int line = std::clamp(from.line + lines, 0, doc.lineCount() - 1);
  if (line == from.line && lines < 0) return {line, 0};
  if (line == from.line && lines > 0) return {line, doc.lineLength(line)};
  const int column = context.wantedColumn >= 0 ? context.wantedColumn : from.column;
  return {line, std::min(column, doc.lineLength(line))};
}

}  // namespace

int indentColumn(const Document& doc, int line) {
  const std::string& s = doc.line(line);
  const std::size_t first = s.find_first_not_of(" \t");
  return first == std::string::npos ? codePoints(s) : int(first);
}

Pos moved(const Document& doc, Pos from, Motion motion, const MotionContext& context) {
  from = doc.clamp(from);
  switch (motion) {
    case Motion::Left:
      if (from.column > 0) return {from.line, from.column - 1};
      return from.line > 0 ? Pos{from.line - 1, doc.lineLength(from.line - 1)} : from;
    case Motion::Right:
      if (from.column < doc.lineLength(from.line)) return {from.line, from.column + 1};
      return from.line + 1 < doc.lineCount() ? Pos{from.line + 1, 0} : from;
    case Motion::WordLeft: return wordLeft(doc, from);
    case Motion::WordRight: return wordRight(doc, from);
    case Motion::Up: return vertical(doc, from, -1, context);
    case Motion::Down: return vertical(doc, from, 1, context);
    case Motion::PageUp: return vertical(doc, from, -context.pageLines, context);
    case Motion::PageDown: return vertical(doc, from, context.pageLines, context);
    case Motion::LineStart: {
      // Home goes to the code's first character, and from there to column 0.
      const int indent = indentColumn(doc, from.line);
      return {from.line, from.column == indent ? 0 : indent};
    }
    case Motion::LineEnd: return {from.line, doc.lineLength(from.line)};
    case Motion::DocumentStart: return {0, 0};
    case Motion::DocumentEnd: return doc.end();
  }
  return from;
}

Range wordAt(const Document& doc, Pos p) {
  p = doc.clamp(p);
  const int length = doc.lineLength(p.line);
  if (length == 0) return {p, p};
  if (p.column == length) --p.column;  // past the end: the last character's run
  const int cls = classAt(doc, p);
  Range r{p, {p.line, p.column + 1}};
  while (r.start.column > 0 && classAt(doc, {p.line, r.start.column - 1}) == cls) --r.start.column;
  while (r.end.column < length && classAt(doc, r.end) == cls) ++r.end.column;
  return r;
}

}  // namespace ps::editor
