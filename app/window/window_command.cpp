#include "window/window_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <vector>

#include "cli/data_paths.h"
#include "cli/exit_codes.h"
#include "commands/scene_files.h"
#include "commands/uniform_overrides.h"
#include "io/image_io.h"
#include "scene/scene_file.h"
#include "ui/ide_app.h"
#include "window/glfw_imgui_platform.h"

namespace ps::window {

namespace {

live::WatcherOptions watcherOptionsFor(const cli::WindowOptions& options, platform::Window* window) {
  live::WatcherOptions watcherOptions;
  // Every millisecond of debounce is reload latency; 2 ms still gives one
  // complete build per save in every save style (see `bench reload`).
  watcherOptions.debounce = std::chrono::milliseconds(2);
  if (options.pollMs) watcherOptions.pollInterval = std::chrono::milliseconds(*options.pollMs);
  // glfwPostEmptyEvent is the one GLFW call allowed from any thread: it wakes
  // the event loop so a reload never waits for the next mouse move.
  watcherOptions.wake = [window] { window->postEmptyEvent(); };
  return watcherOptions;
}

ui::IdeHost hostOf(platform::GlfwWindow& window) {
  return {window, std::make_unique<GlfwImGuiPlatform>(window), true};
}

// What one scene's window hands to the next in the same window.
struct Carried {
  std::vector<std::string> warnings;  // for the next one's Log
  bool appendFrameLog = false;        // the frame log goes on, not emptied
};

Result<ui::FrameOptions> frameOptionsFor(const cli::WindowOptions& options, bool appendFrameLog) {
  ui::FrameOptions frames;
  frames.mesh = options.mesh;
  frames.viewportQuality = options.viewportQuality;
  frames.buildThread = options.buildThread == cli::BuildThreadChoice::On;
  if (options.watchdogMs) frames.watchdogMs = *options.watchdogMs;
  switch (options.redrawScene) {
    case cli::RedrawChoice::OnChange: frames.redraw = ui::RedrawPolicy::OnChange; break;
    case cli::RedrawChoice::Always: frames.redraw = ui::RedrawPolicy::Always; break;
    case cli::RedrawChoice::Whole: frames.redraw = ui::RedrawPolicy::Whole; break;
  }
  if (!options.frameLog.empty()) {
    auto log = ui::FrameLog::open(options.frameLog, appendFrameLog);
    if (!log) return fail(log.error());
    frames.log = std::move(*log);
  }
  return frames;
}

// What each object's load said that the user should read: what its mesh
// lacks, images that did not load, its build report (to stderr at once).
// Each object's edits get the loop guard, as the one object's do.
std::vector<std::string> prepareObjects(live::SceneObjects& objects) {
  std::vector<std::string> warnings = objects.applySceneValues();
  for (const auto& object : objects.objects()) {
    for (const auto& w : object->session.meshWarnings()) warnings.push_back(object->where + ": " + w);
    for (const auto& e : object->session.userTextureErrors()) warnings.push_back(object->where + ": " + e);
    const std::string report = object->session.shaders().lastOutcome().report();
    if (!report.empty()) std::cerr << object->where << ":\n" << report;
    object->session.shaders().setLoopGuardForEdits(live::LoopGuardOptions{});
  }
  return warnings;
}

// How one IdeApp ended: its exit code, or the scene the user chose to open
// next (File > Examples), which the same window then shows.
struct WindowRun {
  int code = 0;
  std::optional<std::filesystem::path> next;
  bool fastViewport = false;  // View > Viewport quality at the end, kept for the next scene
  std::string loadError;      // set when the scene did not load, so no window ran
};

// The options for the next scene in the same window: the user's choice of
// viewport quality stays what it was.
cli::WindowOptions keepingViewport(cli::WindowOptions options, const WindowRun& run) {
  options.viewportQuality = run.fastViewport ? cli::ViewportQualityChoice::Fast : cli::ViewportQualityChoice::Full;
  return options;
}

Result<scene::SceneFile> readScene(const std::string& name) {
  auto found = cli::resolveDataPath(name, cli::defaultDataDirs());
  if (!found) return fail(found.error());
  return scene::loadSceneFile(*found);
}

// A scene file's objects in the window: each object loads, builds and is
// watched on its own (live/scene_objects.h); the scene's camera is the
// window's first.
WindowRun runSceneIn(platform::GlfwWindow& window, const cli::WindowOptions& options, const live::SceneFiles& shared,
                     const scene::SceneFile& file, live::DriverLogMemory* driverLogs, Carried carried) {
  auto frames = frameOptionsFor(options, carried.appendFrameLog);
  if (!frames) {
    std::cerr << "ProgrammableShading: " << frames.error() << "\n";
    return {cli::kExitInput, {}, false, {}};
  }
  platform::Window* windowPtr = &window;
  auto objects = live::SceneObjects::load(file,
                                          {.files = shared,
                                           .driverLogs = driverLogs,
                                           .checkImage = io::checkImage,
                                           .streamTextures = [windowPtr] { windowPtr->postEmptyEvent(); }},
                                          io::loadImage);
  if (!objects) {
    std::cerr << "ProgrammableShading: " << objects.error() << "\n";
    return {cli::kExitInput, {}, false, objects.error()};
  }
  std::vector<std::string> warnings = std::move(carried.warnings);
  for (auto& w : prepareObjects(*objects)) warnings.push_back(std::move(w));
  if (!options.uniforms.sets.empty() || !options.uniforms.preset.empty())
    warnings.push_back("--set and --preset do not apply to a scene file's objects: set the values in the Uniforms panel "
                       "and File > Save scene, or in the scene file");
  // One watcher per object: its reloader drains its own watcher's events.
  std::vector<std::unique_ptr<live::FileWatcher>> watchers;
  std::vector<live::FileWatcher*> watching;
  for (std::size_t i = 0; i < objects->objects().size(); ++i) {
    watchers.push_back(std::make_unique<live::FileWatcher>(watcherOptionsFor(options, windowPtr)));
    watching.push_back(watchers.back().get());
  }
  ui::IdeApp app(hostOf(window), *objects, watching, options.samples, std::move(*frames));
  for (auto& w : warnings) {
    std::cerr << "ProgrammableShading: warning: " << w << "\n";
    app.addWarning(std::move(w));
  }
  const int code = app.run();
  return {code, app.nextScene(), app.fastViewport(), {}};
}

WindowRun runSingleIn(platform::GlfwWindow& window, const cli::WindowOptions& options, const live::SceneFiles& files,
                      live::DriverLogMemory* driverLogs, Carried carried);

// What the window shows, one after another for as long as the user opens
// another scene (File > Examples, or the scene file saved from outside):
// the command line's one object (no scene) or a scene file. A scene that
// does not load after the first is a Log warning, and the window shows again
// what it showed before; only the first one's failure ends the program.
int showInWindow(platform::GlfwWindow& window, const cli::WindowOptions& options, const live::SceneFiles& files,
                 std::optional<scene::SceneFile> first, live::DriverLogMemory* driverLogs) {
  std::optional<scene::SceneFile> shown = std::move(first);
  std::optional<std::optional<scene::SceneFile>> good;  // the last one shown; unset before the first
  cli::WindowOptions current = options;
  Carried carried;
  bool retrying = false;
  for (;;) {
    const WindowRun run = shown ? runSceneIn(window, current, files, *shown, driverLogs, std::move(carried))
                                : runSingleIn(window, current, files, driverLogs, std::move(carried));
    carried = Carried{{}, true};
    if (!run.loadError.empty()) {
      // Nothing to go back to, or what was shown no longer loads either.
      if (!good || retrying) return run.code;
      const std::string name = shown ? shown->path.filename().string() : std::string("the command line's shaders");
      carried.warnings.push_back("cannot open " + name + ": " + run.loadError + "; showing what was open before");
      shown = *good;
      retrying = true;
      continue;
    }
    retrying = false;
    if (!run.next) return run.code;
    current = keepingViewport(current, run);
    good = shown;
    auto next = scene::loadSceneFile(*run.next);
    // IdeApp read it before it asked to switch; this is a file changed since.
    if (!next) {
      std::cerr << "ProgrammableShading: " << next.error() << "\n";
      carried.warnings.push_back("cannot open " + run.next->filename().string() + ": " + next.error());
      continue;
    }
    shown = std::move(*next);
  }
}

}  // namespace

int runWindow(const cli::WindowOptions& options, const std::filesystem::path& driverLogs) {
  // Null when the shader cache is off: there is nothing to remember then.
  std::optional<live::DriverLogMemory> logs;
  if (!driverLogs.empty()) logs.emplace(driverLogs);
  live::DriverLogMemory* const logsPtr = logs ? &*logs : nullptr;
  // Kept: the editor opens the copies, and what the user types into one
  // must outlive the session.
  auto streams = commands::StreamCopies::kept();
  auto files = commands::resolveSceneFiles(options.files, streams);
  if (!files) {
    std::cerr << "ProgrammableShading: " << files.error() << "\n";
    return cli::kExitInput;
  }
  // A scene file is read before the window opens: a bad one is refused
  // without a display.
  std::optional<scene::SceneFile> sceneFile;
  if (!options.scene.empty()) {
    auto read = readScene(options.scene);
    if (!read) {
      std::cerr << "ProgrammableShading: " << read.error() << "\n";
      return cli::kExitInput;
    }
    sceneFile = std::move(*read);
  }
  for (const auto& note : streams.notes()) std::cerr << "ProgrammableShading: " << note << "\n";
  auto window = platform::GlfwWindow::create({"ProgrammableShading", options.windowSize.width, options.windowSize.height});
  if (!window) {
    std::cerr << "ProgrammableShading: " << window.error() << "\n";
    return cli::kExitEnvironment;
  }
  return showInWindow(*window, options, *files, std::move(sceneFile), logsPtr);
}

namespace {

// The command line's one object: its shaders, mesh and images.
WindowRun runSingleIn(platform::GlfwWindow& window, const cli::WindowOptions& options, const live::SceneFiles& files,
                      live::DriverLogMemory* driverLogs, Carried carried) {
  platform::Window* windowPtr = &window;
  live::FileWatcher watcher(watcherOptionsFor(options, windowPtr));

  // The window and its first frame wait for no image: they are decoded on
  // a worker, and the worker's wake-up brings the loop round to upload them.
  auto session = live::SceneSession::load(
      {.files = files,
       .planeQuads = options.planeQuads,
       .driverLogs = driverLogs,
       .fitMesh = options.fitMesh,
       .checkImage = io::checkImage,
       .streamTextures = [windowPtr] { windowPtr->postEmptyEvent(); }},
      io::loadImage);
  if (!session) {
    std::cerr << "ProgrammableShading: " << session.error() << "\n";
    return {cli::kExitInput, {}, false, session.error()};
  }
  for (const auto& warning : session->meshWarnings()) std::cerr << "ProgrammableShading: warning: " << warning << "\n";
  std::cerr << session->shaders().lastOutcome().report();
  // A shader being edited is the one likely to hold an endless loop for a
  // moment (shader/loop_guard.h); the opening build is left as written.
  session->shaders().setLoopGuardForEdits(live::LoopGuardOptions{});
  // In the window a value or image that does not apply is a warning: the
  // session goes on, and the Log says it again.
  const commands::OverrideOutcome overrides = commands::applyUniformOverrides(options.uniforms, *session);
  std::vector<std::string> startWarnings = std::move(carried.warnings);
  startWarnings.insert(startWarnings.end(), overrides.problems.begin(), overrides.problems.end());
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
  auto frames = frameOptionsFor(options, carried.appendFrameLog);
  if (!frames) {
    std::cerr << "ProgrammableShading: " << frames.error() << "\n";
    return {cli::kExitInput, {}, false, {}};
  }
  ui::IdeApp app(hostOf(window), *session, watcher, options.samples, std::move(*frames));
  for (auto& w : startWarnings)
    if (!slotSays(w)) app.addWarning(std::move(w));
  for (const auto& place : options.edits) {
    if (auto opened = app.edit(place.file, place.line, place.column); !opened)
      std::cerr << "ProgrammableShading: --edit: " << opened.error() << "\n";
  }
  const int code = app.run();
  return {code, app.nextScene(), app.fastViewport(), {}};
}

}  // namespace

}  // namespace ps::window
