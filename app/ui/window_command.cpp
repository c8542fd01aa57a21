#include "ui/window_command.h"

#include <algorithm>
#include <iostream>

#include "cli/exit_codes.h"
#include "commands/scene_files.h"
#include "commands/uniform_overrides.h"
#include "io/image_io.h"
#include "ui/ide_app.h"

namespace ps::ui {

int runWindow(const cli::WindowOptions& options) {
  // The window draws one object's files; a scene file's objects are drawn
  // by `render --scene` until the window has its object list (issue 11).
  if (!options.scene.empty()) {
    std::cerr << "ProgrammableShading: " << options.scene
              << " is a scene file of several objects; the window does not show scenes yet. Render it with\n"
                 "  ProgrammableShading render --scene "
              << options.scene << " --out scene.png\nor open one object's shaders: ProgrammableShading VERT FRAG\n";
    return cli::kExitInput;
  }
  // Kept: the editor opens the copies, and what the user types into one
  // must outlive the session.
  auto streams = commands::StreamCopies::kept();
  auto files = commands::resolveSceneFiles(options.files, streams);
  if (!files) {
    std::cerr << "ProgrammableShading: " << files.error() << "\n";
    return cli::kExitInput;
  }
  for (const auto& note : streams.notes()) std::cerr << "ProgrammableShading: " << note << "\n";
  auto window = platform::GlfwWindow::create({"ProgrammableShading", options.windowSize.width, options.windowSize.height});
  if (!window) {
    std::cerr << "ProgrammableShading: " << window.error() << "\n";
    return cli::kExitEnvironment;
  }
  live::WatcherOptions watcherOptions;
  // Every millisecond of debounce is reload latency; 2 ms still gives one
  // complete build per save in every save style (see `bench reload`).
  watcherOptions.debounce = std::chrono::milliseconds(2);
  if (options.pollMs) watcherOptions.pollInterval = std::chrono::milliseconds(*options.pollMs);
  // glfwPostEmptyEvent is the one GLFW call allowed from any thread: it wakes
  // the event loop so a reload never waits for the next mouse move.
  platform::GlfwWindow* windowPtr = &*window;
  watcherOptions.wake = [windowPtr] { windowPtr->postEmptyEvent(); };
  live::FileWatcher watcher(watcherOptions);

  // The window and its first frame wait for no image: they are decoded on
  // a worker, and the worker's wake-up brings the loop round to upload them.
  auto session = live::SceneSession::load(
      {.files = *files,
       .planeQuads = options.planeQuads,
       .fitMesh = options.fitMesh,
       .checkImage = io::checkImage,
       .streamTextures = [windowPtr] { windowPtr->postEmptyEvent(); }},
      io::loadImage);
  if (!session) {
    std::cerr << "ProgrammableShading: " << session.error() << "\n";
    return cli::kExitInput;
  }
  for (const auto& warning : session->meshWarnings()) std::cerr << "ProgrammableShading: warning: " << warning << "\n";
  std::cerr << session->shaders().lastOutcome().report();
  // A shader being edited is the one likely to hold an endless loop for a
  // moment (shader/loop_guard.h); the opening build is left as written.
  session->shaders().setLoopGuardForEdits(live::LoopGuardOptions{});
  // In the window a value or image that does not apply is a warning: the
  // session goes on, and the Log says it again.
  const commands::OverrideOutcome overrides = commands::applyUniformOverrides(options.uniforms, *session);
  std::vector<std::string> startWarnings = overrides.problems;
  startWarnings.insert(startWarnings.end(), overrides.warnings.begin(), overrides.warnings.end());
  // A slot's own error (a @texture default that is missing, or what a --set
  // above already said) is in the Log as "texture": said once here too.
  const auto slotErrors = session->userTextureErrors();
  const auto slotSays = [&](const std::string& w) {
    return std::any_of(slotErrors.begin(), slotErrors.end(), [&](const std::string& e) { return w.ends_with(e); });
  };
  for (const auto& w : startWarnings) std::cerr << "ProgrammableShading: warning: " << w << "\n";
  for (const auto& e : slotErrors)
    if (std::none_of(startWarnings.begin(), startWarnings.end(), [&](const std::string& w) { return w.ends_with(e); }))
      std::cerr << "ProgrammableShading: warning: " << e << "\n";
  FrameOptions frames;
  frames.mesh = options.mesh;
  if (options.watchdogMs) frames.watchdogMs = *options.watchdogMs;
  frames.redraw = options.redrawScene == cli::RedrawChoice::Always ? RedrawPolicy::Always : RedrawPolicy::OnChange;
  if (!options.frameLog.empty()) {
    auto log = FrameLog::open(options.frameLog);
    if (!log) {
      std::cerr << "ProgrammableShading: " << log.error() << "\n";
      return cli::kExitInput;
    }
    frames.log = std::move(*log);
  }
  IdeApp app(*window, *session, watcher, options.samples, std::move(frames));
  for (auto& w : startWarnings)
    if (!slotSays(w)) app.addWarning(std::move(w));
  for (const auto& place : options.edits) {
    if (auto opened = app.edit(place.file, place.line, place.column); !opened)
      std::cerr << "ProgrammableShading: --edit: " << opened.error() << "\n";
  }
  return app.run();
}

}  // namespace ps::ui
