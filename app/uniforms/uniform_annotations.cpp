#include "uniforms/uniform_annotations.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <set>

#include "shader/shader_source.h"

namespace ps::live {

namespace {

// One line of a scanned unit, with where it came from.
struct LineRef {
  std::string file;
  int line = 0;
  std::string_view text;
};

// A line with its comments taken out: `code` is what the compiler sees
// (comments become spaces, preprocessor lines become empty), `comment` the
// text after `//`, which starts at 1-based column `commentColumn`.
struct CleanLine {
  std::string code;
  std::string comment;
  int commentColumn = 0;
};

struct Token {
  std::string_view text;
  std::size_t line = 0;  // index into the unit's lines
};

bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; }

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return s;
}

std::vector<CleanLine> stripComments(const std::vector<LineRef>& lines) {
  std::vector<CleanLine> out;
  out.reserve(lines.size());
  bool inBlock = false;
  for (const auto& ref : lines) {
    std::string_view text = ref.text;
    if (!text.empty() && text.back() == '\r') text.remove_suffix(1);
    CleanLine clean;
    const bool startedInBlock = inBlock;
    std::size_t i = 0;
    while (i < text.size()) {
      if (inBlock) {
        const auto end = text.find("*/", i);
        if (end == std::string_view::npos) {
          i = text.size();
        } else {
          inBlock = false;
          clean.code += ' ';
          i = end + 2;
        }
      } else if (text.compare(i, 2, "//") == 0) {
        clean.comment = std::string(text.substr(i + 2));
        clean.commentColumn = int(i) + 3;
        i = text.size();
      } else if (text.compare(i, 2, "/*") == 0) {
        inBlock = true;
        clean.code += ' ';
        i += 2;
      } else {
        clean.code += text[i++];
      }
    }
    if (!startedInBlock) {
      const auto first = clean.code.find_first_not_of(" \t");
      if (first != std::string::npos && clean.code[first] == '#') clean.code.clear();
    }
    out.push_back(std::move(clean));
  }
  return out;
}

std::vector<Token> tokenize(const std::vector<CleanLine>& lines) {
  std::vector<Token> tokens;
  for (std::size_t l = 0; l < lines.size(); ++l) {
    const std::string& s = lines[l].code;
    std::size_t i = 0;
    while (i < s.size()) {
      const char c = s[i];
      if (std::isspace(static_cast<unsigned char>(c))) {
        ++i;
      } else if (isIdentStart(c)) {
        std::size_t j = i + 1;
        while (j < s.size() && isIdentChar(s[j])) ++j;
        tokens.push_back({std::string_view(s).substr(i, j - i), l});
        i = j;
      } else if (std::isdigit(static_cast<unsigned char>(c)) ||
                 (c == '.' && i + 1 < s.size() && std::isdigit(static_cast<unsigned char>(s[i + 1])))) {
        std::size_t j = i + 1;
        while (j < s.size() && (isIdentChar(s[j]) || s[j] == '.' ||
                                ((s[j] == '+' || s[j] == '-') && (s[j - 1] == 'e' || s[j - 1] == 'E')))) {
          ++j;
        }
        tokens.push_back({std::string_view(s).substr(i, j - i), l});
        i = j;
      } else {
        tokens.push_back({std::string_view(s).substr(i, 1), l});
        ++i;
      }
    }
  }
  return tokens;
}

const std::set<std::string_view>& qualifiers() {
  static const std::set<std::string_view> q = {
      "uniform",   "highp",  "mediump",  "lowp",     "invariant", "precise",  "const",
      "flat",      "smooth", "noperspective", "centroid", "coherent", "volatile", "restrict",
      "readonly",  "writeonly"};
  return q;
}

struct Declaration {
  std::string name;
  std::string type;
  int arraySize = 1;
  std::size_t line = 0;
};

// `[N]` at tokens[k]: advances past it and returns N, 0 when it is not a
// plain positive number; -1 (and k unchanged) when there is no '['.
int parseArraySuffix(const std::vector<Token>& s, std::size_t& k) {
  if (k >= s.size() || s[k].text != "[") return -1;
  std::size_t end = k + 1;
  int depth = 1;
  for (; end < s.size(); ++end) {
    if (s[end].text == "[") ++depth;
    if (s[end].text == "]" && --depth == 0) break;
  }
  int size = 0;
  if (end == k + 2) {
    const auto t = s[k + 1].text;
    int n = 0;
    auto [p, ec] = std::from_chars(t.data(), t.data() + t.size(), n);
    if (ec == std::errc() && p == t.data() + t.size() && n > 0) size = n;
    // 4u and the like
    if (ec == std::errc() && p + 1 == t.data() + t.size() && (*p == 'u' || *p == 'U') && n > 0) size = n;
  }
  k = std::min(end + 1, s.size());
  return size;
}

