#pragma once
// The IDE's frame loop. Each frame: take the watcher's changes (rebuilding
// and reloading as needed), draw the scene into an offscreen target at the
// viewport's size when one of its inputs changed (ui/scene_view.h), lay out
// the panels, and present. When nothing changes and no shader animates, it
// sleeps until an event or a file change wakes it.
#include <chrono>
#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "cli/options.h"
#include "watch/file_watcher.h"
#include "live/live_reloader.h"
#include "live/scene_objects.h"
#include "live/scene_session.h"
#include "live/time_control.h"
#include "platform/window.h"
#include "render/camera.h"
#include "render/render_target.h"
#include "render/scene_params.h"
#include "render/scene_renderer.h"
#include "render/shader_mouse.h"
#include "ui/export_panel.h"
#include "ui/export_runner.h"
#include "ui/file_commands.h"
#include "ui/frame_log.h"
#include "ui/frame_stats.h"
#include "ui/imgui_layer.h"
#include "ui/imgui_platform.h"
#include "ui/item_map.h"
#include "ui/panel_window.h"
#include "ui/scene_view.h"
#include "ui/viewer_controls.h"
#include "ui/viewport_panel.h"
#include "ui/workspace.h"

namespace ps::ui {

// How the loop treats its scene, and what it reports of its frames.
struct FrameOptions {
  RedrawPolicy redraw = RedrawPolicy::OnChange;
  std::optional<FrameLog> log;
  live::MeshKind mesh = live::MeshKind::Plane;  // the mesh shown first (--mesh)
  cli::ViewportQualityChoice viewportQuality = cli::ViewportQualityChoice::Auto;  // --viewport-quality
  bool buildThread = true;  // --build-thread: an edit's build on a thread of its own
  // False: time starts paused, so a scene that reads it is drawn only when
  // something changes (bench frames' frames of the panels alone).
  bool timePlaying = true;
  // The watchdog's limit for one full scene frame (--watchdog-ms). Over ten
  // times what a frame of the shipped shaders takes on llvmpipe at 1600x1000
  // (about 0.3 s), short enough that a stuck one is noticed.
  double watchdogMs = kDefaultWatchdogMs;
  static constexpr double kDefaultWatchdogMs = 4000.0;
};

// What the IDE draws into, and how ImGui sees it: a window on screen with
// GLFW's backend (window/window_command.cpp), or the offscreen window with
// OffscreenImGuiPlatform (bench frames' headless IDE).
struct IdeHost {
  platform::Window& window;
  std::unique_ptr<ImGuiPlatform> imgui;
  // False: the user's layout, UI scale and recent files are neither read
  // nor written (ImGuiLayer, FileCommands), so a headless IDE neither
  // depends on them nor changes them.
  bool userSettings = true;
};

// The shipped scene files (scenes/*.json in the first data folder that has
// any), for File > Examples.
std::vector<std::filesystem::path> exampleScenes();

class IdeApp final : public platform::InputHandler {
 public:
  IdeApp(IdeHost host, live::SceneSession& scene, live::FileWatcher& watcher, int samples, FrameOptions frames = {});
  // A scene file's objects, all drawn, one at a time shown in the panels
  // (the Shaders panel's object list); watchers[i] watches object i's files.
  IdeApp(IdeHost host, live::SceneObjects& objects, const std::vector<live::FileWatcher*>& watchers, int samples,
         FrameOptions frames = {});
  IdeApp(const IdeApp&) = delete;
  IdeApp& operator=(const IdeApp&) = delete;

  ~IdeApp() override;
  // Opens a file in the editor with the keyboard at line:column (1-based;
  // 0: the start), as --edit asks.
  Status edit(const std::filesystem::path& file, int line, int column);
  // A warning for the Log (a --set that did not apply, say).
  void addWarning(std::string text);
  int run();
  // One frame as run() draws it, without waiting for an event: for a caller
  // that drives the IDE itself (bench frames' headless IDE, the GL test of
  // its panels). Call it twice before reading anything: ImGui finds what is
  // under the pointer from the frame before.
  void runFrame();
  // The latest scene picture's size (the Viewport's, in pixels) and what it
  // is drawn into: what a draw of the scene alone must match to be compared
  // with the IDE's frame.
  std::pair<int, int> sceneSize() const { return sceneSize_; }
  const ViewportQuality& viewportQuality() const { return ws_.viewport; }
  // Scene draws so far, previews and bands included.
  std::uint64_t sceneFramesDrawn() const { return sceneView_.framesDrawn(); }
  // A scene the user chose to open instead (File > Examples): run() ended
  // for it, and the caller shows it in the same window.
  const std::optional<std::filesystem::path>& nextScene() const { return nextScene_; }
  // The Viewport's quality when it ended, for the next scene's window.
  bool fastViewport() const { return ws_.viewport.fast; }

