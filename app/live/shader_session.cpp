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
  dependencies_ = {sources_.vertex, sources_.fragment};
}

const ReloadRecord& ShaderSession::reload(const std::string& trigger, Clock::time_point triggerTime,
                                          BuildCause cause) {
  const ProgramSources sources = sourcesFor(cause);
  return adopt(buildProgram(sources), sources, trigger, triggerTime);
}

ProgramSources ShaderSession::sourcesFor(BuildCause cause) const {
  ProgramSources sources = sources_;
  if (cause == BuildCause::Edit && guardForEdits_) {
    sources.loopGuard = guardForEdits_;
    sources.loopGuard->report = guardForEdits_->report && loopGuardCanReport();
  }
  return sources;
}

const ReloadRecord& ShaderSession::adopt(BuildOutcome built, const ProgramSources& sources, const std::string& trigger,
                                         Clock::time_point triggerTime) {
  last_ = std::move(built);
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
    dropped_.clear();
    framesDrawn_ = 0;
    goodLoops_ = sources.loopGuard && sources.loopGuard->report ? last_.guardedLoops : std::vector<GuardedLoop>{};
    loopsInLog_.assign(goodLoops_.size(), false);
    if (!goodLoops_.empty()) prepareGuardCounters();
    refreshUniforms();
  }
  last_.program.reset();
  awaitingPresent_ = true;
  triggerTime_ = triggerTime;
  history_.push_back(std::move(record));
  if (history_.size() > kHistoryKept) history_.pop_front();
  ++builds_;
  return history_.back();
}

// One counter per guarded loop (shader/loop_guard.h), zeroed, at the
// guard's binding point. Nothing else binds storage buffers, so it stays
// bound for every draw with the guarded program.
void ShaderSession::prepareGuardCounters() {
  if (!guardCounters_) guardCounters_ = gl::Buffer::create();
  const std::vector<GLuint> zeros(kMaxReportedLoops, 0u);
  guardCounters_->upload(GL_SHADER_STORAGE_BUFFER, zeros.data(), zeros.size() * sizeof(GLuint), GL_DYNAMIC_READ);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kLoopGuardBinding, guardCounters_->id());
}

std::vector<std::string> ShaderSession::takeLoopGuardReports() {
  if (!loopGuardOn() || !guardCounters_) return {};
  std::vector<GLuint> counts(kMaxReportedLoops, 0u);
  glBindBuffer(GL_SHADER_STORAGE_BUFFER, guardCounters_->id());
  glGetBufferSubData(GL_SHADER_STORAGE_BUFFER, 0, GLsizeiptr(counts.size() * sizeof(GLuint)), counts.data());
  std::vector<std::string> reports;
  const int limit = guardForEdits_ ? guardForEdits_->maxIterations : 0;
  for (std::size_t i = 0; i < counts.size() && i < goodLoops_.size(); ++i) {
    if (counts[i] == 0) continue;
    const GuardedLoop& loop = goodLoops_[i];
    const bool shared = i + 1 == counts.size() && goodLoops_.size() > counts.size();
    reports.push_back("the loop guard stopped " + std::string(shared ? "a loop from " : "the loop at ") + loop.file +
                      ":" + std::to_string(loop.line) + " in " + std::to_string(counts[i]) +
                      " invocations, after " + std::to_string(limit) +
                      " iterations of all loops together; what is drawn there is cut short");
    if (!loopsInLog_[i]) {
      loopsInLog_[i] = true;
      last_.diagnostics.push_back({Severity::Warning, loop.file, loop.line, 0,
                                   "the loop guard stopped this loop after " + std::to_string(limit) +
                                       " iterations of all loops together (an endless loop?); the picture is cut "
                                       "short where it ran"});
    }
  }
  if (!reports.empty()) prepareGuardCounters();
  return reports;
}

void ShaderSession::dropProgram(const std::string& why) {
  good_.reset();
  ++drops_;
  dropped_ = why;
  goodLoops_.clear();
  last_.diagnostics.push_back({Severity::Warning, "", 0, 0, why});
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

const gl::Program& ShaderSession::program() const {
  if (good_) return *good_;
  // Built the first time it is needed: a start whose shaders build pays
  // for no second compile.
  if (!fallback_) {
    auto fallback = buildProgramFromText(std::string(fallbackVertexShader()), "fallback.vert",
                                         std::string(fallbackFragmentShader()), "fallback.frag");
    // The fallback is our own code: if it fails, the build of the app is broken.
    assert(fallback.ok() && "built-in fallback shaders must compile");
    fallback_ = fallback.program ? std::move(*fallback.program) : gl::Program();
  }
  return *fallback_;
}

ProgramState ShaderSession::state() const {
  if (!good_) return ProgramState::Fallback;
  return history_.empty() || history_.back().ok ? ProgramState::Good : ProgramState::StaleAfterError;
}

int ShaderSession::errorsIn(const std::filesystem::path& file) const { return count(last_, Severity::Error, &file); }

int ShaderSession::warningsIn(const std::filesystem::path& file) const {
  return count(last_, Severity::Warning, &file);
}

}  // namespace ps::live