// The uniforms one statement declares (none unless it is a `uniform`
// declaration; an interface block `uniform B { ... }` declares none here).
void parseStatement(const std::vector<Token>& s, bool endsWithBrace, std::vector<Declaration>& out) {
  std::size_t k = 0;
  bool isUniform = false;
  while (k < s.size()) {
    const auto t = s[k].text;
    if (t == "layout" && k + 1 < s.size() && s[k + 1].text == "(") {
      int depth = 0;
      for (++k; k < s.size(); ++k) {
        if (s[k].text == "(") ++depth;
        if (s[k].text == ")" && --depth == 0) break;
      }
      ++k;
      continue;
    }
    if (!qualifiers().count(t)) break;
    isUniform = isUniform || t == "uniform";
    ++k;
  }
  if (!isUniform || endsWithBrace || k >= s.size() || !isIdentStart(s[k].text.front())) return;
  const std::string type(s[k].text);
  ++k;
  const int typeArray = parseArraySuffix(s, k);
  while (k < s.size() && isIdentStart(s[k].text.front())) {
    Declaration d{std::string(s[k].text), type, typeArray >= 0 ? typeArray : 1, s[k].line};
    ++k;
    const int nameArray = parseArraySuffix(s, k);
    if (nameArray >= 0) d.arraySize = nameArray;
    if (k < s.size() && s[k].text == "=") {
      int depth = 0;
      for (; k < s.size(); ++k) {
        const auto t = s[k].text;
        if (t == "(" || t == "[") ++depth;
        if (t == ")" || t == "]") --depth;
        if (t == "," && depth == 0) break;
      }
    }
    out.push_back(std::move(d));
    if (k < s.size() && s[k].text == ",") {
      ++k;
    } else {
      break;
    }
  }
}

std::vector<Declaration> findDeclarations(const std::vector<Token>& tokens) {
  std::vector<Declaration> out;
  std::vector<Token> statement;
  for (const auto& t : tokens) {
    if (t.text == ";" || t.text == "{" || t.text == "}") {
      parseStatement(statement, t.text == "{", out);
      statement.clear();
    } else {
      statement.push_back(t);
    }
  }
  parseStatement(statement, false, out);
  return out;
}

// An annotation as written in a comment.
struct RawAnnotation {
  std::string name;
  bool hasArgs = false;
  std::string args;
  int column = 0;  // of the '@'
};

struct LineAnnotations {
  UniformAnnotation hints;
  // Columns of @default, @color, for the checks that need the declaration.
  int defaultColumn = 0;
  int colorColumn = 0;
  bool anyKnown = false;  // a known annotation name appeared, valid or not
  int firstKnownColumn = 0;
  std::string firstKnownName;
};

Diagnostic warning(const std::string& file, int line, int column, std::string message) {
  return Diagnostic{Severity::Warning, file, line, column, std::move(message)};
}

std::string knownList() {
  std::string out;
  for (const auto& k : knownAnnotations()) out += (out.empty() ? "@" : " @") + k;
  return out;
}

