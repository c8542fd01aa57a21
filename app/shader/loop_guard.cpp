#include "shader/loop_guard.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <string_view>

namespace ps::live {

namespace {

constexpr std::size_t npos = std::string::npos;

bool identifierChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

// One source string, read as GLSL tokens are: comments and preprocessor
// lines are space, identifiers are whole words.
class Scanner {
 public:
  explicit Scanner(std::string_view text) : s_(text) {}

  // True when `p` is the first non-blank character of its line.
  bool firstOnLine(std::size_t p) const {
    for (std::size_t i = p; i > 0; --i) {
      const char c = s_[i - 1];
      if (c == '\n') return true;
      if (c != ' ' && c != '\t') return false;
    }
    return true;
  }

  // The end of the line that starts the preprocessor directive at p,
  // backslash continuations included.
  std::size_t directiveEnd(std::size_t p) const {
    while (p < s_.size() && s_[p] != '\n') p += (s_[p] == '\\' && p + 1 < s_.size()) ? 2 : 1;
    return p;
  }

  // Past any space, comment and preprocessor line from p.
  std::size_t skipSpace(std::size_t p) const {
    while (p < s_.size()) {
      const char c = s_[p];
      if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\v') {
        ++p;
      } else if (s_.compare(p, 2, "//") == 0) {
        p = directiveEnd(p);
      } else if (s_.compare(p, 2, "/*") == 0) {
        const std::size_t close = s_.find("*/", p + 2);
        p = close == npos ? s_.size() : close + 2;
      } else if (c == '#' && firstOnLine(p)) {
        p = directiveEnd(p);
      } else {
        break;
      }
    }
    return p;
  }

  std::string_view word(std::size_t p) const {
    if (p >= s_.size() || !identifierChar(s_[p]) || std::isdigit(static_cast<unsigned char>(s_[p]))) return {};
    std::size_t e = p;
    while (e < s_.size() && identifierChar(s_[e])) ++e;
    return s_.substr(p, e - p);
  }

  // p at an opening bracket; the position after its partner, or npos.
  std::size_t matching(std::size_t p) const {
    const char open = s_[p];
    const char close = open == '(' ? ')' : open == '{' ? '}' : ']';
    int depth = 0;
    for (std::size_t i = p; i < s_.size();) {
      const std::size_t next = skipSpace(i);
      if (next != i) {
        i = next;
        continue;
      }
      if (s_[i] == open) ++depth;
      if (s_[i] == close && --depth == 0) return i + 1;
      ++i;
    }
    return npos;
  }

  // p after a keyword that takes "( ... )"; the position after it, or npos.
  std::size_t parenthesised(std::size_t p) const {
    p = skipSpace(p);
    return p < s_.size() && s_[p] == '(' ? matching(p) : npos;
  }

  // The position just after the statement that starts at (or after space
  // from) p, or npos when it cannot be told: the text ends first, or a
  // bracket is not closed.
  std::size_t statementEnd(std::size_t p, int depth = 0) const {
    if (depth > 64) return npos;
    p = skipSpace(p);
    if (p >= s_.size()) return npos;
    if (s_[p] == '{') return matching(p);
    const std::string_view w = word(p);
    if (w == "if") {
      std::size_t e = statementEnd(parenthesised(p + 2), depth + 1);
      if (e == npos) return npos;
      const std::size_t after = skipSpace(e);
      if (word(after) == "else") e = statementEnd(after + 4, depth + 1);
      return e;
    }
    if (w == "for" || w == "while" || w == "switch") {
      const std::size_t head = parenthesised(p + w.size());
      return head == npos ? npos : statementEnd(head, depth + 1);
    }
    if (w == "do") {
      const std::size_t body = statementEnd(p + 2, depth + 1);
      if (body == npos) return npos;
      const std::size_t tail = skipSpace(body);
      if (word(tail) != "while") return npos;
      const std::size_t cond = skipSpace(parenthesised(tail + 5));
      return cond < s_.size() && s_[cond] == ';' ? cond + 1 : npos;
    }
    // A simple statement: up to its ';' outside any bracket.
    for (std::size_t i = p; i < s_.size();) {
      const std::size_t next = skipSpace(i);
      if (next != i) {
        i = next;
        continue;
      }
      const char c = s_[i];
      if (c == ';') return i + 1;
      if (c == '(' || c == '[' || c == '{') {
        i = matching(i);
        if (i == npos) return npos;
        continue;
      }
      if (c == ')' || c == ']' || c == '}') return npos;
      ++i;
    }
    return npos;
  }

