#pragma once
// The loop guard: a shader being typed often holds an endless loop for a
// moment (`i < n` with n still 0, a `while (true)` before its `break`), and
// an endless loop freezes the process on llvmpipe and the desktop on a GPU.
// So a build may rewrite each stage before the driver sees it: every loop
// body starts with
//
//   if (++psLoopGuard_ > N) { psLoopGuardHit_(ID); break; }
//
// one counter per shader invocation for all loops together, so that loops
// nested in loops, or 256 loops in a row, also end after N iterations in all.
// A single-statement body is wrapped in braces; a do-while's `while` is left
// alone. The counter and psLoopGuardHit_ are declared before the first
// declaration of the root file; where the context can write a shader storage
// buffer, psLoopGuardHit_ counts the loop's firings there, so the program
// can say which loop it stopped.
//
// Line numbers stay the user's: text that is a line of its own (the
// declarations, an #extension) is followed by the #line that restores the
// numbering, and the guards go inside existing lines. Columns after a guard
// on its line move, and not by the guard's length (Mesa 22.3 counts 59
// columns for the 60 bytes of a guard), so a message on such a line is
// taken from a compile of the text as written (hasGuardOnLine).
//
// Pure text processing, like shader_source.h: no GL here.
#include <cstddef>
#include <string>
#include <vector>

#include "shader/diagnostics.h"
#include "shader/shader_source.h"

namespace ps::live {

// The binding point of the buffer psLoopGuardHit_ writes to.
inline constexpr int kLoopGuardBinding = 7;
// The buffer holds this many counters, one per loop; later loops share the
// last.
inline constexpr int kMaxReportedLoops = 256;

struct LoopGuardOptions {
  // Iterations of all loops together, per invocation, before the guard
  // breaks out. Mesa caps each loop at 65535 on its own; the same figure for
  // all loops keeps every shader that llvmpipe runs to its end unchanged.
  int maxIterations = 65536;
  // Count firings in a storage buffer at kLoopGuardBinding (needs GLSL 4.30
  // or GL_ARB_shader_storage_buffer_object); false: break without telling.
  bool report = true;
  // ID of this stage's first loop: the vertex stage's loops come first and
  // the fragment stage's after them, in one buffer.
  int firstId = 0;
};

struct GuardedLoop {
  std::string file;  // the file the loop's keyword is in
  int line = 0;      // 1-based line there
};

// Where a guard went into a line: `length` bytes before column `column`
// (1-based) of expanded line `expandedLine`.
struct GuardShift {
  int expandedLine = 0;
  int column = 0;
  int length = 0;
};

struct GuardedSource {
  // For glShaderSource; the same count as the input's strings.
  std::vector<std::string> strings;
  std::vector<GuardedLoop> loops;  // loops[i] has ID firstId + i
  std::vector<GuardShift> shifts;
  // False when the stage was left as it was: an ES or pre-1.30 shader
  // (their initialised globals and `break` rules differ), no loop at all,
  // or no place found for the declarations. `why` says which.
  bool guarded = false;
  std::string why;
};

GuardedSource guardLoops(const ExpandedSource& source, const LoopGuardOptions& options);

// True when a guard went into expanded line `line`.
bool hasGuardOnLine(const GuardedSource& guarded, int line);

}  // namespace ps::live
