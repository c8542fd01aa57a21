#include "editor/find_replace.h"

#include <algorithm>

#include "editor/utf8.h"

namespace ps::editor {

namespace {

char lower(char c) { return c >= 'A' && c <= 'Z' ? char(c - 'A' + 'a') : c; }

bool matchesAt(std::string_view line, std::size_t at, std::string_view query, const FindOptions& o) {
  if (at + query.size() > line.size()) return false;
  for (std::size_t i = 0; i < query.size(); ++i) {
    const char a = line[at + i], b = query[i];
    if (o.caseSensitive ? a != b : lower(a) != lower(b)) return false;
  }
  if (!o.wholeWord) return true;
  const bool before = at > 0 && isWordByte(line[at - 1]);
  const bool after = at + query.size() < line.size() && isWordByte(line[at + query.size()]);
  return !before && !after;
}

// The byte offsets of the matches in one line, in order, not overlapping.
std::vector<std::size_t> matchesIn(std::string_view line, std::string_view query, const FindOptions& o) {
  std::vector<std::size_t> out;
  for (std::size_t at = 0; at + query.size() <= line.size();) {
    if (matchesAt(line, at, query, o)) {
      out.push_back(at);
      at += query.size();
    } else {
      ++at;
    }
  }
  return out;
}

Range rangeOf(const Document& doc, int line, std::size_t byte, std::string_view query) {
  const std::string& s = doc.line(line);
  const int column = columnOf(s, byte);
  return {{line, column}, {line, column + codePoints(query)}};
}

}  // namespace

std::optional<Range> findNext(const Document& doc, std::string_view query, Pos from, const FindOptions& options) {
  if (query.empty()) return std::nullopt;
  from = doc.clamp(from);
  const int n = doc.lineCount();
  for (int k = 0; k <= n; ++k) {
    const int line = (from.line + k) % n;
    const std::string& s = doc.line(line);
    // The start line twice: from the place on first, up to it after the wrap.
    const std::size_t startByte = line == from.line ? byteOf(s, from.column) : 0;
    for (std::size_t at : matchesIn(s, query, options)) {
      if (k == 0 && at < startByte) continue;
      if (k == n && at >= startByte) break;
      return rangeOf(doc, line, at, query);
    }
  }
  return std::nullopt;
}

std::optional<Range> findPrevious(const Document& doc, std::string_view query, Pos from, const FindOptions& options) {
  if (query.empty()) return std::nullopt;
  from = doc.clamp(from);
  const int n = doc.lineCount();
  for (int k = 0; k <= n; ++k) {
    const int line = ((from.line - k) % n + n) % n;
    const std::string& s = doc.line(line);
    const std::size_t maxEnd = k == 0 ? byteOf(s, from.column) : s.size();
    const std::vector<std::size_t> found = matchesIn(s, query, options);
    for (auto it = found.rbegin(); it != found.rend(); ++it) {
      if (k == 0 && *it + query.size() > maxEnd) continue;
      return rangeOf(doc, line, *it, query);
    }
  }
  return std::nullopt;
}

std::vector<Range> findAll(const Document& doc, std::string_view query, const FindOptions& options) {
  std::vector<Range> out;
  if (query.empty()) return out;
  for (int line = 0; line < doc.lineCount(); ++line) {
    for (std::size_t at : matchesIn(doc.line(line), query, options)) out.push_back(rangeOf(doc, line, at, query));
  }
  return out;
}

bool isMatch(const Document& doc, Range r, std::string_view query, const FindOptions& options) {
  if (query.empty() || r.start.line != r.end.line) return false;
  const std::string& s = doc.line(r.start.line);
  const std::size_t at = byteOf(s, r.start.column);
  return byteOf(s, r.end.column) - at == query.size() && matchesAt(s, at, query, options);
}

}  // namespace ps::editor
