#include "live/shader_session.h"

#include <cassert>

#include "shader/fallback_shaders.h"
#include "uniforms/uniform_annotations.h"
#include "uniforms/uniform_reflection.h"

namespace ps::live {

namespace {

int count(const BuildOutcome& outcome, Severity severity, const std::filesystem::path* file) {
  int n = 0;
  for (const auto& d : outcome.diagnostics) {
    if (d.severity != severity) continue;
    if (file && d.file != file->string()) continue;
    ++n;
  }
  return n;
}

}  // namespace

ShaderSession::ShaderSession(ProgramSources sources) : sources_(std::move(sources)) {
  auto fallback = buildProgramFromText(std::string(fallbackVertexShader()), "fallback.vert",
                                       std::string(fallbackFragmentShader()), "fallback.frag");
  // The fallback is our own code: if it fails, the build of the app is broken.
  assert(fallback.ok() && "built-in fallback shaders must compile");
  if (fallback.program) fallback_ = std::move(*fallback.program);
  dependencies_ = {sources_.vertex, sources_.fragment};
}

const ReloadRecord& ShaderSession::reload(const std::string& trigger, Clock::time_point triggerTime) {
  last_ = buildProgram(sources_);
  if (!last_.dependencies.empty()) dependencies_ = last_.dependencies;
  ReloadRecord record;
  record.trigger = trigger;
  record.ok = last_.ok();
  record.errors = count(last_, Severity::Error, nullptr);
  record.warnings = count(last_, Severity::Warning, nullptr);
  record.compileLinkMs = last_.compileLinkMs;
  record.when = Clock::now();
  if (last_.ok()) {
    good_ = std::move(*last_.program);
    framesDrawn_ = 0;
    refreshUniforms();
  }
  last_.program.reset();
  awaitingPresent_ = true;
  triggerTime_ = triggerTime;
  history_.push_back(std::move(record));
  return history_.back();
}

void ShaderSession::refreshUniforms() {
  // The build's own text: reading the files again could see a newer save
  // than the one that was compiled, and costs a second read.
  AnnotationScan scan;
  for (const auto& stage : last_.expanded) mergeScans(scan, scanExpandedSource(stage));
  // A malformed annotation is a warning in the log, never a failed build.
  for (const auto& w : scan.warnings) last_.diagnostics.push_back(w);
  uniforms_.update(reflectUniforms(*good_), scan);
}

void ShaderSession::markPresented(Clock::time_point presented) {
  if (!awaitingPresent_ || history_.empty()) return;
  awaitingPresent_ = false;
  history_.back().latencyMs = std::chrono::duration<double, std::milli>(presented - triggerTime_).count();
}

const gl::Program& ShaderSession::program() const { return good_ ? *good_ : fallback_; }

ProgramState ShaderSession::state() const {
  if (!good_) return ProgramState::Fallback;
  return history_.empty() || history_.back().ok ? ProgramState::Good : ProgramState::StaleAfterError;
}

int ShaderSession::errorsIn(const std::filesystem::path& file) const { return count(last_, Severity::Error, &file); }

int ShaderSession::warningsIn(const std::filesystem::path& file) const {
  return count(last_, Severity::Warning, &file);
}

}  // namespace ps::live
