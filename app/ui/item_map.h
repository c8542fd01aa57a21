#pragma once
// Where every labelled item and every window is on the screen, written to
// the file that PS_UI_MAP names after each frame that moved or changed one.
// GUI tests read it to click a button by its label ("Overwrite") or a panel
// by its name, so they keep working when a font, a style or the layout
// changes; nothing is recorded when the variable is unset. A few facts that
// no label shows (an editor tab's state) go in too, so a test can wait for
// exactly what it needs instead of sleeping.
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "ui/item_record.h"

namespace ps::ui {

class ItemMap final : public ItemRecorder {
 public:
  // The map PS_UI_MAP asks for, attached to the current ImGui context; null
  // when the variable is unset or empty.
  static std::unique_ptr<ItemMap> fromEnvironment();
  explicit ItemMap(std::filesystem::path file);
  ~ItemMap() override;
  ItemMap(const ItemMap&) = delete;
  ItemMap& operator=(const ItemMap&) = delete;

  void recordLastItem(const char* label) override;
  void recordAgain(const char* label) override;
  // A fact about the program's state this frame that no widget shows as a
  // label (an editor tab's dirty and conflict flags), as "state KEY VALUE".
  void state(const std::string& key, const std::string& value);
  // After ImGui::Render: adds the windows and writes the file if it changed.
  void endFrame();

 private:
  std::filesystem::path file_;
  std::string frame_;    // this frame's lines so far
  std::string written_;  // what the file holds
  // Each item's line by its label and window, this frame and the last (for
  // recordAgain).
  std::map<std::string, std::string> lines_, lastLines_;
};

}  // namespace ps::ui
