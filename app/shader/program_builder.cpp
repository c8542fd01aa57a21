#include "shader/program_builder.h"

#include <algorithm>
#include <charconv>
#include <chrono>

#include "gl/loader.h"
#include "shader/legacy_builtins.h"
#include "shader/shader_source.h"
#include "shader/tile_origin.h"
#include "watch/text_file.h"
#include "render/shader_contract.h"

namespace ps::live {

namespace {

// Every shader file, root or included, is read through this, so a binary
// file given as a shader is named as one rather than failing to parse.
Result<std::string> readGlslFile(const std::filesystem::path& path) { return readTextFileAs(path, "GLSL text"); }

gl::LinkOptions withContractAttributes(gl::LinkOptions options) {
  options.attributeLocations.clear();
  for (const auto& a : render::contractAttributes()) {
    options.attributeLocations.emplace_back(std::string(a.name), a.location);
  }
  return options;
}

// expandIncludes says "file:line: what"; split that so the log can point at
// the line. A message without a location is kept whole.
Diagnostic includeError(const std::string& message, const std::string& fallbackFile) {
  Diagnostic d{Severity::Error, fallbackFile, 0, 0, message};
  for (std::size_t colon = message.find(':'); colon != std::string::npos; colon = message.find(':', colon + 1)) {
    int line = 0;
    const char* begin = message.data() + colon + 1;
    const char* end = message.data() + message.size();
    auto [next, ec] = std::from_chars(begin, end, line);
    if (ec == std::errc() && next != begin && next < end && *next == ':' && line > 0) {
      d.file = message.substr(0, colon);
      d.line = line;
      d.message = message.substr(std::size_t(next - message.data()) + 1);
      if (!d.message.empty() && d.message.front() == ' ') d.message.erase(0, 1);
      break;
    }
  }
  return d;
}

void addDependencies(std::vector<std::filesystem::path>& into, const std::vector<std::filesystem::path>& more) {
  for (const auto& p : more) {
    if (std::find(into.begin(), into.end(), p) == into.end()) into.push_back(p);
  }
}

// The driver's log of a compile or link that succeeded, through the memory
// of driver logs when there is one (driver_log_memory.h): with Mesa's cache
// on, a text it has seen compiles with an empty log.
struct LogKeeper {
  DriverLogMemory* memory = nullptr;
  std::string driver;  // GL_RENDERER and GL_VERSION, when memory is set