  // The window's raw events, ahead of ImGui's per-frame view of them.
  void onKey(platform::Key key, bool pressed, bool repeat) override;
  void onMouseButton(platform::MouseButton button, bool pressed, double x, double y) override;
  void onCursor(double x, double y) override;
  void onFramebufferResize(int width, int height) override;
  void onDrop(const std::vector<std::string>& paths, double x, double y) override;
  void onContentScale(float x, float y) override;

 private:
  bool overViewport(double x, double y) const;
  // The object whose program the watchdog drops after a slow frame, and
  // its share of that frame in a scene of several objects.
  struct SlowObject {
    live::SceneSession* session = nullptr;
    std::optional<double> ms;
  };
  SlowObject slowestObject() const;
  // Quitting while the build thread compiles: hides the window at once.
  void leaveBuildBehind();
  // Opening another scene then: one more frame, whose banner says why the
  // window waits.
  void sayWhyTheSceneWaits();
  // Input arrives between frames; it is replayed in order once the frame's
  // layout is known, so even events before the first frame find the viewport
  // (ide_app.cpp says why this stays with ImGui 1.92's input queue).
  struct InputEvent {
    enum class Kind { Key, Button, Cursor } kind;
    platform::Key key = platform::Key::Unknown;
    platform::MouseButton button = platform::MouseButton::Left;
    bool pressed = false;
    double x = 0.0, y = 0.0;
  };
  void replayInput();
  // The left button and the cursor as the shader's `mouse` sees them.
  void feedShaderMouse(const InputEvent& e);
  struct Drawn {
    live::SceneObjects* objects = nullptr;
    std::vector<live::SceneSession*> sessions;
    std::vector<live::FileWatcher*> watchers;
  };
  IdeApp(IdeHost host, Drawn drawn, int samples, FrameOptions frames);
  void frame();
  // One poll of every object's reloader, its messages into the Log (an
  // object other than the selected one's under its name); true when a
  // program was rebuilt.
  bool pollObjects();
  // ide_objects.cpp: a scene file's objects in the window.
  live::SceneSession& first() const { return *sessions_.front(); }
  void selectObject(std::size_t index);
  // The Mesh menu and `t` change the selected object's mesh.
  void syncObjectMesh();
  void refreshObjectRows();
  glm::mat4 firstModel() const;
  void saveScene();
  // The scene file changed on disk: open it again, unless it holds what
  // Save scene wrote.
  void sceneFileChanged();
  // File > Examples: ends run() for that scene once unsaved edits are
  // saved or let go (the same question as quitting).
  void openScene(const std::filesystem::path& file);
  void writeItemMap();
  // Draws the scene when its inputs changed; true when it drew.
  bool drawScene();
  live::SceneInputs sceneInputs() const;
  void drawPanels();
  // The Log, Shaders, Uniforms and Editor panels, those that are shown.
  void drawOtherPanels();
  // The layout's rectangles for this frame, and the Viewport's size from
  // them, before the scene is drawn at that size.
  void placePanels();
  // F11 and View > Viewport only: the viewport alone, or every panel again.
  void toggleViewportOnly();
  // The Uniforms panel's window, with its Uniforms and Export tabs.
  void drawRightColumnTabs();
  void handleExport(ExportAction action);
  void stepSequence();
  void runPendingExport();
  // An export's outcome to the terminal and to the Log (Workspace::exportNote).
  void reportExport(const char* what, const ExportOutcome& outcome);
  // True while an image the program samples is being read (its placeholder draws).
  bool texturesLoading() const;
  void finishTextures();
  // Ends the hold on image uploads once this frame puts the scene on screen.
  void openUploadsOnceShown();
  ExportScene exportScene() const;
  void drawQuitDialog();
  // After a scene frame: the loop guard's reports into the Log, and the
  // watchdog, which drops a program whose timed frame took over watchdogMs_.
  void watchOverScene();
  void apply(ViewerAction action);
  void saveScreenshot();
  std::string bannerText() const;
  render::UniformHook userUniforms() const;
  // The build thread with a context shared with the window's, or a line on
  // the terminal saying why there is none.
  void startBuildWorker();
  // What object i's next build warms up with: its mesh and textures, in the
  // Viewport's format.
  live::BuildWorker::WarmUp warmUpFor(std::size_t i) const;

