#pragma once
// Turning a driver's compile log into diagnostics tied to files and lines.
// Drivers word their logs differently:
//   Mesa:                     0:12(3): error: syntax error, unexpected ...
//   NVIDIA:                   0(12) : error C0000: syntax error ...
//   AMD, Intel, Apple, glslang: ERROR: 0:12: 'x' : undeclared identifier
// The leading number is the source-string index, which maps to a file.
#include <string>
#include <string_view>
#include <vector>

namespace ps::live {

enum class Severity { Error, Warning, Note };

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;  // empty when the driver named no source string
  int line = 0;      // 1-based; 0 when the driver gave none
  int column = 0;    // 1-based; 0 when the driver gave none
  std::string message;  // may span lines: a list the driver gave belongs to its head
};

// sourceNames[i] names source string i. Lines the parser does not recognise
// become diagnostics with no line, carrying the raw text, so nothing the
// driver said is ever dropped.
std::vector<Diagnostic> parseDriverLog(std::string_view log, const std::vector<std::string>& sourceNames);

// A link log: parseDriverLog without source names, and without the
// repetition Mesa 22.3's linker adds (the same warning once per pass, each
// followed by a line that starts with its period).
std::vector<Diagnostic> parseLinkLog(std::string_view log);

// "shaders/phong.frag:12:3: error: syntax error", the form editors and
// terminals recognise as a location.
std::string formatDiagnostic(const Diagnostic& d);

const char* severityName(Severity s);

}  // namespace ps::live