  std::string recall(std::string_view what, const std::vector<std::string>& texts, const std::string& fresh) const {
    return memory ? memory->recall(DriverLogMemory::key(driver, what, texts), fresh) : fresh;
  }
};

LogKeeper logKeeper(DriverLogMemory* memory) {
  if (memory == nullptr) return {};
  const auto text = [](GLenum name) {
    const auto* s = reinterpret_cast<const char*>(glGetString(name));
    return std::string(s ? s : "");
  };
  return {memory, text(GL_RENDERER) + "\n" + text(GL_VERSION)};
}

// A compile whose log goes through the keeper when it succeeds.
gl::Shader::Compiled compileKept(GLenum stage, const std::vector<std::string>& text, const LogKeeper& logs,
                                 std::string_view what) {
  auto compiled = gl::Shader::compile(stage, text);
  if (compiled.ok()) compiled.log = logs.recall(what, text, compiled.log);
  return compiled;
}

// What the driver compiles: a fragment shader's gl_FragCoord counts from the
// whole image's corner in the tiles of a large still (tile_origin.h).
std::vector<std::string> stageText(GLenum stage, const ExpandedSource& source) {
  return stage == GL_FRAGMENT_SHADER ? withTileOrigin(source) : source.strings;
}

// The stage with the loop guard, when it applies and the guarded text
// compiles; nullopt otherwise (with a note when a guard was asked for).
// Its diagnostics are those of the text as the user wrote it.
std::optional<gl::Shader> compileGuarded(GLenum stage, const ExpandedSource& source, const std::string& name,
                                         const LoopGuardOptions& options, const LogKeeper& logs, BuildOutcome& out) {
  LoopGuardOptions stageOptions = options;
  stageOptions.firstId = int(out.guardedLoops.size());
  const GuardedSource guarded = guardLoops(source, stageOptions);
  if (!guarded.guarded) {
    if (guarded.why != "no loop to guard") out.guardNotes.push_back(name + ": no loop guard: " + guarded.why);
    return std::nullopt;
  }
  ExpandedSource rewritten = source;
  rewritten.strings = guarded.strings;
  auto compiled = compileKept(stage, stageText(stage, rewritten), logs, gl::stageName(stage));
  if (!compiled.ok()) {
    // Most often the user's own error; the unguarded build that follows
    // reports it exactly. The note matters only if that build succeeds.
    out.guardNotes.push_back(name + ": no loop guard: the guarded text does not compile");
    return std::nullopt;
  }
  if (!compiled.log.empty()) {
    out.rawLog += std::string(gl::stageName(stage)) + " shader " + name + " (loop guard on):\n" + compiled.log + "\n";
  }
  std::string log = compiled.log;
  const std::vector<Diagnostic> raw = parseDriverLog(log, source.stringFiles);
  if (std::any_of(raw.begin(), raw.end(), [&](const Diagnostic& d) { return hasGuardOnLine(guarded, d.line); })) {
    // The driver's columns on a guarded line are not the user's; the text
    // as written says where (its program is not used).
    log = compileKept(stage, stageText(stage, source), logs, gl::stageName(stage)).log;
  }
  for (auto& d : parseExpandedLog(log, source)) out.diagnostics.push_back(std::move(d));
  out.guardedLoops.insert(out.guardedLoops.end(), guarded.loops.begin(), guarded.loops.end());
  return std::move(compiled.shader);
}

// Compiles one expanded stage, adding its diagnostics; a failed compile with
// a log the parser could not place still yields one error naming the file.
std::optional<gl::Shader> compileStage(GLenum stage, const ExpandedSource& source, const std::string& name,
                                       BuildOutcome& out, const std::optional<LoopGuardOptions>& guard,
                                       const LogKeeper& logs) {
  if (source.strings.empty()) {
    // An empty file: Mesa's only word for it is a syntax error at line 1.
    out.diagnostics.push_back({Severity::Error, name, 0, 0,
                               std::string("the ") + gl::stageName(stage) + " shader is empty; it needs at least a main()"});
    return std::nullopt;
  }
  if (guard) {
    if (auto shader = compileGuarded(stage, source, name, *guard, logs, out)) return shader;
  }
  auto compiled = compileKept(stage, stageText(stage, source), logs, gl::stageName(stage));
  if (!compiled.log.empty()) {
    out.rawLog += std::string(gl::stageName(stage)) + " shader " + name + ":\n" + compiled.log + "\n";
  }
  bool located = false;
  for (auto& d : parseExpandedLog(compiled.log, source)) {
    located = located || (d.severity == Severity::Error && d.line > 0);
    out.diagnostics.push_back(std::move(d));
  }
  if (compiled.ok()) return std::move(compiled.shader);
  // The guard's note said the guarded text failed; this build failing too
  // says the fault is the user's, and its diagnostics say where.
  if (guard && !out.guardNotes.empty() && out.guardNotes.back().starts_with(name + ":")) out.guardNotes.pop_back();
  if (!located) {
    out.diagnostics.push_back({Severity::Error, name, 0, 0,
                               std::string(gl::stageName(stage)) + " shader failed to compile" +
                                   (compiled.log.empty() ? " (the driver gave no log)" : "")});
  }
  return std::nullopt;
}

// The link's key: both stages' text as the user wrote it, whether a loop
// guard rewrote it, and the captured varyings (the attribute locations are
// always the contract's).
std::vector<std::string> linkKeyTexts(const BuildOutcome& out, const gl::LinkOptions& extra) {
  std::vector<std::string> texts;
  for (const ExpandedSource& stage : out.expanded) texts.insert(texts.end(), stage.strings.begin(), stage.strings.end());
  texts.push_back(out.guardedLoops.empty() ? "unguarded" : "guarded " + std::to_string(out.guardedLoops.size()));
  texts.insert(texts.end(), extra.feedbackVaryings.begin(), extra.feedbackVaryings.end());
  return texts;
}

void link(const gl::Shader& vertex, const gl::Shader& fragment, const std::string& pairName,
          const gl::LinkOptions& extra, const LogKeeper& logs, BuildOutcome& out) {
  auto linked = gl::Program::link({&vertex, &fragment}, withContractAttributes(extra));
  if (linked.ok()) linked.log = logs.recall("link", linkKeyTexts(out, extra), linked.log);
  if (!linked.log.empty()) out.rawLog += "link " + pairName + ":\n" + linked.log + "\n";
  for (auto& d : parseLinkLog(linked.log)) {
    // Link messages belong to the pair, not to one file.
    if (d.file.empty()) d.file = pairName;
    out.diagnostics.push_back(std::move(d));
  }
  if (linked.ok()) {
    out.program = std::move(linked.program);
    // The guard's storage block names no binding (that would need GLSL 4.20
    // or another extension); it gets its binding point here.
    if (!out.guardedLoops.empty()) {
      const GLuint block = glGetProgramResourceIndex(out.program->id(), GL_SHADER_STORAGE_BLOCK, "PsLoopGuard_");
      if (block != GL_INVALID_INDEX) glShaderStorageBlockBinding(out.program->id(), block, kLoopGuardBinding);
    }
  } else if (linked.log.empty()) {
    out.diagnostics.push_back({Severity::Error, pairName, 0, 0, "link failed (no log)"});
  }
}

using Expanded = Result<ExpandedSource>;

// One stage into the outcome: its files as dependencies, its expanded text
// (what reflection scans), and its compiled shader; an #include that failed
// is that stage's diagnostic instead.
std::optional<gl::Shader> addStage(GLenum type, const Expanded& stage, const std::string& name, BuildOutcome& out,
                                   const std::optional<LoopGuardOptions>& guard, const LogKeeper& logs) {
  if (!stage) {
    out.diagnostics.push_back(includeError(stage.error(), name));
    return std::nullopt;
  }
  addDependencies(out.dependencies, stage->dependencies);
  out.expanded.push_back(*stage);
  std::optional<gl::Shader> shader = compileStage(type, *stage, name, out, guard, logs);
  // A compatibility-profile context keeps the state those built-ins read
  // (render/fixed_function.h feeds it); only a core one leaves them wrong.
  if (!gl::hasFixedFunctionState())
    for (auto& d : legacyBuiltinWarnings(*stage)) out.diagnostics.push_back(std::move(d));
  return shader;
}

BuildOutcome build(const Expanded& vertex, const std::string& vertexName, const Expanded& fragment,
                   const std::string& fragmentName, const gl::LinkOptions& extra,
                   const std::optional<LoopGuardOptions>& guard = std::nullopt, DriverLogMemory* memory = nullptr) {
  BuildOutcome out;
  const auto start = std::chrono::steady_clock::now();
  const LogKeeper logs = logKeeper(memory);
  // Both stages are tried even when one fails, so one build reports the
  // errors of both files.
  const std::optional<gl::Shader> vs = addStage(GL_VERTEX_SHADER, vertex, vertexName, out, guard, logs);
  const std::optional<gl::Shader> fs = addStage(GL_FRAGMENT_SHADER, fragment, fragmentName, out, guard, logs);
  if (vs && fs) link(*vs, *fs, vertexName + " + " + fragmentName, extra, logs, out);
  for (const std::string& note : out.guardNotes) out.diagnostics.push_back({Severity::Note, "", 0, 0, note});
  out.compileLinkMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace

std::string BuildOutcome::report() const {
  std::string out;
  for (const auto& d : diagnostics) out += formatDiagnostic(d) + "\n";
  return out;
}

BuildOutcome buildProgramFromText(const std::string& vertexText, const std::string& vertexName,
                                  const std::string& fragmentText, const std::string& fragmentName,
                                  const gl::LinkOptions& extra) {
  return build(expandIncludesInText(vertexText, vertexName, readGlslFile), vertexName,
               expandIncludesInText(fragmentText, fragmentName, readGlslFile), fragmentName, extra);
}

bool loopGuardCanReport() {
  if (!GLEW_VERSION_4_3 && !GLEW_ARB_shader_storage_buffer_object) return false;
  GLint vertexBlocks = 0, fragmentBlocks = 0;
  glGetIntegerv(GL_MAX_VERTEX_SHADER_STORAGE_BLOCKS, &vertexBlocks);
  glGetIntegerv(GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS, &fragmentBlocks);
  return vertexBlocks > 0 && fragmentBlocks > 0;
}

BuildOutcome buildProgram(const ProgramSources& sources, const gl::LinkOptions& extra) {
  const FileReader read = sources.read ? sources.read : FileReader(readGlslFile);
  auto out = build(expandIncludes(sources.vertex, read), sources.vertex.string(),
                   expandIncludes(sources.fragment, read), sources.fragment.string(), extra, sources.loopGuard,
                   sources.driverLogs);
  // Watch the shader files even when they could not be read, so that
  // creating or fixing them triggers a build.
  std::vector<std::filesystem::path> deps = {sources.vertex, sources.fragment};
  addDependencies(deps, out.dependencies);
  out.dependencies = std::move(deps);
  return out;
}

}  // namespace ps::live
