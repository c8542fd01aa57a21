#include "shader/shader_source.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>

namespace ps::live {

namespace {

namespace fs = std::filesystem;

// "\r\n" and a lone "\r" become "\n", so line counts agree with every driver
// and every editor; the lines come back without their terminators.
std::vector<std::string> splitLines(std::string_view text) {
  std::vector<std::string> lines;
  std::string current;
  bool pending = false;  // something (maybe an empty line) is open
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\r' || c == '\n') {
      if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      lines.push_back(std::move(current));
      current.clear();
      pending = false;
    } else {
      current += c;
      pending = true;
    }
  }
  if (pending) lines.push_back(std::move(current));
  return lines;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\f' || c == '\v'; }
bool isIdentChar(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_';
}

std::string_view skipSpaces(std::string_view s) {
  while (!s.empty() && isSpace(s.front())) s.remove_prefix(1);
  return s;
}

// Walks one line's comments, starting inside a block comment or not, and
// leaves `inBlock` as the line ends. Returns whether the line holds anything
// besides comments and white space.
bool scanComments(std::string_view line, bool& inBlock) {
  bool code = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (inBlock) {
      if (line[i] == '*' && i + 1 < line.size() && line[i + 1] == '/') {
        inBlock = false;
        ++i;
      }
    } else if (line[i] == '/' && i + 1 < line.size() && line[i + 1] == '/') {
      break;
    } else if (line[i] == '/' && i + 1 < line.size() && line[i + 1] == '*') {
      inBlock = true;
      ++i;
    } else if (!isSpace(line[i])) {
      code = true;
    }
  }
  return code;
}

struct Directive {
  std::string_view name;  // "include", "version", "if", ...
  std::string_view rest;  // what follows the name
};

// A preprocessor directive: '#' with only spaces or tabs before it.
std::optional<Directive> directiveOf(std::string_view line) {
  line = skipSpaces(line);
  if (line.empty() || line.front() != '#') return std::nullopt;
  line = skipSpaces(line.substr(1));
  std::size_t n = 0;
  while (n < line.size() && isIdentChar(line[n])) ++n;
  return Directive{line.substr(0, n), line.substr(n)};
}

// True when nothing but white space and closed comments is left.
bool onlyCommentsLeft(std::string_view s) {
  for (;;) {
    s = skipSpaces(s);
    if (s.empty() || s.substr(0, 2) == "//") return true;
    if (s.substr(0, 2) != "/*") return false;
    const std::size_t close = s.find("*/", 2);
    if (close == std::string_view::npos) return false;
    s.remove_prefix(close + 2);
  }
}

// The name in `#include "name"`, or nullopt when the directive is malformed.
std::optional<std::string> includeTarget(std::string_view rest) {
  // "#include" must end there: "#includes" is another (unknown) directive,
  // which directiveOf already told apart.
  rest = skipSpaces(rest);
  if (rest.empty() || rest.front() != '"') return std::nullopt;
  const std::size_t close = rest.find('"', 1);
  if (close == std::string_view::npos || close == 1) return std::nullopt;
  if (!onlyCommentsLeft(rest.substr(close + 1))) return std::nullopt;
  return std::string(rest.substr(1, close - 1));
}

// "#version 330 core" -> 330, "#version 300 es" -> 300 and es.
void parseVersion(std::string_view rest, int& version, bool& es) {
  rest = skipSpaces(rest);
  int value = 0;
  auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), value);
  if (ec != std::errc() || end == rest.data()) return;  // the driver will say what is wrong
  version = value;
  rest.remove_prefix(std::size_t(end - rest.data()));
  rest = skipSpaces(rest);
  es = value == 100 || (rest.substr(0, 2) == "es" && (rest.size() == 2 || !isIdentChar(rest[2])));
}

std::string located(const std::string& file, int line, const std::string& message) {
  return file + ":" + std::to_string(line) + ": " + message;
}

class Expander {
 public:
  Expander(const FileReader& read, const IncludeLimits& limits) : read_(read), limits_(limits) {}

  Result<ExpandedSource> run(const std::string& rootText, const fs::path& rootPath) {
    const std::string name = rootPath.string();
    out_.dependencies.push_back(rootPath);
    seen_.insert(rootPath.lexically_normal().string());
    if (auto status = processFile(rootText, name, rootPath.lexically_normal().string(), 0); !status) {
      return Error{status.error()};
    }
    return std::move(out_);
  }

 private:
  struct Frame {
    std::string name;  // as it appears in stringFiles
    std::string key;   // identity, for cycles
  };