  std::size_t size() const { return s_.size(); }
  char at(std::size_t p) const { return s_[p]; }

 private:
  std::string_view s_;
};

struct Insertion {
  std::size_t offset;
  std::string text;
  bool ownLines;  // whole lines (ends in a #line), not text inside a line
};

std::string guardText(const LoopGuardOptions& options, int id) {
  return " if (++psLoopGuard_ > " + std::to_string(options.maxIterations) + ") { psLoopGuardHit_(" +
         std::to_string(std::min(id, kMaxReportedLoops - 1)) + "); break; } ";
}

std::string declarations(const LoopGuardOptions& options) {
  std::string d = "int psLoopGuard_ = 0;\n";
  if (options.report) {
    d += "layout(std430) buffer PsLoopGuard_ { uint psLoopGuardHits_[" + std::to_string(kMaxReportedLoops) +
         "]; };\nvoid psLoopGuardHit_(int id) { atomicAdd(psLoopGuardHits_[id], 1u); }\n";
  } else {
    d += "void psLoopGuardHit_(int id) {}\n";
  }
  return d;
}

// 1-based line and column of an offset, found by a binary search of the
// line starts (a 10 MB source has many loops).
class LineIndex {
 public:
  explicit LineIndex(std::string_view text) {
    starts_.push_back(0);
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '\n') starts_.push_back(i + 1);
  }
  std::pair<int, int> at(std::size_t p) const {
    const auto it = std::upper_bound(starts_.begin(), starts_.end(), p) - 1;
    return {int(it - starts_.begin()) + 1, int(p - *it) + 1};
  }
  int lines() const { return int(starts_.size()); }

 private:
  std::vector<std::size_t> starts_;
};

// Finds the loops of one string and the guards that go into it.
void guardString(const std::string& text, int& nextId, const LoopGuardOptions& options,
                 std::vector<Insertion>& out, std::vector<std::size_t>& loopOffsets) {
  const Scanner scan(text);
  std::vector<std::size_t> doWhiles;  // the `while` of each do ... while: no loop of its own
  for (std::size_t p = 0; p < scan.size();) {
    const std::size_t next = scan.skipSpace(p);
    if (next != p) {
      p = next;
      continue;
    }
    const std::string_view w = scan.word(p);
    if (w.empty()) {
      ++p;
      continue;
    }
    const bool isLoop = (w == "for" || w == "while" || w == "do") &&
                        std::find(doWhiles.begin(), doWhiles.end(), p) == doWhiles.end();
    if (isLoop) {
      const std::size_t body = scan.skipSpace(w == "do" ? p + 2 : scan.parenthesised(p + w.size()));
      const std::size_t end = body == npos ? npos : scan.statementEnd(body);
      if (end != npos) {
        // A do's own `while` follows its body: mark it before the scan
        // meets it, so it is not taken for a loop.
        if (w == "do") doWhiles.push_back(scan.skipSpace(end));
        const std::string guard = guardText(options, options.firstId + nextId++);
        loopOffsets.push_back(p);
        if (scan.at(body) == '{') {
          out.push_back({body + 1, guard, false});
        } else {
          out.push_back({body, "{" + guard, false});
          out.push_back({end, "}", false});
        }
      }
    }
    p += w.size();
  }
}

// Where the declarations go: the start of the line holding the first token
// outside any #if, in the first string that has one. nullopt when that line
// starts inside a comment or behind other text.
struct Place {
  std::size_t string;
  std::size_t offset;
};
std::optional<Place> declarationPlace(const ExpandedSource& source) {
  int depth = 0;  // #if nesting
  for (std::size_t i = 0; i < source.strings.size(); ++i) {
    const std::string& s = source.strings[i];
    const Scanner scan(s);
    for (std::size_t p = 0; p < s.size();) {
      const char c = s[p];
      if (c == '#' && scan.firstOnLine(p)) {
        const std::size_t name = s.find_first_not_of(" \t", p + 1);
        if (name != npos && s.compare(name, 2, "if") == 0) ++depth;
        if (name != npos && s.compare(name, 5, "endif") == 0) --depth;
        p = scan.directiveEnd(p);
      } else if (std::isspace(static_cast<unsigned char>(c))) {
        ++p;
      } else if (s.compare(p, 2, "//") == 0) {
        p = scan.directiveEnd(p);
      } else if (s.compare(p, 2, "/*") == 0) {
        const std::size_t close = s.find("*/", p + 2);
        p = close == npos ? s.size() : close + 2;
      } else if (depth != 0) {
        ++p;
      } else {
        // The first real token: its line must hold nothing before it, so
        // that whole lines can go in front.
        if (!scan.firstOnLine(p)) return std::nullopt;
        std::size_t lineStart = p;
        while (lineStart > 0 && s[lineStart - 1] != '\n') --lineStart;
        return Place{i, lineStart};
      }
    }
  }
  return std::nullopt;
}

