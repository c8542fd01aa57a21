#pragma once
// The Open and Save as dialog, drawn in ImGui as a modal popup over the
// window: the folder's listing (ui/file_browser.h), a path field, a filter,
// and in Save as a file name that will not replace an existing file
// without asking.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>

#include "ui/file_browser.h"

namespace ps::ui {

struct SaveAsRequest {
  std::string title;          // the dialog's title, e.g. "New fragment shader"
  std::string suggestedName;  // the name field's first text
  std::string extension;      // added to a name without one
  std::string checkboxLabel;  // a choice shown under the name, if not empty
  bool checkbox = true;
};

class FileDialog {
 public:
  // Opens the dialog (from the next draw) in dir.
  void startOpen(const std::filesystem::path& dir, std::size_t filter);
  void startSaveAs(const std::filesystem::path& dir, std::size_t filter, SaveAsRequest request);

  // Draws it while open; the chosen file, once, when the user confirms:
  // in Open an existing file, in Save as where to write (replacing a file
  // only after the user said so).
  std::optional<std::filesystem::path> draw();
  bool open() const { return browser_.has_value(); }
  bool saving() const { return saveAs_.has_value(); }
  // Save as: the state of the request's checkbox when the file was chosen.
  bool checkbox() const { return checkbox_; }

 private:
  std::optional<std::filesystem::path> drawBody();
  void drawTopRow();
  std::optional<std::filesystem::path> drawListing(float footerHeight);
  std::optional<std::filesystem::path> drawFooter();
  std::optional<std::filesystem::path> confirmSave();
  std::optional<std::filesystem::path> drawReplaceQuestion();
  void close();

  std::optional<FileBrowser> browser_;
  std::optional<SaveAsRequest> saveAs_;
  std::string pathText_;  // the path field: the folder shown, or what the user typed
  std::string nameText_;  // Save as: the file name
  std::string selected_;  // the entry last clicked
  std::optional<std::filesystem::path> replaceAsked_;  // Save as over this existing file?
  bool openRequested_ = false;
  bool cancelled_ = false;
  bool checkbox_ = true;
};

}  // namespace ps::ui
