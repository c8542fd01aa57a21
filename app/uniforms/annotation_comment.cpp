#include "uniforms/annotation_comment.h"

#include <algorithm>
#include <optional>
#include <set>
#include <string_view>

#include "uniforms/texture_annotations.h"

namespace ps::live::glsl {

namespace {

// An annotation as written in a comment.
struct RawAnnotation {
  std::string name;
  bool hasArgs = false;
  std::string args;
  int column = 0;  // of the '@'
};

// Where the warnings of one line go.
struct Warnings {
  const LineRef& ref;
  std::vector<Diagnostic>& out;
  void at(int column, std::string message) const {
    out.push_back(warning(ref.file, ref.line, column, std::move(message)));
  }
};

bool isKnown(const std::string& name) {
  const auto& known = knownAnnotations();
  return std::find(known.begin(), known.end(), name) != known.end();
}

void noteKnown(LineAnnotations& out, const RawAnnotation& a) {
  if (out.anyKnown) return;
  out.anyKnown = true;
  out.firstKnownColumn = a.column;
  out.firstKnownName = a.name;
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
std::optional<std::vector<double>> numbers(const RawAnnotation& a, const Warnings& warn) {
  std::vector<double> out;
  for (auto part : splitArgs(a.args)) {
    auto v = parseNumber(part);
    if (!v) {
      warn.at(a.column, "@" + a.name + "(" + a.args + "): " +
                            (part.empty() ? std::string("a value is missing")
                                          : "'" + std::string(part) + "' is not a number") +
                            "; ignored");
      return std::nullopt;
    }
    out.push_back(*v);
  }
  return out;
}

// Every `@name` and `@name(args)` in the comment, in order. An unclosed '('
// ends the reading there, with a warning.
std::vector<RawAnnotation> readRaw(const std::string& comment, int commentColumn, LineAnnotations& out,
                                   const Warnings& warn) {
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
        warn.at(a.column,
                "@" + a.name + std::string(trim(std::string_view(comment).substr(k))) + " has no closing ')'; ignored");
        if (isKnown(a.name)) noteKnown(out, a);
        break;
      }
      a.hasArgs = true;
      a.args = comment.substr(k + 1, close - k - 1);
      j = close + 1;
    }
    raw.push_back(std::move(a));
    i = j - 1;
  }
  return raw;
}

// @range, @step and @default, whose arguments are numbers.
void applyNumbers(const RawAnnotation& a, LineAnnotations& out, const Warnings& warn) {
  if (!a.hasArgs) {
    const char* example = a.name == "range" ? "@range(0, 1)" : a.name == "step" ? "@step(0.01)" : "@default(0.5)";
    warn.at(a.column, "@" + a.name + " needs values in parentheses, e.g. " + example + "; ignored");
    return;
  }
  auto values = numbers(a, warn);
  if (!values) return;
  UniformAnnotation& h = out.hints;
  if (a.name == "range") {
    if (values->size() != 2) {
      warn.at(a.column, "@range takes 2 numbers (min, max), got " + std::to_string(values->size()) + "; ignored");
    } else if (!((*values)[0] < (*values)[1])) {
      warn.at(a.column, "@range(" + a.args + "): min must be less than max; ignored");
    } else {
      h.range = std::pair((*values)[0], (*values)[1]);
    }
  } else if (a.name == "step") {
    if (values->size() != 1) {
      warn.at(a.column, "@step takes 1 number, got " + std::to_string(values->size()) + "; ignored");
    } else if (!((*values)[0] > 0)) {
      warn.at(a.column, "@step(" + a.args + ") must be positive; ignored");
    } else {
      h.step = (*values)[0];
    }
  } else {  // default
    h.defaultValue = std::move(*values);
    out.defaultColumn = a.column;
  }
}

void apply(const RawAnnotation& a, LineAnnotations& out, const Warnings& warn) {
  UniformAnnotation& h = out.hints;
  if (isTextureAnnotation(a.name)) {
    if (out.textureColumn == 0) out.textureColumn = a.column;
    if (auto problem = applyTextureAnnotation(a.name, a.hasArgs, a.args, h); !problem.empty()) warn.at(a.column, problem);
    return;
  }
  const bool flag = a.name == "log" || a.name == "color" || a.name == "drag" || a.name == "hidden";
  if (flag) {
    if (a.hasArgs) warn.at(a.column, "@" + a.name + " takes no arguments; (" + a.args + ") ignored");
    if (a.name == "log") h.log = true;
    if (a.name == "color") {
      h.color = true;
      out.colorColumn = a.column;
    }
    if (a.name == "drag") h.drag = true;
    if (a.name == "hidden") h.hidden = true;
    return;
  }
  if (a.name == "group" || a.name == "label") {
    const auto text = trim(a.args);
    if (!a.hasArgs || text.empty()) {
      warn.at(a.column, "@" + a.name + " needs a text in parentheses, e.g. @" + a.name +
                            (a.name == "group" ? "(Height field)" : "(Amplitude)") + "; ignored");
      return;
    }
    (a.name == "group" ? h.group : h.label) = std::string(text);
    return;
  }
  applyNumbers(a, out, warn);
}

}  // namespace

Diagnostic warning(const std::string& file, int line, int column, std::string message) {
  return Diagnostic{Severity::Warning, file, line, column, std::move(message)};
}

LineAnnotations parseComment(const std::string& comment, int commentColumn, const LineRef& ref,
                             std::vector<Diagnostic>& warnings) {
  const Warnings warn{ref, warnings};
  LineAnnotations out;
  const std::vector<RawAnnotation> raw = readRaw(comment, commentColumn, out, warn);
  std::set<std::string> seen;
  for (const auto& a : raw) {
    if (!isKnown(a.name)) {
      warn.at(a.column, "unknown annotation @" + a.name + "; known: " + knownList());
      continue;
    }
    noteKnown(out, a);
    if (!seen.insert(a.name).second) warn.at(a.column, "@" + a.name + " is given more than once; the last one counts");
    apply(a, out, warn);
  }
  UniformAnnotation& h = out.hints;
  if (h.log && !(h.range && h.range->first > 0)) {
    int column = 0;
    for (const auto& a : raw) {
      if (a.name == "log") column = a.column;
    }
    warn.at(column, h.range ? "@log needs a @range with min > 0; the slider stays linear"
                            : "@log needs a @range(min, max) with min > 0; ignored");
    h.log = false;
  }
  return out;
}

}  // namespace ps::live::glsl
