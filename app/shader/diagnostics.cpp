#include "shader/diagnostics.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <optional>

namespace ps::live {

namespace {

// A tiny cursor over one log line; the formats are regular enough that a
// hand-written scanner is clearer than three regular expressions.
struct Cursor {
  std::string_view s;
  bool eat(std::string_view prefix) {
    skipSpaces();
    if (s.substr(0, prefix.size()) != prefix) return false;
    s.remove_prefix(prefix.size());
    return true;
  }
  // Digits only: drivers never print signs, and a negative "line" would
  // point somewhere real when formatted.
  std::optional<int> number() {
    skipSpaces();
    if (s.empty() || s.front() < '0' || s.front() > '9') return std::nullopt;
    int value = 0;
    auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end == s.data()) return std::nullopt;
    s.remove_prefix(std::size_t(end - s.data()));
    return value;
  }
  void skipSpaces() {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  }
};

struct Location {
  int source = -1;
  int line = 0;
  int column = 0;
};

std::optional<Severity> severityWord(Cursor& c) {
  for (auto [word, sev] : {std::pair{"error", Severity::Error}, {"ERROR", Severity::Error},
                           {"warning", Severity::Warning}, {"WARNING", Severity::Warning},
                           {"info", Severity::Note}, {"INFO", Severity::Note}}) {
    if (c.eat(word)) return sev;
  }
  return std::nullopt;
}

// "0:12(3):" (Mesa) or "0(12) :" (NVIDIA) or "0:12:" (the ERROR: form).
std::optional<Location> location(Cursor& c) {
  Location loc;
  auto source = c.number();
  if (!source) return std::nullopt;
  loc.source = *source;
  if (c.eat("(")) {
    auto line = c.number();
    if (!line || !c.eat(")") || !c.eat(":")) return std::nullopt;
    loc.line = *line;
    return loc;
  }
  if (!c.eat(":")) return std::nullopt;
  auto line = c.number();
  if (!line) return std::nullopt;
  loc.line = *line;
  if (c.eat("(")) {
    auto column = c.number();
    if (!column || !c.eat(")")) return std::nullopt;
    loc.column = *column;
  }
  if (!c.eat(":")) return std::nullopt;
  return loc;
}

std::string trimmed(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

struct ParsedLine {
  Diagnostic diagnostic;
  bool continuation = false;  // indented text at the place of the line before
};

std::optional<ParsedLine> parseLine(std::string_view line, const std::vector<std::string>& names) {
  Cursor c{line};
  Diagnostic d;
  std::optional<Location> loc;
  if (auto sev = severityWord(c); sev && c.eat(":")) {  // ERROR: 0:12: message
    d.severity = *sev;
    const Cursor afterSeverity = c;
    loc = location(c);
    if (!loc) {  // "error: ..." with no place, as link logs often say
      d.message = trimmed(afterSeverity.s);
      return ParsedLine{std::move(d), false};
    }
  } else {
    c = Cursor{line};
    loc = location(c);  // Mesa or NVIDIA: the location comes first
    if (!loc) return std::nullopt;
    auto word = severityWord(c);
    if (!word) return std::nullopt;
    d.severity = *word;
    // NVIDIA adds a code ("error C0000:"); Mesa goes straight to ':'.
    while (!c.s.empty() && c.s.front() != ':') c.s.remove_prefix(1);
    if (!c.eat(":")) return std::nullopt;
  }
  if (!loc) return std::nullopt;
  d.line = loc->line;
  d.column = loc->column;
  if (loc->source >= 0 && std::size_t(loc->source) < names.size()) d.file = names[std::size_t(loc->source)];
  // Mesa writes a list (overload candidates, ...) as more lines at the same
  // place whose text is indented; remember that so they join their head.
  const bool continuation = c.s.size() > 1 && c.s[0] == ' ' && c.s[1] == ' ';
  d.message = trimmed(c.s);
  return ParsedLine{std::move(d), continuation};
}

}  // namespace

std::vector<Diagnostic> parseDriverLog(std::string_view log, const std::vector<std::string>& sourceNames) {
  std::vector<Diagnostic> out;
  while (!log.empty()) {
    const std::size_t end = log.find('\n');
    std::string_view line = log.substr(0, end);
    log.remove_prefix(end == std::string_view::npos ? log.size() : end + 1);
    if (trimmed(line).empty()) continue;
    if (auto parsed = parseLine(line, sourceNames)) {
      Diagnostic& d = parsed->diagnostic;
      const bool joins = parsed->continuation && !out.empty() && out.back().file == d.file &&
                         out.back().line == d.line && out.back().severity == d.severity;
      if (joins) {
        out.back().message += "\n    " + d.message;
      } else {
        out.push_back(std::move(d));
      }
    } else {
      Diagnostic raw;
      raw.severity = Severity::Note;
      raw.message = trimmed(line);
      out.push_back(std::move(raw));
    }
  }
  return out;
}

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Error: return "error";
    case Severity::Warning: return "warning";
    case Severity::Note: return "note";
  }
  return "note";
}

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out;
  if (!d.file.empty()) {
    out += d.file;
    if (d.line > 0) out += ":" + std::to_string(d.line);
    if (d.column > 0) out += ":" + std::to_string(d.column);
    out += ": ";
  }
  out += severityName(d.severity);
  out += ": ";
  out += d.message;
  return out;
}

std::vector<Diagnostic> parseLinkLog(std::string_view log) {
  std::vector<Diagnostic> out;
  for (Diagnostic& d : parseDriverLog(log, {})) {
    // Mesa 22.3's linker ends a warning with a period at the start of the
    // next line (".warning: ..." or a lone "."), which belongs to the
    // message before, whole without it.
    if (d.severity == Severity::Note && d.line == 0 && d.message.starts_with(".")) {
      if (d.message == ".") continue;
      auto again = parseDriverLog(std::string_view(d.message).substr(1), {});
      if (again.size() == 1) d = std::move(again.front());
    }
    // The same linker repeats a warning once per pass over the stages.
    const auto same = [&d](const Diagnostic& e) {
      return e.severity == d.severity && e.file == d.file && e.line == d.line && e.column == d.column &&
             e.message == d.message;
    };
    if (std::none_of(out.begin(), out.end(), same)) out.push_back(std::move(d));
  }
  return out;
}

}  // namespace ps::live