  platform::Window& window_;
  // Every object the window draws: the command line's one, or a scene
  // file's, each with a reloader (and watcher) of its own, so that one
  // object's broken shader or image touches no other. The panels show the
  // selected one (ws_.scene).
  live::SceneObjects* objects_;  // null: the command line's one object
  std::vector<live::SceneSession*> sessions_;
  // Builds the edits' shaders (null: on this thread). Before reloaders_,
  // which tell it to forget their builds as they go.
  std::unique_ptr<live::BuildWorker> buildWorker_;
  std::vector<std::unique_ptr<live::LiveReloader>> reloaders_;
  std::size_t selected_ = 0;
  std::uint64_t meshChanges_ = 0;  // objects' meshes chosen in the window
  Workspace ws_;
  ImGuiLayer imgui_;
  std::unique_ptr<ItemMap> itemMap_;  // after imgui_: it leaves the context first
  PanelWindows panels_;  // where the panels are (ui/panel_window.h)
  int samples_;
  render::OrbitCamera camera_;
  ViewerControls controls_{camera_};
  render::SceneParams params_ = render::defaultSceneParams();
  std::uint64_t fixedFunctionRevision_ = 0;  // edits of params_'s light and material
  // The contract's mouse: the left button over the viewport.
  render::ShaderMouse shaderMouse_;
  SceneView sceneView_;
  double watchdogMs_;
  std::optional<FrameLog> frameLog_;
  // A uniform's widget changed with the left button held: a drag, until release.
  bool uniformDrag_ = false;
  bool viewportOnly_ = false;
  bool focusViewport_ = true;  // the Viewport takes focus this frame
  int viewportWidth_ = 640;  // pixels, as laid out last frame
  int viewportHeight_ = 480;
  bool screenshotPending_ = false;
  // Export pressed: it runs after the UI is drawn, so With UI reads back
  // a finished window.
  bool exportPending_ = false;
  // Large image uploads wait for the first scene frame to be on screen
  // (see placePanels()).
  bool viewportSettled_ = false;
  bool uploadsHeld_ = true;
  static constexpr int kFramesBeforeUploads = 10;
  // Texels of an image uploaded in time for the first scene frame: at
  // 1024x1024 the upload costs that frame tens of milliseconds on llvmpipe,
  // less than drawing the frame again; a 4096x4096 one costs over a second.
  static constexpr std::size_t kFirstFrameUploadTexels = 1024 * 1024;
  int uiFrames_ = 0;
  std::pair<int, int> sceneSize_{0, 0};  // of the latest scene draw, pixels
  bool showRawLog_ = false;
  std::vector<std::filesystem::path> examples_;      // the shipped scene files
  std::optional<std::filesystem::path> sceneAsked_;  // waiting on the unsaved-edits question
  std::optional<std::filesystem::path> nextScene_;
  std::string waitNote_;  // sayWhyTheSceneWaits's banner; empty: none
  std::string savedSceneText_;  // what Save scene last wrote
  bool quitConfirmed_ = false;
  bool askToQuit_ = false;
  int framesPending_ = 2;
  ViewportFrame viewport_;  // where the viewport is this frame, and its focus
  std::vector<InputEvent> input_;
  struct Place {
    std::filesystem::path file;
    int line = 1, column = 0;
  };
  std::vector<Place> startPlaces_;  // --edit's places, applied once the layout exists
  FrameStats stats_;
  live::TimeControl time_;
  ExportPanelState exportPanel_;
  SequenceRunner sequence_;
  FileCommands files_;      // the File menu, its dialog and dropped files
  DropTargets dropTargets_;  // where this frame's panels take dropped files
};

}  // namespace ps::ui
