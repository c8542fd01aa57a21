#pragma once
// Builds a program from a vertex and a fragment shader file. A failed build
// is an ordinary outcome, reported in words with file and line, not an error
// path: the caller decides whether to keep an older program on screen.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gl/program.h"
#include "shader/diagnostics.h"
#include "shader/driver_log_memory.h"
#include "shader/loop_guard.h"
#include "shader/shader_source.h"

namespace ps::live {

struct ProgramSources {
  std::filesystem::path vertex;
  std::filesystem::path fragment;
  // Reads every shader file, root or included; empty: readTextFileAs(path,
  // "GLSL text"). A render from a stranger's image record passes one that
  // refuses files outside the folders it may read.
  FileReader read = {};
  // When set, every loop gets the loop guard (shader/loop_guard.h). A stage
  // the guard cannot rewrite, or whose rewritten text does not compile, is
  // built as written; BuildOutcome::guardNotes says so.
  std::optional<LoopGuardOptions> loopGuard = {};
  // Where the driver's logs are kept (shader/driver_log_memory.h), so that a
  // shader the driver's cache skips still shows its warnings; null where the
  // cache is off (the tests) or nobody keeps them.
  DriverLogMemory* driverLogs = nullptr;
};

struct BuildOutcome {
  std::optional<gl::Program> program;  // set on success only
  std::vector<Diagnostic> diagnostics; // warnings too, on success
  std::string rawLog;                  // every driver log, labelled by stage
  double compileLinkMs = 0.0;
  // Every file read for this build, shader files first: what to watch.
  std::vector<std::filesystem::path> dependencies;
  // The text each stage was compiled from, includes expanded: vertex, then
  // fragment, leaving out a stage whose files could not be read. Whatever
  // else reads the shaders (the annotation scan) reads this, so a build
  // reads each file once.
  std::vector<ExpandedSource> expanded;
  // With a loop guard: the loops it guards, vertex stage first; the
  // program's counter k belongs to guardedLoops[k] (the last counter is
  // shared by the loops from there on).
  std::vector<GuardedLoop> guardedLoops;
  // With a loop guard: a line for each stage built without it, and why.
  std::vector<std::string> guardNotes;

  bool ok() const { return program.has_value(); }
  // The diagnostics, one per line, ready for a terminal.
  std::string report() const;
};

// extra may add transform-feedback varyings; the contract's attribute
// locations are always bound.
BuildOutcome buildProgram(const ProgramSources& sources, const gl::LinkOptions& extra = {});

// True when the current context can run a reporting loop guard (GL 4.3, or
// GL_ARB_shader_storage_buffer_object, with storage blocks in both stages).
bool loopGuardCanReport();

// The same from source text, for tests and for the built-in fallback program.
BuildOutcome buildProgramFromText(const std::string& vertexText, const std::string& vertexName,
                                  const std::string& fragmentText, const std::string& fragmentName,
                                  const gl::LinkOptions& extra = {});

}  // namespace ps::live