// The offset just after the root's #version line, or npos.
std::size_t afterVersionLine(const std::string& root) {
  const Scanner scan(root);
  for (std::size_t p = root.find('#'); p != npos; p = root.find('#', p + 1)) {
    if (!scan.firstOnLine(p)) continue;
    const std::size_t name = root.find_first_not_of(" \t", p + 1);
    if (name == npos || root.compare(name, 7, "version") != 0) continue;
    const std::size_t eol = root.find('\n', p);
    return eol == npos ? npos : eol + 1;
  }
  return npos;
}

}  // namespace

GuardedSource guardLoops(const ExpandedSource& source, const LoopGuardOptions& options) {
  GuardedSource g;
  g.strings = source.strings;
  if (source.glslEs || source.glslVersion < 130) {
    g.why = "the loop guard needs desktop GLSL 1.30 or later";
    return g;
  }
  std::vector<LineIndex> index;
  for (const std::string& text : source.strings) index.emplace_back(text);
  // Expanded line of each string's first line (each string ends in '\n').
  std::vector<int> firstLine(source.strings.size(), 1);
  for (std::size_t i = 1; i < source.strings.size(); ++i) firstLine[i] = firstLine[i - 1] + index[i - 1].lines() - 1;

  std::vector<std::vector<Insertion>> inserts(source.strings.size());
  int loops = 0;
  for (std::size_t i = 0; i < source.strings.size(); ++i) {
    std::vector<std::size_t> offsets;
    guardString(source.strings[i], loops, options, inserts[i], offsets);
    for (std::size_t p : offsets) {
      const int expanded = firstLine[i] + index[i].at(p).first - 1;
      const SourceLine& origin = source.lines.at(std::size_t(expanded - 1));
      g.loops.push_back({source.stringFiles.at(origin.string), origin.line});
    }
  }
  if (loops == 0) {
    g.why = "no loop to guard";
    return g;
  }
  const std::optional<Place> place = declarationPlace(source);
  if (!place) {
    g.why = "no place for the loop guard's declarations before the first declaration";
    return g;
  }
  const int placeLine = firstLine[place->string] + index[place->string].at(place->offset).first - 1;
  inserts[place->string].push_back(
      {place->offset,
       declarations(options) + lineDirective(placeLine, int(place->string), source.glslVersion, source.glslEs), true});
  if (options.report && source.glslVersion < 430) {
    // After the #version line (the first line of the root's first string
    // that holds one), so that no declaration comes before the extension.
    const std::string& root = source.strings[0];
    const std::size_t after = afterVersionLine(root);
    if (after != npos) {
      const int nextLine = index[0].at(after).first;
      inserts[0].push_back({after,
                            "#extension GL_ARB_shader_storage_buffer_object : require\n" +
                                lineDirective(nextLine, 0, source.glslVersion, source.glslEs),
                            true});
    }
  }

  for (std::size_t i = 0; i < inserts.size(); ++i) {
    auto& list = inserts[i];
    // Back to front, so each offset is still the original text's; at one
    // offset, in the order made (a closing brace before a line of ours).
    std::stable_sort(list.begin(), list.end(), [](const Insertion& a, const Insertion& b) { return a.offset > b.offset; });
    for (const Insertion& in : list) {
      g.strings[i].insert(in.offset, in.text);
      if (in.ownLines) continue;
      const auto [line, column] = index[i].at(in.offset);
      g.shifts.push_back({firstLine[i] + line - 1, column, int(in.text.size())});
    }
  }
  std::sort(g.shifts.begin(), g.shifts.end(), [](const GuardShift& a, const GuardShift& b) {
    return a.expandedLine != b.expandedLine ? a.expandedLine < b.expandedLine : a.column < b.column;
  });
  g.guarded = true;
  return g;
}

bool hasGuardOnLine(const GuardedSource& guarded, int line) {
  return std::any_of(guarded.shifts.begin(), guarded.shifts.end(),
                     [line](const GuardShift& s) { return s.expandedLine == line; });
}

}  // namespace ps::live
