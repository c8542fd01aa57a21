#pragma once
// What the IDE's panels show and change, passed to each panel explicitly:
// the scene, the reloader, the open editor tabs and the messages that are not
// compiler diagnostics (image reloads, saves).
#include <array>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "live/live_reloader.h"
#include "live/scene_session.h"
#include "ui/viewport_quality.h"
#include "ui/code_editor.h"
#include "ui/probe_conversion.h"
#include "watch/editor_buffer.h"

namespace ps::ui {

class DiffView;

struct EditorTab {
  explicit EditorTab(live::EditorBuffer b);
  ~EditorTab();
  EditorTab(EditorTab&&) noexcept;
  EditorTab& operator=(EditorTab&&) noexcept;

  live::EditorBuffer buffer;
  CodeEditor editor;
  std::string message;  // the last save's error, or a note such as "deleted on disk"
  bool deletedOnDisk = false;
  std::unique_ptr<DiffView> diff;  // set while "Show the difference" is open
};

// A text field whose contents outlive the frame, with what went wrong last.
struct PathField {
  std::string text;
  std::string error;
};

struct Workspace {
  Workspace(live::SceneSession& s, live::LiveReloader& r, std::string mode)
      : scene(&s), reloader(&r), watcherMode(std::move(mode)) {}

  // The object whose shaders, uniforms and log the panels show: the one
  // object, or the one selected in a scene's object list (never null).
  live::SceneSession* scene;
  live::LiveReloader* reloader;
  // A scene file's objects, for the Shaders panel's list; empty for the
  // command line's one object.
  struct ObjectRow {
    std::string name;
    bool builds = true;  // its latest build succeeded
    bool dropped = false;  // the watchdog dropped its program: the fallback draws it until its next good build
  };
  std::vector<ObjectRow> objects;
  std::size_t selectedObject = 0;
  std::optional<std::size_t> selectObject;  // a row was clicked: IdeApp switches next frame
  std::vector<EditorTab> tabs;
  std::optional<std::size_t> selectTab;  // the tab bar switches to it next frame
  std::optional<std::size_t> activeTab;  // the tab the editor shows
  std::optional<std::size_t> closingTab;  // asked to close with unsaved edits: the panel asks first
  std::vector<std::string> imageErrors;
  // What did not apply at the start (--set, --preset) or from the Uniforms
  // panel's texture slots: Log warnings, the session goes on.
  std::vector<std::string> warnings;
  live::MeshKind mesh = live::MeshKind::Plane;  // what the Viewport draws (Mesh menu, `t`, --mesh)
  ViewportQuality viewport;  // what it draws into (View > Viewport quality, --viewport-quality)
  // The OBJ file's problems: why it did not load, or what it lacks (a
  // warning); shown in the Log until it next loads.
  std::vector<std::string> meshMessages;
  bool meshFailed = false;  // meshMessages says why it did not load, not what it lacks
  // The latest export's outcome (a still's or a sequence's), also under the
  // Export button; the Log shows it too, because at the default window size
  // that line is below the Uniforms panel's fold and a click on Export
  // seemed to do nothing.
  std::string exportNote;
  bool exportFailed = false;
  std::string watcherMode;
  std::array<PathField, 2> stageFields;  // the Shaders panel's vertex and fragment paths
  PathField presetField;                 // the Uniforms panel's preset file
  std::array<PathField, 2> textureFields;  // normal map, light probe
  // A texture slot's Open... was pressed: the File commands open the dialog
  // for this sampler2D next.
  std::optional<std::string> textureBrowse;
  // The light probe's "Make a mirror-ball probe" (ui/probe_conversion.h),
  // and what wakes the frame loop when it is done.
  ProbeConversion probeConversion;
  std::function<void()> wake;
  ImFont* codeFont = nullptr;              // the editor's monospaced font (null: the UI's)
  std::string goToField;                   // the editor's Go to line box
  std::string goToError;

  // Finds the tab for a file or opens one, and selects it; nullptr, with the
  // reason in *error, when the file cannot be read.
  EditorTab* open(const std::filesystem::path& file, std::string* error = nullptr);
  // open, then the cursor to line:column (1-based; 0 leaves it) with the
  // keyboard in the editor.
  EditorTab* openAt(const std::filesystem::path& file, int line, int column, std::string* error = nullptr);
  // Closes a tab whatever it holds (the panel asks about unsaved edits first).
  void close(std::size_t index);
  // The watcher saw these files change: each open tab follows its file or
  // raises its conflict (EditorBuffer's rules).
  void onFilesChanged(const std::vector<std::filesystem::path>& changed);
  // Saves one tab (EditorBuffer::save: never over a change on disk); false
  // when it did not, with the reason in the tab's message.
  bool save(EditorTab& tab);
  bool anyDirty() const;
  // Saves every dirty tab; false when one failed (its tab says why).
  bool saveAll();
};

}  // namespace ps::ui
