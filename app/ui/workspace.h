#pragma once
// What the IDE's panels show and change, passed to each panel explicitly:
// the scene, the reloader, the open editor tabs and the messages that are not
// compiler diagnostics (image reloads, saves).
#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "watch/editor_buffer.h"
#include "live/live_reloader.h"
#include "live/scene_session.h"

namespace ps::ui {

struct EditorTab {
  live::EditorBuffer buffer;
  std::string message;  // the last save's error, or a note such as "deleted on disk"
  int jumpToLine = 0;   // 1-based; the editor scrolls there and places the cursor
  int cursorLine = 0;   // 0-based line of the text cursor, as of the last frame
  int followedLine = -1;  // the cursor line the scroll position last followed
};

// A text field whose contents outlive the frame, with what went wrong last.
struct PathField {
  std::string text;
  std::string error;
};

struct Workspace {
  Workspace(live::SceneSession& s, live::LiveReloader& r, std::string mode)
      : scene(s), reloader(r), watcherMode(std::move(mode)) {}

  live::SceneSession& scene;
  live::LiveReloader& reloader;
  std::vector<EditorTab> tabs;
  std::optional<std::size_t> selectTab;  // the tab bar switches to it next frame
  std::optional<std::size_t> activeTab;  // the tab the editor shows
  std::vector<std::string> imageErrors;
  std::string watcherMode;
  std::array<PathField, 2> stageFields;  // the Shaders panel's vertex and fragment paths
  PathField presetField;                 // the Uniforms panel's preset file
  std::array<PathField, 2> textureFields;  // normal map, light probe

  // Finds the tab for a file or opens one, and selects it; nullptr, with the
  // reason in *error, when the file cannot be read.
  EditorTab* open(const std::filesystem::path& file, std::string* error = nullptr);
  bool anyDirty() const;
  // Saves every dirty tab; false when one failed (its tab says why).
  bool saveAll();
};

}  // namespace ps::ui
