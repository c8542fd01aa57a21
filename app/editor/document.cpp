#include "editor/document.h"

#include <algorithm>
#include <cassert>

#include "editor/utf8.h"

namespace ps::editor {

int newlines(std::string_view text) { return int(std::count(text.begin(), text.end(), '\n')); }

Pos endAfter(Pos at, std::string_view text) {
  const std::size_t last = text.rfind('\n');
  if (last == std::string_view::npos) return {at.line, at.column + codePoints(text)};
  return {at.line + newlines(text), codePoints(text.substr(last + 1))};
}

void Document::setText(std::string_view text) {
  lines_.clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t nl = text.find('\n', start);
    if (nl == std::string_view::npos) break;
    lines_.emplace_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  lines_.emplace_back(text.substr(start));
}

std::string Document::text() const {
  std::string out;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    if (i > 0) out += '\n';
    out += lines_[i];
  }
  return out;
}

std::string Document::text(Range r) const {
  const Pos a = clamp(r.start), b = clamp(r.end);
  assert(a <= b);
  const std::string& first = lines_[std::size_t(a.line)];
  if (a.line == b.line) {
    const std::size_t from = byteOf(first, a.column);
    return first.substr(from, byteOf(first, b.column) - from);
  }
  std::string out = first.substr(byteOf(first, a.column));
  for (int l = a.line + 1; l < b.line; ++l) out += '\n' + lines_[std::size_t(l)];
  const std::string& last = lines_[std::size_t(b.line)];
  out += '\n' + last.substr(0, byteOf(last, b.column));
  return out;
}

const std::string& Document::line(int i) const {
  assert(i >= 0 && i < lineCount());
  return lines_[std::size_t(i)];
}

int Document::lineLength(int i) const { return codePoints(line(i)); }

Pos Document::end() const { return {lineCount() - 1, lineLength(lineCount() - 1)}; }

Pos Document::clamp(Pos p) const {
  if (p.line < 0) return {0, 0};
  if (p.line >= lineCount()) return end();
  return {p.line, std::clamp(p.column, 0, lineLength(p.line))};
}

Edit Document::replace(Range r, std::string_view text) {
  const Pos a = clamp(r.start), b = clamp(r.end);
  assert(a <= b);
  Edit edit{a, this->text({a, b}), std::string(text)};
  const std::string& first = lines_[std::size_t(a.line)];
  const std::string& last = lines_[std::size_t(b.line)];
  const std::string head = first.substr(0, byteOf(first, a.column));
  const std::string tail = last.substr(byteOf(last, b.column));
  Document inserted(text);
  std::vector<std::string> replacement = std::move(inserted.lines_);
  replacement.front().insert(0, head);
  replacement.back() += tail;
  const auto from = lines_.begin() + a.line;
  lines_.erase(from, lines_.begin() + b.line + 1);
  lines_.insert(lines_.begin() + a.line, replacement.begin(), replacement.end());
  return edit;
}

}  // namespace ps::editor
