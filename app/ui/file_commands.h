#pragma once
// The File menu's work and files dropped on the window: the Open and Save as
// dialog, new shaders from shaders/templates/, the recent-files list, and
// messages that say what could not be done. Files open in the editor through
// Workspace::open only.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "ui/file_dialog.h"
#include "ui/file_drop.h"
#include "ui/main_menu.h"
#include "ui/recent_files.h"
#include "ui/workspace.h"

namespace ps::ui {

class FileCommands {
 public:
  // Reads the recent-files list; a problem with it becomes a message.
  // userSettings false: Open Recent starts empty and is not kept, and the
  // user's settings folder is not touched (a headless IDE, IdeHost).
  explicit FileCommands(bool userSettings = true);

  // The File menu's part of what drawMainMenu shows.
  void fillMenuView(const Workspace& ws, MainMenuView& view) const;
  // Acts on a File menu choice; other kinds are ignored.
  void handle(const MenuAction& action, Workspace& ws);
  // The Shaders panel's "...": the Open dialog, whose choice becomes the
  // scene's vertex (or fragment) shader.
  void browseForStage(const Workspace& ws, bool vertex);
  // A texture slot's Open...: the dialog, whose choice is bound to the
  // sampler2D's slot.
  void browseForTexture(const Workspace& ws, const std::string& uniform);
  // Draws the dialog and the messages; call once a frame after the panels.
  void draw(Workspace& ws);

  // Files dropped at x, y (window coordinates), handled by the next
  // handleDrops, once the panels have said where their drop targets are.
  void queueDrop(std::vector<std::filesystem::path> files, float x, float y);
  bool dropsQueued() const { return !drops_.empty(); }
  void handleDrops(Workspace& ws, const DropTargets& targets);

  // Opens a file in the editor and remembers it; false (with a message) when
  // it cannot be read.
  bool openInEditor(Workspace& ws, const std::filesystem::path& file);
  void addMessage(std::string text);
  const std::vector<std::string>& messages() const { return messages_; }
  const RecentFiles& recent() const { return recent_; }

 private:
  enum class Purpose { Open, NewVertex, NewFragment, StageVertex, StageFragment, Mesh, Texture };
  struct QueuedDrop {
    std::vector<std::filesystem::path> files;
    float x = 0, y = 0;
  };
  void startNew(const Workspace& ws, bool vertex);
  void createFromTemplate(Workspace& ws, const std::filesystem::path& target, bool vertex, bool useAsStage);
  void useAsStage(Workspace& ws, const std::filesystem::path& file, bool vertex);
  // Draws an OBJ file, or says why not (the mesh drawn stays).
  void useAsMesh(Workspace& ws, const std::filesystem::path& file);
  void saveRecent();
  void drawMessages();
  std::filesystem::path startFolder(const Workspace& ws) const;
  void chosen(Workspace& ws, const std::filesystem::path& file);

  FileDialog dialog_;
  Purpose purpose_ = Purpose::Open;
  std::string textureUniform_;  // Purpose::Texture: whose slot
  RecentFiles recent_;
  std::optional<std::filesystem::path> recentFile_;  // where the list is kept; unset: not kept
  std::vector<std::string> messages_;
  std::vector<QueuedDrop> drops_;
};

}  // namespace ps::ui
