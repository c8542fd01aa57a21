#pragma once
// `#include "file"` for shaders, done before the driver sees the text, so that
// the driver's diagnostics still point into the right file and line.
//
// The root file and every file it includes become separate source strings for
// glShaderSource: a file is cut at each of its #include lines (which become
// empty lines), and every piece after the first starts with a `#line L S`
// directive, S being the piece's own index in `strings`.
//
// L is NOT the line in the file: it is the piece's line in the expanded text
// (all strings joined), so every line of the expanded shader has a number of
// its own. That is because drivers do not reliably report S: Mesa (22.3.6,
// llvmpipe, tests/gl/test_driver_logs.cpp) keeps the line from `#line` but
// reports source string 0 for most diagnostics (undeclared identifiers,
// uninitialised-variable warnings, ...), so "S:L" with L the line in the file
// would name the wrong file. With unique line numbers the line alone says
// where a diagnostic belongs, whatever S the driver printed:
//
//   auto diagnostics = mapDiagnostics(parseDriverLog(log, e.stringFiles), e);
//   // or parseExpandedLog(log, e)
//
// Pure text processing: no GL, no file system access of its own (the caller
// passes the reader; the app uses live::readTextFileAs, which refuses binary files).
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "base/result.h"
#include "shader/diagnostics.h"

namespace ps::live {

using FileReader = std::function<Result<std::string>(const std::filesystem::path&)>;

// Where one line of the expanded text came from.
struct SourceLine {
  std::size_t string = 0;  // index into strings and stringFiles
  int line = 0;            // 1-based line in that file; 0 for a #line of ours
};

struct ExpandedSource {
  // For glShaderSource, one entry per source string. Line endings are "\n";
  // every string ends with one.
  std::vector<std::string> strings;
  // stringFiles[i] names the file that source string i comes from: the root
  // exactly as passed in, an included file as its path joined to the
  // including file's directory and made lexically normal. A file appears
  // once per piece (the root before and after each #include, ...).
  std::vector<std::string> stringFiles;
  // Every file read, root first, each once: what a watcher should watch.
  // Includes a file that contributed no string (an empty file).
  std::vector<std::filesystem::path> dependencies;
  // lines[L - 1] is where line L of the expanded text (strings joined) came
  // from; the driver reports these L.
  std::vector<SourceLine> lines;
  // From the root's #version (110, the GLSL default, when it has none).
  int glslVersion = 110;
  bool glslEs = false;  // "#version 300 es" and the like, or "#version 100"
};

struct IncludeLimits {
  int maxDepth = 32;                      // root = 0, its includes = 1, ...
  std::size_t maxTotalBytes = 8u << 20;   // all strings together
  std::size_t maxStrings = 4096;          // source strings
};

// Reads `root` and, recursively, what it includes. Include paths are relative
// to the including file's directory. Only `#include "name"` with nothing but
// spaces or tabs before the '#' counts (spaces may follow the '#'); lines that
// start inside a /* */ comment are skipped. Errors, each with the place
// where it can be fixed:
//   shaders/phong.frag:3: #include expects "file"
//   shaders/phong.frag:3: cannot include "common.glsl": <why the read failed>
//   include cycle: a.glsl -> b.glsl -> a.glsl (b.glsl line 2)
//   a.glsl:4: includes nested deeper than 32 levels: root -> a.glsl -> ...
//   a.glsl:1: #version belongs in the root shader only
//   root.frag:6: #version must come before any #include
//   a.glsl:7: the expanded shader is larger than 8388608 bytes (or: more than 4096 source strings)
// A failure to read the root itself is the reader's own message.
Result<ExpandedSource> expandIncludes(const std::filesystem::path& root, const FileReader& read,
                                      const IncludeLimits& limits = {});

// The same for a root whose text is already in hand (a file being edited, a
// built-in shader); `rootName` gives its name and the directory its includes
// are relative to. The reader is called for included files only.
Result<ExpandedSource> expandIncludesInText(const std::string& rootText, const std::filesystem::path& rootName,
                                            const FileReader& read, const IncludeLimits& limits = {});

// What `#line L S` means changed in GLSL 3.30. GLSL 1.10-1.50, section 3.3:
// "After processing this directive (including its new-line), the
// implementation will behave as if it is compiling at line number line+1";
// from GLSL 3.30 (and in GLSL ES) it is "at line number line". True when the
// line after `#line L` is line L.
bool lineDirectiveNamesNextLine(int glslVersion, bool es);

// "#line L S\n" that makes the line after it line `nextLine` of source string
// `sourceString`, for the given language version (L = nextLine - 1 before
// GLSL 3.30).
std::string lineDirective(int nextLine, int sourceString, int glslVersion, bool es);

// Puts each located diagnostic of a compile log of `e` at its file and line,
// from its line number alone (the file parseDriverLog took from the source
// string number is replaced). A line on one of the directives expandIncludes
// added goes to the next real line; a line past the end (an error at end of
// input) to the last one. Diagnostics without a line are left as they are.
std::vector<Diagnostic> mapDiagnostics(std::vector<Diagnostic> diagnostics, const ExpandedSource& e);

// mapDiagnostics(parseDriverLog(log, e.stringFiles), e).
std::vector<Diagnostic> parseExpandedLog(std::string_view log, const ExpandedSource& e);

}  // namespace ps::live
