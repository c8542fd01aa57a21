#pragma once
// The program the scene draws with, kept alive across edits. A reload builds
// new GL objects and swaps them in only when they link; a failed reload is a
// normal outcome that keeps the last good program and records the log. Until
// the first success the built-in fallback program draws instead.
#include <chrono>
#include <cstdint>
#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "gl/buffer.h"
#include "gl/program.h"
#include "shader/program_builder.h"
#include "uniforms/uniform_table.h"

namespace ps::live {

using Clock = std::chrono::steady_clock;

enum class ProgramState { Good, StaleAfterError, Fallback };

// Why a build runs: the files were opened (start, a new pair) or edited.
// Only an edit's build gets the loop guard (setLoopGuardForEdits): a shader
// being typed is the one likely to hold an endless loop for a moment.
enum class BuildCause { Open, Edit };

struct ReloadRecord {
  std::string trigger;    // the file whose change started it, or "start"
  bool ok = false;
  int errors = 0;
  int warnings = 0;
  double compileLinkMs = 0.0;
  // File event to the first frame presented with the result; set once the
  // frame is out (markPresented).
  std::optional<double> latencyMs;
  // The build thread's compile+link (shader/build_worker.h), when it built
  // the text first; compileLinkMs is then this thread's, from the cache.
  std::optional<double> buildThreadMs;
  Clock::time_point when;
};

class ShaderSession {
 public:
  explicit ShaderSession(ProgramSources sources);

  // Rebuilds from the files. triggerTime is when the change was first seen;
  // it is the start of the reload's latency.
  const ReloadRecord& reload(const std::string& trigger, Clock::time_point triggerTime = Clock::now(),
                             BuildCause cause = BuildCause::Open);
  // The same in two halves, for a build made on another thread
  // (shader/build_worker.h): what to build for this cause (the sources, with
  // the loop guard for an edit), and taking in what was built from them.
  ProgramSources sourcesFor(BuildCause cause) const;
  const ReloadRecord& adopt(BuildOutcome built, const ProgramSources& from, const std::string& trigger,
                            Clock::time_point triggerTime);

  // The loop guard for builds an edit starts; nullopt (the default) for
  // none. Its `report` is turned off where the context cannot report.
  void setLoopGuardForEdits(std::optional<LoopGuardOptions> guard) { guardForEdits_ = guard; }
  // True when program() carries the loop guard.
  bool loopGuardOn() const { return good_.has_value() && !goodLoops_.empty(); }
  // What the guard stopped in the frames drawn since the last call, one
  // line per loop ("the loop guard stopped the loop at a.frag:12 in 4096
  // invocations ..."); reads the guard's counters back, so call it after a
  // frame, not before each draw. Each loop that fired also gets a warning at
  // its line in lastOutcome()'s diagnostics, once per build.
  std::vector<std::string> takeLoopGuardReports();

  // The watchdog's way out: the program took too long for a frame, so the
  // fallback draws until the next successful build. `why` goes into the
  // latest build's diagnostics as a warning.
  void dropProgram(const std::string& why);
  // Why the program was dropped; empty when it was not, or has built since.
  const std::string& droppedWhy() const { return dropped_; }
  // The latest build was compiled on the build thread first, in this long.
  void noteBuildThread(double compileLinkMs) {
    if (!history_.empty()) history_.back().buildThreadMs = compileLinkMs;
  }
  // The first frame using the latest reload's result has been presented.
  void markPresented(Clock::time_point presented = Clock::now());

  const gl::Program& program() const;
  ProgramState state() const;
  // The contract's `frame` for a draw about to happen with program(): the
  // frames drawn since it was built, 0 for the first. A successful reload
  // starts again from 0; a failed one keeps counting, as the same program
  // stays on screen.
  int nextFrame() { return framesDrawn_++; }
  // The latest build's diagnostics and raw log; its program, when there was
  // one, has moved into the session (see history().back().ok).
  const BuildOutcome& lastOutcome() const { return last_; }
  // The latest builds, oldest first: at most kHistoryKept, so that a session
  // of many thousand saves does not grow with each one (the soak test holds
  // its memory flat). buildCount() counts them all.
  static constexpr std::size_t kHistoryKept = 256;
  const std::deque<ReloadRecord>& history() const { return history_; }
  std::uint64_t buildCount() const { return builds_; }
  // Grows whenever the program drawn changes: every build, and every drop.
  std::uint64_t programRevision() const { return builds_ + drops_; }

  const ProgramSources& sources() const { return sources_; }
  void setSources(ProgramSources sources) { sources_ = std::move(sources); }
  // Every file the program was built from (shader files and their
  // includes): the watcher watches these.
  const std::vector<std::filesystem::path>& dependencies() const { return dependencies_; }

  // The user's uniform values: refreshed from reflection and the sources'
  // annotations after every successful build, keeping values by name and type.
  UniformTable& uniforms() { return uniforms_; }
  const UniformTable& uniforms() const { return uniforms_; }

  // Errors and warnings that the latest build reported for one file.
  int errorsIn(const std::filesystem::path& file) const;
  int warningsIn(const std::filesystem::path& file) const;

 private:
  void refreshUniforms();

  void prepareGuardCounters();

  ProgramSources sources_;
  std::optional<gl::Program> good_;
  std::optional<LoopGuardOptions> guardForEdits_;
  std::vector<GuardedLoop> goodLoops_;  // the guarded loops of good_
  std::vector<bool> loopsInLog_;        // goodLoops_[i] already has its warning in last_
  std::optional<gl::Buffer> guardCounters_;
  // Made by program() on first need, which is why it is mutable.
  mutable std::optional<gl::Program> fallback_;
  BuildOutcome last_;
  std::deque<ReloadRecord> history_;
  std::uint64_t builds_ = 0;
  std::uint64_t drops_ = 0;
  std::string dropped_;
  std::vector<std::filesystem::path> dependencies_;
  UniformTable uniforms_;
  int framesDrawn_ = 0;
  bool awaitingPresent_ = false;
  Clock::time_point triggerTime_;
};

}  // namespace ps::live
