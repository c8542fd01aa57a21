#pragma once
// The state behind the Open and Save as dialog, without ImGui: the folder
// shown, its listing under the chosen filter, and what a typed path or a
// double-clicked entry means. Nothing here throws: a folder that cannot be
// read leaves an empty listing and error() in words.
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "base/result.h"
#include "ui/file_listing.h"

namespace ps::ui {

class FileBrowser {
 public:
  FileBrowser(std::filesystem::path dir, std::size_t filter);

  // Shows dir (made absolute), listing it; a folder that cannot be read is
  // still shown, with error() saying why, so that ".." leads out of it.
  void go(const std::filesystem::path& dir);
  void up();
  void refresh();
  void setFilter(std::size_t index);
  void setShowHidden(bool show);

  const std::filesystem::path& dir() const { return dir_; }
  const std::vector<DirEntry>& entries() const { return entries_; }
  const std::vector<FileFilter>& filters() const { return filters_; }
  std::size_t filterIndex() const { return filter_; }
  bool showHidden() const { return showHidden_; }
  const std::string& error() const { return error_; }
  void setError(std::string why) { error_ = std::move(why); }

  // Typed into the path field (relative to dir()): a folder is gone to and
  // gives nullopt; a file that exists is the choice; anything else sets
  // error() and gives nullopt.
  std::optional<std::filesystem::path> enter(const std::string& typed);
  // A double-clicked entry: a folder is gone to; a file is the choice.
  std::optional<std::filesystem::path> activate(const DirEntry& entry);

 private:
  std::filesystem::path dir_;
  std::vector<FileFilter> filters_ = standardFilters();
  std::size_t filter_;
  bool showHidden_ = false;
  std::vector<DirEntry> entries_;
  std::string error_;
};

// Where Save as puts `name` in dir: the name must not be empty or a folder;
// `extension` (".frag") is added when the name has none.
Result<std::filesystem::path> saveTarget(const std::filesystem::path& dir, const std::string& name,
                                         const std::string& extension);

}  // namespace ps::ui
