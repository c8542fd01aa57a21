// What the window does about shaders that are slow: the watchdog over the
// scene's frames, and the build that a quit or a scene switch must wait for
// (the driver's compile cannot be stopped midway). IdeApp's members; the
// rest of the class is in ide_app.cpp.
#include <algorithm>
#include <cassert>
#include <cstdio>
#include <iostream>
#include <string>

#include "ui/ide_app.h"

namespace ps::ui {

IdeApp::SlowObject IdeApp::slowestObject() const {
  // Only a program that is the user's: the fallback is what the watchdog
  // switches to.
  const auto droppable = [](const live::SceneSession* s) {
    return s->shaders().state() != live::ProgramState::Fallback && !s->shaders().history().empty();
  };
  // A timed frame of several objects is timed one object at a time
  // (SceneView::objectsJustNow; sessions_ are in draw order): the one that
  // took longest. A frame of one object is that object's.
  const std::vector<double>& each = sceneView_.objectsJustNow();
  if (each.size() != sessions_.size()) {
    assert(sessions_.size() == 1);
    return {droppable(sessions_.front()) ? sessions_.front() : nullptr, std::nullopt};
  }
  std::optional<std::size_t> slowest;
  for (std::size_t i = 0; i < each.size(); ++i)
    if (droppable(sessions_[i]) && (!slowest || each[i] > each[*slowest])) slowest = i;
  if (!slowest) return {};
  return {sessions_[*slowest], each[*slowest]};
}

void IdeApp::watchOverScene() {
  // The loop guard's reports are read back every time, so that the
  // counters start again from zero (the fallback has no guard).
  for (live::SceneSession* s : sessions_)
    if (s->shaders().state() != live::ProgramState::Fallback) s->shaders().takeLoopGuardReports();
  const std::optional<double> ms = sceneView_.timedJustNow();
  if (!ms || *ms <= watchdogMs_) return;
  const SlowObject slow = slowestObject();
  if (slow.session == nullptr) return;
  char line[200];
  if (slow.ms)
    std::snprintf(line, sizeof line,
                  "the watchdog: a frame of the scene took %.1f s, more than its %.1f s, %.1f s of it drawing this "
                  "object",
                  *ms / 1000.0, watchdogMs_ / 1000.0, *slow.ms / 1000.0);
  else
    std::snprintf(line, sizeof line, "the watchdog: a frame of these shaders took %.1f s, more than its %.1f s",
                  *ms / 1000.0, watchdogMs_ / 1000.0);
  slow.session->shaders().dropProgram(std::string(line) +
                                      ", so the fallback draws until the shaders build again (save to retry)");
  if (objects_ != nullptr) refreshObjectRows();
  // The fallback's picture without waiting for input. Two: run() counts
  // this frame off as soon as it returns.
  framesPending_ = std::max(framesPending_, 2);
}

void IdeApp::sayWhyTheSceneWaits() {
  if (buildWorker_ == nullptr || !buildWorker_->building()) return;
  // The same wait as quitting's (leaveBuildBehind), but this window stays
  // for the next scene, so it says on screen why nothing happens yet.
  waitNote_ = "Opening " + nextScene_->filename().string() +
              " once the shader build in progress ends (the driver's compile cannot be stopped midway)";
  frame();
}

void IdeApp::leaveBuildBehind() {
  if (buildWorker_ == nullptr || !buildWorker_->building()) return;
  // The driver's compile cannot be stopped, and the worker is joined when
  // the app goes (its context must not outlive the window's). A long one
  // (seconds for a large shader on a software renderer) would leave a
  // frozen window on screen: the window goes now, the process when the
  // driver returns.
  window_.hide();
  std::cerr << "ProgrammableShading: the window is closed; waiting for the shader build in progress to end "
               "(the driver's compile cannot be stopped midway)\n";
}

}  // namespace ps::ui
