#include "editor/glsl_tokens.h"

#include "editor/utf8.h"

namespace ps::editor {

namespace {

bool isDigit(char c) { return c >= '0' && c <= '9'; }
bool isHex(char c) { return isDigit(c) || (c >= 'a' && c <= 'f') || (c >= 'A' && c <= 'F'); }

// The end of the number starting at i: 12, 0x1F, 1.5e-3, .5, 2.0f, 3u, 1.0lf.
std::size_t numberEnd(std::string_view s, std::size_t i) {
  if (s.substr(i, 2) == "0x" || s.substr(i, 2) == "0X") {
    i += 2;
    while (i < s.size() && isHex(s[i])) ++i;
  } else {
    while (i < s.size() && (isDigit(s[i]) || s[i] == '.')) ++i;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
      std::size_t j = i + 1;
      if (j < s.size() && (s[j] == '+' || s[j] == '-')) ++j;
      if (j < s.size() && isDigit(s[j])) {
        i = j;
        while (i < s.size() && isDigit(s[i])) ++i;
      }
    }
  }
  while (i < s.size() && (s[i] == 'u' || s[i] == 'U' || s[i] == 'f' || s[i] == 'F' || s[i] == 'l' || s[i] == 'L'))
    ++i;
  return i;
}

bool isPunctuation(char c) {
  switch (c) {
    case '(': case ')': case '[': case ']': case '{': case '}': case ';': case ',': return true;
    default: return false;
  }
}

// Appends a token, merging it into the last one of the same kind.
void add(std::vector<Token>& out, std::size_t begin, std::size_t end, TokenKind kind) {
  if (!out.empty() && out.back().kind == kind && out.back().end == int(begin) && kind == TokenKind::Plain) {
    out.back().end = int(end);
    return;
  }
  out.push_back({int(begin), int(end), kind});
}

// From i inside a block comment: the end of the comment (past "*/") or of
// the line, and whether it closed.
std::size_t blockCommentEnd(std::string_view s, std::size_t i, bool& closed) {
  const std::size_t close = s.find("*/", i);
  closed = close != std::string_view::npos;
  return closed ? close + 2 : s.size();
}

}  // namespace

LineTokens tokenizeLine(std::string_view s, LexState start) {
  LineTokens out;
  std::size_t i = 0;
  if (start == LexState::BlockComment) {
    bool closed = false;
    i = blockCommentEnd(s, 0, closed);
    add(out.tokens, 0, i, TokenKind::Comment);
    if (!closed) {
      out.end = LexState::BlockComment;
      return out;
    }
  }
  const std::size_t firstNonSpace = s.find_first_not_of(" \t");
  const bool directive = start == LexState::Preprocessor ||
                         (i == 0 && firstNonSpace != std::string_view::npos && s[firstNonSpace] == '#');
  if (directive) {
    // A '//' comment ends the directive's colour; a '\' at the end carries it on.
    const std::size_t comment = s.find("//", i);
    const std::size_t end = comment == std::string_view::npos ? s.size() : comment;
    add(out.tokens, i, end, TokenKind::Preprocessor);
    if (end < s.size()) add(out.tokens, end, s.size(), TokenKind::Comment);
    else if (!s.empty() && s.back() == '\\') out.end = LexState::Preprocessor;
    return out;
  }
  while (i < s.size()) {
    const char c = s[i];
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '/') {
      add(out.tokens, i, s.size(), TokenKind::Comment);
      break;
    }
    if (c == '/' && i + 1 < s.size() && s[i + 1] == '*') {
      bool closed = false;
      const std::size_t end = blockCommentEnd(s, i + 2, closed);
      add(out.tokens, i, end, TokenKind::Comment);
      if (!closed) out.end = LexState::BlockComment;
      i = end;
    } else if (isDigit(c) || (c == '.' && i + 1 < s.size() && isDigit(s[i + 1]))) {
      const std::size_t end = numberEnd(s, i);
      add(out.tokens, i, end, TokenKind::Number);
      i = end;
    } else if (isWordByte(c)) {
      std::size_t end = i;
      while (end < s.size() && isWordByte(s[end])) ++end;
      add(out.tokens, i, end, wordKind(s.substr(i, end - i)));
      i = end;
    } else {
      add(out.tokens, i, i + 1, isPunctuation(c) ? TokenKind::Punctuation : TokenKind::Plain);
      ++i;
    }
  }
  return out;
}

}  // namespace ps::editor