  // The piece of the current file being written; opened lazily so that a
  // file ending in an #include leaves no empty piece behind.
  struct Segment {
    bool open = false;
    std::size_t index = 0;
  };

  const FileReader& read_;
  IncludeLimits limits_;
  ExpandedSource out_;
  std::set<std::string> seen_;                    // keys of dependencies
  std::map<std::string, std::string> cache_;      // key -> text
  std::vector<Frame> stack_;
  std::size_t totalBytes_ = 0;
  bool anyInclude_ = false;

  // Appends one line (the file's own, with its line number, or a directive
  // of ours, with 0) to the file's current piece, opening the piece first if
  // needed: the root's first piece is source string 0 and needs no #line;
  // every other piece starts with one naming its own index.
  Status append(Segment& seg, const std::string& file, int fileLine, bool isRootStart, std::string_view text) {
    if (!seg.open) {
      if (out_.strings.size() >= limits_.maxStrings) {
        return fail(located(file, fileLine,
                            "the expanded shader has more than " + std::to_string(limits_.maxStrings) + " source strings"));
      }
      seg.open = true;
      seg.index = out_.strings.size();
      out_.strings.emplace_back();
      out_.stringFiles.push_back(file);
      if (!isRootStart) {
        std::string directive = directiveForNextLine(seg.index);
        directive.pop_back();
        if (auto s = emit(seg, file, fileLine, 0, directive); !s) return s;
      }
    }
    return emit(seg, file, fileLine, fileLine, text);
  }

  // "#line L S" (no new-line) making the line after the next one emitted
  // keep its own number in the expanded text.
  std::string directiveForNextLine(std::size_t index) const {
    const int directiveLine = int(out_.lines.size()) + 1;
    return lineDirective(directiveLine + 1, int(index), out_.glslVersion, out_.glslEs);
  }

  Status emit(const Segment& seg, const std::string& file, int placeLine, int fileLine, std::string_view text) {
    out_.strings[seg.index].append(text);
    out_.strings[seg.index] += '\n';
    out_.lines.push_back({seg.index, fileLine});
    totalBytes_ += text.size() + 1;
    if (totalBytes_ > limits_.maxTotalBytes) {
      return fail(located(file, placeLine,
                          "the expanded shader is larger than " + std::to_string(limits_.maxTotalBytes) + " bytes"));
    }
    return {};
  }

  std::string chain(std::size_t from, const std::string& last) const {
    std::string s;
    for (std::size_t i = from; i < stack_.size(); ++i) s += stack_[i].name + " -> ";
    return s + last;
  }

  Result<std::string> readOnce(const fs::path& path, const std::string& key) {
    if (auto it = cache_.find(key); it != cache_.end()) return it->second;
    auto text = read_(path);
    if (!text) return text;
    cache_[key] = *text;
    return text;
  }

  // Follows `#include "target"` on line `lineNumber` of the file on top of the stack.
  Status include(const std::string& target, int lineNumber, int depth) {
    const Frame& here = stack_.back();
    const fs::path childPath = (fs::path(here.name).parent_path() / fs::path(target)).lexically_normal();
    const std::string childName = childPath.string();
    const std::string childKey = childName;
    for (std::size_t i = 0; i < stack_.size(); ++i) {
      if (stack_[i].key == childKey) {
        return fail("include cycle: " + chain(i, childName) + " (" + here.name + " line " + std::to_string(lineNumber) +
                    ")");
      }
    }
    if (depth + 1 > limits_.maxDepth) {
      return fail(located(here.name, lineNumber,
                          "includes nested deeper than " + std::to_string(limits_.maxDepth) + " levels: " +
                              chain(0, childName)));
    }
    auto text = readOnce(childPath, childKey);
    if (!text) return fail(located(here.name, lineNumber, "cannot include \"" + target + "\": " + text.error()));
    if (seen_.insert(childKey).second) out_.dependencies.push_back(childPath);
    return processFile(*text, childName, childKey, depth + 1);
  }

