#include "editor/brackets.h"

#include <cstdlib>
#include <string_view>

#include "editor/utf8.h"

namespace ps::editor {

namespace {

constexpr std::string_view kOpen = "([{", kClose = ")]}";

bool inComment(const LineTokens& lexed, std::size_t byte) {
  for (const Token& t : lexed.tokens) {
    if (int(byte) >= t.begin && int(byte) < t.end) return t.kind == TokenKind::Comment;
  }
  return false;
}

// A bracket (not in a comment) at column of line: its byte, or npos.
std::size_t bracketAt(const Document& doc, Highlighter& tokens, Pos p) {
  if (p.column < 0 || p.column >= doc.lineLength(p.line)) return std::string_view::npos;
  const std::string& s = doc.line(p.line);
  const std::size_t byte = byteOf(s, p.column);
  if (kOpen.find(s[byte]) == std::string_view::npos && kClose.find(s[byte]) == std::string_view::npos)
    return std::string_view::npos;
  return inComment(tokens.tokens(doc, p.line), byte) ? std::string_view::npos : byte;
}

std::optional<Pos> scan(const Document& doc, Highlighter& tokens, Pos from, char open, char close, int dir,
                        int maxLines) {
  int depth = 0;
  for (int line = from.line; line >= 0 && line < doc.lineCount() && std::abs(line - from.line) <= maxLines;
       line += dir) {
    const std::string& s = doc.line(line);
    const LineTokens& lexed = tokens.tokens(doc, line);
    const auto startByte = line == from.line ? std::ptrdiff_t(byteOf(s, from.column)) : (dir > 0 ? 0 : std::ptrdiff_t(s.size()) - 1);
    for (std::ptrdiff_t b = startByte; b >= 0 && b < std::ptrdiff_t(s.size()); b += dir) {
      const char c = s[std::size_t(b)];
      if ((c != open && c != close) || inComment(lexed, std::size_t(b))) continue;
      depth += (c == open) == (dir > 0) ? 1 : -1;
      if (depth == 0) return Pos{line, columnOf(s, std::size_t(b))};
    }
  }
  return std::nullopt;
}

}  // namespace

std::optional<BracketPair> matchBracket(const Document& doc, Highlighter& tokens, Pos cursor, int maxLines) {
  cursor = doc.clamp(cursor);
  for (const Pos p : {cursor, Pos{cursor.line, cursor.column - 1}}) {
    const std::size_t byte = bracketAt(doc, tokens, p);
    if (byte == std::string_view::npos) continue;
    const char c = doc.line(p.line)[byte];
    const std::size_t open = kOpen.find(c);
    const std::size_t kind = open != std::string_view::npos ? open : kClose.find(c);
    const int dir = open != std::string_view::npos ? 1 : -1;
    if (auto partner = scan(doc, tokens, p, kOpen[kind], kClose[kind], dir, maxLines)) return BracketPair{p, *partner};
    return std::nullopt;
  }
  return std::nullopt;
}

}  // namespace ps::editor