std::vector<std::string_view> splitArgs(std::string_view args) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (true) {
    const auto comma = args.find(',', start);
    out.push_back(trim(args.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}

// Numbers from "(a, b, ...)"; a warning and nullopt when one is not a number.
std::optional<std::vector<double>> numbers(const RawAnnotation& a, const LineRef& ref,
                                           std::vector<Diagnostic>& warnings) {
  std::vector<double> out;
  for (auto part : splitArgs(a.args)) {
    auto v = parseNumber(part);
    if (!v) {
      warnings.push_back(warning(ref.file, ref.line, a.column,
                                 "@" + a.name + "(" + a.args + "): " +
                                     (part.empty() ? std::string("a value is missing")
                                                   : "'" + std::string(part) + "' is not a number") +
                                     "; ignored"));
      return std::nullopt;
    }
    out.push_back(*v);
  }
  return out;
}

LineAnnotations parseComment(const std::string& comment, int commentColumn, const LineRef& ref,
                             std::vector<Diagnostic>& warnings) {
  LineAnnotations out;
  std::vector<RawAnnotation> raw;
  for (std::size_t i = 0; i < comment.size(); ++i) {
    if (comment[i] != '@' || i + 1 >= comment.size() || !isIdentStart(comment[i + 1])) continue;
    RawAnnotation a;
    a.column = commentColumn + int(i);
    std::size_t j = i + 1;
    while (j < comment.size() && isIdentChar(comment[j])) ++j;
    a.name = comment.substr(i + 1, j - i - 1);
    std::size_t k = j;
    while (k < comment.size() && (comment[k] == ' ' || comment[k] == '\t')) ++k;
    if (k < comment.size() && comment[k] == '(') {
      int depth = 0;
      std::size_t close = k;
      for (; close < comment.size(); ++close) {
        if (comment[close] == '(') ++depth;
        if (comment[close] == ')' && --depth == 0) break;
      }
      if (close >= comment.size()) {
        warnings.push_back(warning(ref.file, ref.line, a.column,
                                   "@" + a.name + std::string(trim(std::string_view(comment).substr(k))) +
                                       " has no closing ')'; ignored"));
        const auto& known = knownAnnotations();
        if (std::find(known.begin(), known.end(), a.name) != known.end() && !out.anyKnown) {
          out.anyKnown = true;
          out.firstKnownColumn = a.column;
          out.firstKnownName = a.name;
        }
        break;
      }
      a.hasArgs = true;
      a.args = comment.substr(k + 1, close - k - 1);
      j = close + 1;
    }
    raw.push_back(std::move(a));
    i = j - 1;
  }

  std::set<std::string> seen;
  UniformAnnotation& h = out.hints;
  for (const auto& a : raw) {
    const auto& known = knownAnnotations();
    if (std::find(known.begin(), known.end(), a.name) == known.end()) {
      warnings.push_back(
          warning(ref.file, ref.line, a.column, "unknown annotation @" + a.name + "; known: " + knownList()));
      continue;
    }
    if (!out.anyKnown) {
      out.anyKnown = true;
      out.firstKnownColumn = a.column;
      out.firstKnownName = a.name;
    }
    if (!seen.insert(a.name).second) {
      warnings.push_back(
          warning(ref.file, ref.line, a.column, "@" + a.name + " is given more than once; the last one counts"));
    }
    const bool flag = a.name == "log" || a.name == "color" || a.name == "drag" || a.name == "hidden";
    if (flag) {
      if (a.hasArgs) {
        warnings.push_back(warning(ref.file, ref.line, a.column,
                                   "@" + a.name + " takes no arguments; (" + a.args + ") ignored"));
      }
      if (a.name == "log") h.log = true;
      if (a.name == "color") { h.color = true; out.colorColumn = a.column; }
      if (a.name == "drag") h.drag = true;
      if (a.name == "hidden") h.hidden = true;
      continue;
    }
    if (a.name == "group" || a.name == "label") {
      const auto text = trim(a.args);
      if (!a.hasArgs || text.empty()) {
        warnings.push_back(warning(ref.file, ref.line, a.column,
                                   "@" + a.name + " needs a text in parentheses, e.g. @" + a.name +
                                       (a.name == "group" ? "(Height field)" : "(Amplitude)") + "; ignored"));
        continue;
      }
      (a.name == "group" ? h.group : h.label) = std::string(text);
      continue;
    }
    if (!a.hasArgs) {
      const char* example = a.name == "range" ? "@range(0, 1)" : a.name == "step" ? "@step(0.01)" : "@default(0.5)";
      warnings.push_back(warning(ref.file, ref.line, a.column,
                                 "@" + a.name + " needs values in parentheses, e.g. " + example + "; ignored"));
      continue;
    }
    auto values = numbers(a, ref, warnings);
    if (!values) continue;
    if (a.name == "range") {
      if (values->size() != 2) {
        warnings.push_back(warning(ref.file, ref.line, a.column,
                                   "@range takes 2 numbers (min, max), got " + std::to_string(values->size()) +
                                       "; ignored"));
      } else if (!((*values)[0] < (*values)[1])) {
        warnings.push_back(warning(ref.file, ref.line, a.column,
                                   "@range(" + a.args + "): min must be less than max; ignored"));
      } else {
        h.range = std::pair((*values)[0], (*values)[1]);
      }
    } else if (a.name == "step") {
      if (values->size() != 1) {
        warnings.push_back(warning(ref.file, ref.line, a.column,
                                   "@step takes 1 number, got " + std::to_string(values->size()) + "; ignored"));
      } else if (!((*values)[0] > 0)) {
        warnings.push_back(warning(ref.file, ref.line, a.column, "@step(" + a.args + ") must be positive; ignored"));
      } else {
        h.step = (*values)[0];
      }
    } else {  // default
      h.defaultValue = std::move(*values);
      out.defaultColumn = a.column;
    }
  }
  if (h.log && !(h.range && h.range->first > 0)) {
    int column = 0;
    for (const auto& a : raw) {
      if (a.name == "log") column = a.column;
    }
    warnings.push_back(warning(ref.file, ref.line, column,
                               h.range ? "@log needs a @range with min > 0; the slider stays linear"
                                       : "@log needs a @range(min, max) with min > 0; ignored"));
    h.log = false;
  }
  return out;
}

bool sameHints(const UniformAnnotation& a, const UniformAnnotation& b) {
  return a.range == b.range && a.defaultValue == b.defaultValue && a.step == b.step && a.log == b.log &&
         a.color == b.color && a.drag == b.drag && a.hidden == b.hidden && a.group == b.group && a.label == b.label;
}

void copyHints(UniformAnnotation& to, const UniformAnnotation& from) {
  to.range = from.range;
  to.defaultValue = from.defaultValue;
  to.step = from.step;
  to.log = from.log;
  to.color = from.color;
  to.drag = from.drag;
  to.hidden = from.hidden;
  to.group = from.group;
  to.label = from.label;
}

std::string where(const UniformAnnotation& a) { return a.file + ":" + std::to_string(a.line); }

// Adds one declaration (with its hints) to the scan.
void addUniform(AnnotationScan& scan, const std::string& name, UniformAnnotation u) {
  auto it = scan.byName.find(name);
  if (it == scan.byName.end()) {
    u.order = int(scan.byName.size());
    scan.byName.emplace(name, std::move(u));
    return;
  }
  UniformAnnotation& first = it->second;
  if (!u.annotated()) return;
  if (!first.annotated()) {
    copyHints(first, u);
  } else if (!sameHints(first, u)) {
    scan.warnings.push_back(warning(u.file, u.line, 0,
                                    name + " is annotated differently in " + where(first) +
                                        "; the annotations there count"));
  }
}

AnnotationScan scanUnit(const std::vector<LineRef>& lines) {
  AnnotationScan scan;
  const auto clean = stripComments(lines);
  const auto declarations = findDeclarations(tokenize(clean));

  std::map<std::size_t, LineAnnotations> parsed;  // by line index, parsed once
  for (const auto& d : declarations) {
    const LineRef& ref = lines[d.line];
    auto p = parsed.find(d.line);
    if (p == parsed.end()) {
      p = parsed.emplace(d.line, parseComment(clean[d.line].comment, clean[d.line].commentColumn, ref, scan.warnings))
              .first;
    }
    UniformAnnotation u = p->second.hints;
    u.file = ref.file;
    u.line = ref.line;
    u.declaredType = d.type;
    u.arraySize = d.arraySize;

    const int components = componentsOfTypeName(d.type);
    if (!u.defaultValue.empty() && components > 0) {
      const int n = int(u.defaultValue.size());
      const bool fits = n == 1 || n == components || (d.arraySize > 1 && n == components * d.arraySize);
      if (!fits) {
        std::string takes = "1 or " + std::to_string(components);
        if (d.arraySize > 1) takes += " or " + std::to_string(components * d.arraySize);
        scan.warnings.push_back(warning(ref.file, ref.line, p->second.defaultColumn,
                                        "@default for " + d.type + " " + d.name + " takes " + takes +
                                            " values, got " + std::to_string(n) + "; ignored"));
        u.defaultValue.clear();
      }
    }
    if (u.color && d.type != "vec3" && d.type != "vec4") {
      scan.warnings.push_back(warning(ref.file, ref.line, p->second.colorColumn,
                                      "@color needs a vec3 or vec4; " + d.name + " is " + d.type + "; ignored"));
      u.color = false;
    }
    addUniform(scan, d.name, std::move(u));
  }

  for (std::size_t l = 0; l < clean.size(); ++l) {
    if (parsed.count(l) || clean[l].comment.empty()) continue;
    std::vector<Diagnostic> ignored;
    const auto a = parseComment(clean[l].comment, clean[l].commentColumn, lines[l], ignored);
    if (!a.anyKnown) continue;
    scan.warnings.push_back(warning(lines[l].file, lines[l].line, a.firstKnownColumn,
                                    "@" + a.firstKnownName +
                                        " belongs on the line that declares a uniform, and this line declares "
                                        "none; ignored"));
  }
  return scan;
}

std::vector<LineRef> splitLines(const std::string& file, std::string_view text) {
  std::vector<LineRef> out;
  int number = 1;
  std::size_t start = 0;
  while (start < text.size()) {
    const auto nl = text.find('\n', start);
    const auto end = nl == std::string_view::npos ? text.size() : nl;
    out.push_back({file, number++, text.substr(start, end - start)});
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return out;
}

}  // namespace

bool UniformAnnotation::annotated() const {
  return range || !defaultValue.empty() || step || log || color || drag || hidden || !group.empty() || !label.empty();
}

const UniformAnnotation* AnnotationScan::find(const std::string& name) const {
  auto it = byName.find(name);
  return it == byName.end() ? nullptr : &it->second;
}

const std::vector<std::string>& knownAnnotations() {
  static const std::vector<std::string> names = {"range", "default", "step",   "log",  "color",
                                                 "drag",  "hidden",  "group", "label"};
  return names;
}

int componentsOfTypeName(std::string_view type) {
  if (type == "float" || type == "int" || type == "uint" || type == "bool" || type == "double") return 1;
  if (type.starts_with("sampler") || type.starts_with("isampler") || type.starts_with("usampler")) return 1;
  auto digit = [](char c) { return c >= '2' && c <= '4' ? c - '0' : 0; };
  for (std::string_view prefix : {"vec", "ivec", "uvec", "bvec", "dvec"}) {
    if (type.size() == prefix.size() + 1 && type.starts_with(prefix)) return digit(type.back());
  }
  for (std::string_view prefix : {"mat", "dmat"}) {
    if (!type.starts_with(prefix)) continue;
    const auto rest = type.substr(prefix.size());
    if (rest.size() == 1) return digit(rest[0]) * digit(rest[0]);
    if (rest.size() == 3 && rest[1] == 'x') return digit(rest[0]) * digit(rest[2]);
  }
  return 0;
}

std::optional<double> parseNumber(std::string_view text) {
  text = trim(text);
  if (text == "true") return 1.0;
  if (text == "false") return 0.0;
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty() || text.front() == '+') return std::nullopt;
  double v = 0.0;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

AnnotationScan scanAnnotations(const std::vector<std::pair<std::string, std::string>>& files) {
  AnnotationScan scan;
  for (const auto& [file, text] : files) mergeScans(scan, scanUnit(splitLines(file, text)));
  return scan;
}

AnnotationScan scanExpandedSource(const ExpandedSource& e) {
  std::string joined;
  for (const auto& s : e.strings) joined += s;
  auto lines = splitLines("", joined);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < e.lines.size() && e.lines[i].string < e.stringFiles.size()) {
      lines[i].file = e.stringFiles[e.lines[i].string];
      lines[i].line = e.lines[i].line;
    } else if (!e.stringFiles.empty()) {
      lines[i].file = e.stringFiles.front();
    }
  }
  return scanUnit(lines);
}

AnnotationScan scanFiles(const std::vector<std::filesystem::path>& files,
                         const std::function<Result<std::string>(const std::filesystem::path&)>& read) {
  AnnotationScan scan;
  for (const auto& file : files) {
    auto text = read(file);
    if (!text) {
      scan.warnings.push_back(warning(file.string(), 0, 0, "annotations not read: " + text.error()));
      continue;
    }
    mergeScans(scan, scanUnit(splitLines(file.string(), *text)));
  }
  return scan;
}

void mergeScans(AnnotationScan& a, const AnnotationScan& b) {
  std::vector<std::pair<std::string, UniformAnnotation>> ordered(b.byName.begin(), b.byName.end());
  std::sort(ordered.begin(), ordered.end(), [](const auto& x, const auto& y) { return x.second.order < y.second.order; });
  for (auto& [name, u] : ordered) addUniform(a, name, u);
  a.warnings.insert(a.warnings.end(), b.warnings.begin(), b.warnings.end());
}

}  // namespace ps::live