  Status processFile(const std::string& text, const std::string& name, const std::string& key, int depth) {
    stack_.push_back({name, key});
    const bool isRoot = depth == 0;
    const std::vector<std::string> lines = splitLines(text);
    Segment seg;
    bool firstPiece = isRoot;   // the root's first piece is string 0, no #line
    bool inBlock = false;       // inside /* */ at the start of the line
    bool sawCode = false;       // anything but comments yet (for #version)
    // One entry per open #if group: whether an #include happened inside it.
    // Its #else/#elif/#endif then gets a #line after it, since the #line
    // that followed the include may have sat in a skipped group.
    std::vector<bool> groups;

    auto put = [&](int lineNumber, std::string_view t) -> Status {
      Status s = append(seg, name, lineNumber, firstPiece, t);
      firstPiece = false;
      return s;
    };
    // After a line of this file, a #line that says again what the next line's
    // number is, in case the last one sat in a skipped group.
    auto resync = [&](int lineNumber) -> Status {
      if (!seg.open) return {};  // a fresh piece starts with a #line anyway
      std::string directive = directiveForNextLine(seg.index);
      directive.pop_back();
      return emit(seg, name, lineNumber, 0, directive);
    };

    for (std::size_t i = 0; i < lines.size(); ++i) {
      const int lineNumber = int(i) + 1;
      const std::string& line = lines[i];
      const bool startsInComment = inBlock;
      std::optional<Directive> d = startsInComment ? std::nullopt : directiveOf(line);

      if (d && d->name == "include") {
        auto target = includeTarget(d->rest);
        if (!target) return fail(located(name, lineNumber, "#include expects \"file\""));
        anyInclude_ = true;
        sawCode = true;
        // The #include line becomes an empty line, ending this piece.
        if (auto s = put(lineNumber, ""); !s) return s;
        seg = Segment{};
        if (auto s = include(*target, lineNumber, depth); !s) return s;
        for (std::size_t g = 0; g < groups.size(); ++g) groups[g] = true;
        continue;
      }

      const bool code = scanComments(line, inBlock);
      if (d && d->name == "version") {
        if (!isRoot) return fail(located(name, lineNumber, "#version belongs in the root shader only"));
        if (anyInclude_) return fail(located(name, lineNumber, "#version must come before any #include"));
        if (!sawCode) parseVersion(d->rest, out_.glslVersion, out_.glslEs);
      }
      sawCode = sawCode || code;
      if (auto s = put(lineNumber, line); !s) return s;

      if (!d) continue;
      if (d->name == "if" || d->name == "ifdef" || d->name == "ifndef") {
        groups.push_back(false);
      } else if ((d->name == "else" || d->name == "elif") && !groups.empty()) {
        if (groups.back()) {
          if (auto s = resync(lineNumber); !s) return s;
        }
      } else if (d->name == "endif" && !groups.empty()) {
        const bool had = groups.back();
        groups.pop_back();
        if (had) {
          if (!groups.empty()) groups.back() = true;
          if (auto s = resync(lineNumber); !s) return s;
        }
      }
    }
    stack_.pop_back();
    return {};
  }
};

}  // namespace

bool lineDirectiveNamesNextLine(int glslVersion, bool es) { return es || glslVersion >= 330; }

std::string lineDirective(int nextLine, int sourceString, int glslVersion, bool es) {
  const int value = lineDirectiveNamesNextLine(glslVersion, es) ? nextLine : nextLine - 1;
  return "#line " + std::to_string(value) + " " + std::to_string(sourceString) + "\n";
}

std::vector<Diagnostic> mapDiagnostics(std::vector<Diagnostic> diagnostics, const ExpandedSource& e) {
  const std::size_t n = e.lines.size();
  for (auto& d : diagnostics) {
    if (d.line <= 0 || n == 0) continue;
    const std::size_t at = std::min(std::size_t(d.line), n) - 1;
    std::size_t j = at;
    while (j < n && e.lines[j].line == 0) ++j;  // a directive of ours: the line it introduces
    if (j == n) {
      j = at;
      while (j > 0 && e.lines[j].line == 0) --j;
    }
    const SourceLine& origin = e.lines[j];
    if (origin.line == 0 || origin.string >= e.stringFiles.size()) continue;
    d.file = e.stringFiles[origin.string];
    d.line = origin.line;
  }
  return diagnostics;
}

std::vector<Diagnostic> parseExpandedLog(std::string_view log, const ExpandedSource& e) {
  return mapDiagnostics(parseDriverLog(log, e.stringFiles), e);
}

Result<ExpandedSource> expandIncludesInText(const std::string& rootText, const std::filesystem::path& rootName,
                                            const FileReader& read, const IncludeLimits& limits) {
  return Expander(read, limits).run(rootText, rootName);
}

Result<ExpandedSource> expandIncludes(const std::filesystem::path& root, const FileReader& read,
                                      const IncludeLimits& limits) {
  auto text = read(root);
  if (!text) return Error{text.error()};
  return expandIncludesInText(*text, root, read, limits);
}

}  // namespace ps::live
